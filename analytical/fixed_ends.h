// Parabolic membrane with rigid anchorages (no displacement at the edges): the
// classical fixed-end solution, S0(f) = L (analytical-methods.md §2.1, §12).
#pragma once

#include "analytical/membrane_parabola.h"

namespace voidspan::analytical {

struct FixedEndsResult {
  double sag_m = 0.0;
  ParabolaResult membrane;
  int iterations = 0;
  bool converged = false;
};

/// `in.sag_m` is ignored (it is the unknown).
FixedEndsResult solve_fixed_ends(const ParabolaInput& in);

}  // namespace voidspan::analytical
