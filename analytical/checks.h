// Design checks (analytical-methods.md §3, §4, §10): rupture against the design
// strength (ISO/TR 20432 or EBGEO), strain, surface settlement, pull-out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analytical/design.h"

namespace voidspan::analytical {

/// T_D = T_char / (RF_CR RF_ID RF_W RF_CH f_s) (ISO/TR 20432) or
/// R_Bd = R_Bk0 / (A1 A2 A3 A4 A5 gamma_M) (EBGEO).
double design_strength(const ChecksDef& c, double characteristic_strength);

/// The product of reduction factors and the material factor of the selected scheme.
double strength_reduction(const ChecksDef& c);

/// value <= limit passes; margin = 1 - value / limit.
CheckResult make_check(std::string name, std::string formula, std::string unit, double value, double limit);

struct AnchorCheckInput {
  const char* side = "left";
  double tension = 0.0;   ///< T_A
  double capacity = 0.0;  ///< tau_max LG (only finite sides are checked)
};

struct ChecksInput {
  double T_max = 0.0;        ///< largest tension in the sheet (loads already factored)
  double strain_max = 0.0;
  double settlement_m = 0.0; ///< d_s
  double trough_width_m = 0.0;  ///< D_s
  std::vector<AnchorCheckInput> anchors;  ///< finite sides
};

std::vector<CheckResult> run_checks(const ChecksDef& c, const SheetDef& sheet, const ChecksInput& in);

}  // namespace voidspan::analytical
