#include "analytical/membrane_circular.h"

#include <cmath>
#include <numbers>

namespace voidspan::analytical {

double giroud_omega(double t) { return 0.25 * (2.0 * t + 1.0 / (2.0 * t)); }

double giroud_strain_from_omega(double omega) {
  // eps = asin(z)/z - 1 with z = 1/(2 Omega) = sin(half arc angle).
  const double z = 1.0 / (2.0 * omega);
  if (z < 0.05) {
    // asin(z)/z - 1 = sum_{n>=1} (2n)! / (4^n (n!)^2 (2n+1)) z^(2n); the first omitted
    // term is below 1e-17 relative at z = 0.05.
    const double z2 = z * z;
    return z2 * (1.0 / 6 + z2 * (3.0 / 40 + z2 * (5.0 / 112 + z2 * (35.0 / 1152 +
                 z2 * (63.0 / 2816 + z2 * (231.0 / 13312 + z2 * (143.0 / 10240)))))));
  }
  return std::asin(z) / z - 1.0;
}

double giroud_strain(double y_over_b) { return giroud_strain_from_omega(giroud_omega(y_over_b)); }

RootResult giroud_y_over_b_from_strain(double strain) {
  const double eps_max = std::numbers::pi / 2.0 - 1.0;  // semicircle
  if (!(strain > 0.0) || strain > eps_max) return {};
  if (strain == eps_max) return {0.5, 0, true};
  // Start below the small-sag estimate eps ~ (8/3) t^2 and halve until eps(lo) < eps.
  auto h = [&](double t) { return giroud_strain(t) - strain; };
  double lo = 0.5 * std::sqrt(3.0 * strain / 8.0);
  for (int i = 0; i < 200 && h(lo) > 0.0; ++i) lo *= 0.5;
  if (h(lo) > 0.0) return {};
  return find_root(h, lo, 0.5, RootTolerance{1e-16, 1e-15, 200});
}

}  // namespace voidspan::analytical
