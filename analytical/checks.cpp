#include "analytical/checks.h"

#include <utility>

namespace voidspan::analytical {

double strength_reduction(const ChecksDef& c) {
  if (c.strength_scheme == StrengthScheme::ebgeo)
    return c.a1 * c.a2 * c.a3 * c.a4 * c.a5 * c.material_factor;
  return c.rf_creep * c.rf_installation * c.rf_weathering * c.rf_chemical * c.material_factor;
}

double design_strength(const ChecksDef& c, double T_char) { return T_char / strength_reduction(c); }

CheckResult make_check(std::string name, std::string formula, std::string unit, double value,
                       double limit) {
  CheckResult r;
  r.name = std::move(name);
  r.formula = std::move(formula);
  r.unit = std::move(unit);
  r.value = value;
  r.limit = limit;
  // A zero limit (e.g. no settlement allowed) has no relative margin: 0 passes, -1 fails.
  r.margin = limit != 0.0 ? 1.0 - value / limit : (value <= 0.0 ? 0.0 : -1.0);
  r.passed = value <= limit;
  return r;
}

std::vector<CheckResult> run_checks(const ChecksDef& c, const SheetDef& sheet, const ChecksInput& in) {
  std::vector<CheckResult> out;
  if (sheet.tensile_strength_N_per_m) {
    const bool ebgeo = c.strength_scheme == StrengthScheme::ebgeo;
    out.push_back(make_check(
        "rupture_uls",
        ebgeo ? "T_max <= R_Bd = R_Bk0/(A1 A2 A3 A4 A5 gamma_M) (EBGEO)"
              : "T_max <= T_D = T_char/(RF_CR RF_ID RF_W RF_CH f_s) (ISO/TR 20432)",
        "N/m", in.T_max, design_strength(c, *sheet.tensile_strength_N_per_m)));
  }
  if (sheet.strain_at_break)
    out.push_back(make_check("strain_at_break", "eps_max <= eps_break", "", in.strain_max,
                             *sheet.strain_at_break));
  if (c.strain_limit)
    out.push_back(make_check("strain_sls", "eps_max <= eps_allow", "", in.strain_max, *c.strain_limit));
  if (c.settlement_limit_m)
    out.push_back(make_check("settlement_sls", "d_s <= d_s,allow", "m", in.settlement_m, *c.settlement_limit_m));
  if (c.settlement_ratio_limit)
    out.push_back(make_check("settlement_ratio_sls", "d_s/D_s <= limit, D_s = D + 2H tan(theta_d)", "",
                             in.settlement_m / in.trough_width_m, *c.settlement_ratio_limit));
  for (const AnchorCheckInput& a : in.anchors)
    out.push_back(make_check(std::string("pullout_") + a.side,
                             "F_required * T_A <= T_cap = tau_max * LG", "N/m",
                             c.pullout_factor_required * a.tension, a.capacity));
  return out;
}

}  // namespace voidspan::analytical
