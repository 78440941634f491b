#include "analytical/rafael.h"

#include <cmath>

#include "analytical/settlement.h"

namespace voidspan::analytical {

RafaelResult rafael_inverse_design(const RafaelInput& in) {
  RafaelResult r;
  const double D = in.width_m;
  r.rule = in.shape == CavityShape::circular ? SettlementRule::axisym_parabolic
                                             : SettlementRule::plane_parabolic;
  r.sag_m = sag_for_settlement(r.rule, in.allowed_settlement_m, in.height_m, in.expansion_coefficient);
  const double ratio = r.sag_m / D;
  r.strain = 8.0 / 3.0 * ratio * ratio;
  r.tension_N_per_m = 0.5 * in.load_Pa * D * std::sqrt(1.0 + 1.0 / (16.0 * ratio * ratio));
  r.required_stiffness_N_per_m = r.tension_N_per_m / r.strain;
  return r;
}

}  // namespace voidspan::analytical
