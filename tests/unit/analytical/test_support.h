// Shared inputs and tolerances of the analytical tests.
#pragma once

#include <cmath>
#include <numbers>

#include "analytical/design.h"

namespace voidspan::analytical::test {

/// Rounding only: a few ulps on O(1) (or relative) quantities after a handful of
/// floating-point operations, including absolute lengths of order 1 m.
constexpr double kRoundoff = 1e-14;
/// Values that pass through a Brent root (x-tolerance 1e-15) or a chain of
/// transcendental functions: the root tolerance times a condition number up to ~1e3.
constexpr double kSolved = 1e-12;

inline double deg(double d) { return d * std::numbers::pi / 180.0; }

/// The worked case of analytical-methods.md §8-§9 (Villard et al. 2009, §3.4), designed
/// by `method`.
inline DesignInput worked_case(Method method = Method::briancon_villard) {
  DesignInput in;
  in.method = method;
  in.cavity = {2.0, CavityShape::strip};
  in.fill.height_m = 0.5;
  in.fill.unit_weight_N_per_m3 = 17e3;
  in.fill.friction_angle_rad = deg(44.0);
  in.fill.expansion_coefficient = 1.05;
  in.sheet.stiffness_N_per_m = 1.1e6;
  in.interfaces = {deg(30.0), deg(25.0), 0.005};
  in.anchorage.left_length_m = 3.0;
  in.anchorage.right_length_m.reset();
  return in;
}

/// Relative difference |a - b| / |b|.
inline double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

/// Half a unit in the last tabulated digit, relative: the tolerance for a value given
/// with `digits` significant digits (rounding leaves at most this much).
inline double half_ulp_rel(double tabulated, int digits) {
  const double mag = std::floor(std::log10(std::fabs(tabulated)));
  return 0.5 * std::pow(10.0, mag - (digits - 1)) / std::fabs(tabulated);
}

}  // namespace voidspan::analytical::test
