// DesignResult -> JSON (result.json, --json) and the human summary table.
//
// Output units are the config's engineering units (kN/m, kPa, deg, m) with the unit
// in every key name. The scalar outputs are listed once, in design_scalar_fields(),
// and shared by the JSON, the summary, sweep.csv and the design charts.
#pragma once

#include <string>
#include <vector>

#include "analytical/design.h"
#include "config_reader.h"
#include "design_config.h"

namespace voidspan::cli {

enum class FieldKind {
  value,
  count,        ///< written as a JSON integer
  equilibrium,  ///< a state of the sheet: meaningless when no equilibrium exists
};

/// A scalar output in output units. NaN = not applicable, +-inf = infinite.
struct ScalarField {
  const char* key;
  double (*get)(const analytical::DesignResult&);
  FieldKind kind = FieldKind::value;
};
struct SideField {
  const char* key;
  double (*get)(const analytical::AnchorSideResult&);
};
const std::vector<ScalarField>& design_scalar_fields();
const std::vector<SideField>& side_scalar_fields();
/// A field's value; NaN (not applicable) for a state of the sheet when the status has
/// none (anchorage_failure, no_solution).
double field_value(const ScalarField& f, const analytical::DesignResult& r);
/// A side field's value; NaN (not applicable) when the method has no anchorage model.
double side_value(const SideField& f, const analytical::AnchorSideResult& s);

inline constexpr const char* kNotApplicableNote = "not applicable";

/// Stores a number; a non-finite one becomes null plus "<key>_note" saying why
/// (JSON has no infinity, and "inf" text would break consumers): "infinite", or
/// `nan_note` for NaN ("not applicable", or "no solution" for a state of the sheet
/// that the method could not find).
void put_number(Json& obj, const std::string& key, double v, const char* nan_note = kNotApplicableNote);

/// The note of a missing state output of `r`: "no solution" or "not applicable".
const char* missing_note(const analytical::DesignResult& r);

/// One method's result (no inputs).
Json design_result_json(const analytical::DesignResult& r);
/// The whole document: one method's result at the top level, or for method "all"
/// one object per method under its name; always with the resolved inputs.
Json design_document_json(const DesignConfig& cfg, const std::vector<analytical::DesignResult>& results);
/// Concise table for the terminal: one column per method.
std::string design_summary_text(const DesignConfig& cfg,
                                const std::vector<analytical::DesignResult>& results);

}  // namespace voidspan::cli
