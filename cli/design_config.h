// JSON design config -> typed analytical::DesignInput (one per method to run).
//
// The config speaks engineering units (kN/m, kPa, kN/m3, deg); the analytical API is
// SI (N/m, Pa, N/m3, rad). This file is the only place where that conversion happens.
// The schema is documented in docs/config-design.md.
#pragma once

#include <string>
#include <vector>

#include "analytical/design.h"
#include "config_reader.h"

namespace voidspan::cli {

struct DesignConfig {
  std::string method_name;  ///< as written: one method or "all"
  std::string title;        ///< optional free text, shown in reports and plots
  /// One input per method to run (same physics, `method` differs). For "all", the
  /// methods that apply to the config; the others are listed in `skipped`.
  std::vector<analytical::DesignInput> runs;
  std::vector<std::string> skipped;  ///< "rafael_inverse: needs /checks/allowed_settlement_m"
  /// Valid but suspicious combinations ("/options/settlement_rule: ... circular cavity").
  std::vector<std::string> warnings;
  Json resolved;                     ///< the config with defaults filled in (config units)
};

/// Reads and validates a design config. Throws InputError listing every error found.
DesignConfig read_design_config(const Json& doc, const std::string& source);

/// Names of the methods a config may ask for ("all" included).
std::vector<std::string> design_method_names();

}  // namespace voidspan::cli
