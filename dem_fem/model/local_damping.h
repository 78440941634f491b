// Cundall local non-viscous damping of one force (or torque) component (fem-dem §3.4),
// shared by the sphere and cluster integrators.
#pragma once

#include <cmath>

namespace voidspan::dem {

/// f - alpha |f| sign(v), the sign taken from v^{n-1/2} (the classical form). Written
/// with sign(v) in {-1, 0, 1} as a product, not a branch, so the integration loops
/// vectorise; for finite f it is bitwise the branchy f - d / f + d / f.
inline double local_damp(double f, double v, double alpha) {
  const double d = alpha * std::fabs(f);
  const double sign = (v > 0.0 ? 1.0 : 0.0) - (v < 0.0 ? 1.0 : 0.0);
  return f - sign * d;
}

}  // namespace voidspan::dem
