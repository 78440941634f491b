// RAFAEL-style inverse design (analytical-methods.md §5, RECONSTRUCTED): from an
// allowed surface settlement, the sag, the small-sag strain, the fixed-end tension
// and the required stiffness J_req = T / eps; anchorages do not move.
#pragma once

#include "analytical/design.h"

namespace voidspan::analytical {

struct RafaelInput {
  CavityShape shape = CavityShape::circular;
  double width_m = 2.0;         ///< D
  double height_m = 0.5;        ///< H
  double expansion_coefficient = 1.05;  ///< Ce
  double load_Pa = 0.0;         ///< q (the soil cylinder: gamma H + q_s, factored)
  double allowed_settlement_m = 0.05;  ///< d_s,allow
};

struct RafaelResult {
  SettlementRule rule = SettlementRule::axisym_parabolic;  ///< from the shape
  double sag_m = 0.0;           ///< f = d_s + 2H(Ce-1) (axisym) or + 1.5H(Ce-1) (plane)
  double strain = 0.0;          ///< (8/3)(f/D)^2
  double tension_N_per_m = 0.0; ///< (qD/2) sqrt(1 + D^2/(16 f^2))
  double required_stiffness_N_per_m = 0.0;  ///< T / eps
};

RafaelResult rafael_inverse_design(const RafaelInput& in);

}  // namespace voidspan::analytical
