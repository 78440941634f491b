#include "analytical/terzaghi.h"

#include <cmath>
#include <numbers>

namespace voidspan::analytical {

double earth_pressure_coefficient(KRule rule, double phi, double value) {
  const double s = std::sin(phi);
  switch (rule) {
    case KRule::one: return 1.0;
    case KRule::rankine_active: {
      const double t = std::tan(std::numbers::pi / 4.0 - phi / 2.0);
      return t * t;
    }
    case KRule::jaky: return 1.0 - s;
    case KRule::krynine: return (1.0 - s * s) / (1.0 + s * s);
    case KRule::value: return value;
  }
  return 1.0;
}

double one_minus_exp_over_x(double x) {
  // -expm1(-x)/x keeps full relative precision for tiny x; x = 0 is the limit itself.
  if (x == 0.0) return 1.0;
  if (std::fabs(x) < 1e-8) return 1.0 - x / 2.0 + x * x / 6.0;
  return -std::expm1(-x) / x;
}

TerzaghiResult terzaghi_load(const TerzaghiInput& in) {
  TerzaghiResult r;
  const double H = in.height_m;
  r.overburden_Pa = in.unit_weight_N_per_m3 * H + in.surcharge_Pa;
  // Slice equilibrium: d(sigma)/dz = gamma - 2c/lever - 2 K tan(phi) sigma / lever, with
  // lever = 2 area / perimeter = B for a strip and r = D/2 for a circle.
  r.lever_m = in.shape == CavityShape::strip ? in.width_m : in.width_m / 2.0;
  if (in.model == ArchingModel::none) {
    r.q_Pa = r.overburden_Pa;
    return r;
  }
  r.K = earth_pressure_coefficient(in.k_rule, in.friction_angle_rad, in.k_value);
  r.K_tan_phi = r.K * std::tan(in.friction_angle_rad);
  r.exponent = 2.0 * r.K_tan_phi * H / r.lever_m;
  r.soil_factor = one_minus_exp_over_x(r.exponent);
  const double gamma_eff = in.unit_weight_N_per_m3 - 2.0 * in.cohesion_Pa / r.lever_m;
  r.q_Pa = gamma_eff * H * r.soil_factor + in.surcharge_Pa * std::exp(-r.exponent);
  if (r.q_Pa < 0.0) {
    r.q_Pa = 0.0;
    r.clamped = true;
  }
  return r;
}

}  // namespace voidspan::analytical
