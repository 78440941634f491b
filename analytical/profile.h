// Output profiles along the sheet (analytical-methods.md §6.3 item 9): strain,
// tension, horizontal displacement (positive in +x) and sag, x from the cavity centre.
#pragma once

#include <cstddef>

#include "analytical/briancon_villard.h"
#include "analytical/design.h"

namespace voidspan::analytical {

/// Most intervals drawn on one segment of a profile (the cavity, or one anchorage).
/// A longer segment is drawn at the coarser spacing length / kMaxProfileIntervals, so
/// that the point count, and with it the time and memory of one design, stays bounded
/// whatever the lengths (issue 15: a 1e7 m anchorage took 37 s and 4.7 GB at 0.1 m).
inline constexpr std::size_t kMaxProfileIntervals = 10000;

/// The spacing used to draw a segment of `length` asked at `step`: `step`, or
/// length / kMaxProfileIntervals when that is larger.
double profile_spacing(double length, double step);

/// Points 0, h, 2h, ..., length with h = profile_spacing(length, step): length always
/// included, no near-duplicate, at most kMaxProfileIntervals + 1 points. A length that
/// is not finite and > 0 gives the single point 0.
void grid_points(double length, double step, std::vector<double>& out);

/// True when a finite anchorage of `length` is drawn only where its tension has not
/// decayed, plus its free end: when it has more than kMaxProfileIntervals steps.
bool anchorage_drawn_to_decay(double length, double step);

/// Briançon-Villard: left anchorage, cavity, right anchorage; each edge point listed
/// twice (cavity side and anchorage side). An infinite side is drawn to its 1 % decay
/// distance rounded up to a whole step; so is a finite side longer than
/// kMaxProfileIntervals steps, followed by its free end. Anchorage points sit at their
/// initial (Lagrangian) abscissa.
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
