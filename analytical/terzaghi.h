// Vertical load on the sheet over the cavity: Terzaghi (1943) arching over a
// trapdoor, plane strain or axisymmetric (analytical-methods.md §1).
#pragma once

#include "analytical/design.h"

namespace voidspan::analytical {

struct TerzaghiInput {
  CavityShape shape = CavityShape::strip;
  double width_m = 2.0;            ///< B (strip) or D (circular)
  double height_m = 0.5;           ///< H
  double unit_weight_N_per_m3 = 17e3;  ///< gamma (already factored)
  double friction_angle_rad = 0.7679;  ///< phi
  double cohesion_Pa = 0.0;
  double surcharge_Pa = 0.0;       ///< q_s (already factored)
  ArchingModel model = ArchingModel::terzaghi;
  KRule k_rule = KRule::one;
  double k_value = 1.0;
};

struct TerzaghiResult {
  double K = 0.0;              ///< earth pressure coefficient (0 for model none)
  double K_tan_phi = 0.0;
  double lever_m = 0.0;        ///< B (strip) or r = D/2 (circular): area/perimeter x 2
  double exponent = 0.0;       ///< x = 2 K tan(phi) H / lever
  double soil_factor = 1.0;    ///< (1 - e^-x)/x, -> 1 as x -> 0
  double q_Pa = 0.0;           ///< sigma_v(H) on the sheet, clamped at >= 0
  double overburden_Pa = 0.0;  ///< gamma H + q_s
  bool clamped = false;        ///< cohesion made sigma_v negative; 0 used
};

/// K for a rule (§1): 1, tan^2(45 - phi/2), 1 - sin(phi), (1 - sin^2)/(1 + sin^2), value.
double earth_pressure_coefficient(KRule rule, double phi_rad, double value);

/// (1 - exp(-x)) / x, accurate down to x = 0 (limit 1) through expm1.
double one_minus_exp_over_x(double x);

/// sigma_v(H) = (gamma - 2c/lever) H (1 - e^-x)/x + q_s e^-x (§1); model none: gamma H + q_s.
TerzaghiResult terzaghi_load(const TerzaghiInput& in);

}  // namespace voidspan::analytical
