// Regula falsi, Illinois variant, on an increasing function bracketed by a and b: the
// retained end's value is halved when the same end is kept twice, so the bracket
// shrinks from both sides. The REDF search of the triaxial (docs/triaxial.md) and the
// deposition friction of the compare fill (docs/compare.md) both use it.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

namespace voidspan::calib {

/// f(x) = value(x) - target with f(a) < 0 < f(b); at most `trials` evaluations of f,
/// each x kept 2 % of the bracket inside it. Returns the x of the first |f(x)| <= tol,
/// or nullopt when none was within it.
template <class F>
std::optional<double> illinois_search(F&& f, double a, double fa, double b, double fb, double tol, int trials) {
  int side = 0;
  for (int trial = 0; trial < trials; ++trial) {
    double c = (a * fb - b * fa) / (fb - fa);
    c = std::clamp(c, a + 0.02 * (b - a), b - 0.02 * (b - a));
    const double fc = f(c);
    if (std::abs(fc) <= tol) return c;
    if ((fc < 0) == (fa < 0)) {
      a = c, fa = fc;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = c, fb = fc;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return std::nullopt;
}

}  // namespace voidspan::calib
