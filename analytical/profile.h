// Output profiles along the sheet (analytical-methods.md §6.3 item 9): strain,
// tension, horizontal displacement (positive in +x) and sag, x from the cavity centre.
#pragma once

#include "analytical/briancon_villard.h"
#include "analytical/design.h"

namespace voidspan::analytical {

/// Points 0, step, 2 step, ..., length (length always included, no near-duplicate).
void grid_points(double length, double step, std::vector<double>& out);

/// Briançon-Villard: left anchorage, cavity, right anchorage; each edge point listed
/// twice (cavity side and anchorage side). An infinite side is drawn to its 1 % decay
/// distance rounded up to a whole step. Anchorage points sit at their initial
/// (Lagrangian) abscissa.
Profile bv_profile(const BVInput& in, const BVResult& r, double step);

/// Fixed ends, uniform strain eps and one tension T over the cavity (Giroud, BS 8006,
/// RAFAEL): a circular arc of chord b and sag y when `circular`, else a parabola. The
/// horizontal displacement follows from the arc length s(x) from the left edge:
/// u = x - (-b/2 + s(x)/(1 + eps)).
Profile uniform_strain_profile(double b, double y, double eps, double T, bool circular, double step);

/// Cavity only, for a parabola whose edges move by U_left and U_right (0: fixed ends).
void append_cavity_profile(const ParabolaInput& in, const ParabolaResult& p, double U_left,
                           double step, Profile& out);

}  // namespace voidspan::analytical
