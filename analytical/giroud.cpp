#include "analytical/giroud.h"

#include <cmath>

#include "analytical/membrane_circular.h"
#include "analytical/roots.h"

namespace voidspan::analytical {

GiroudResult giroud_design(const GiroudInput& in) {
  GiroudResult r;
  const double b = in.width_m, J = in.stiffness_N_per_m, p = in.pressure_Pa;
  r.lever_m = in.shape == CavityShape::strip ? b : 0.5 * b;
  // h(t) = J eps(t) - p lever Omega(t): -inf at t -> 0, increasing on (0, 0.5].
  auto h = [&](double t) { return J * giroud_strain(t) - p * r.lever_m * giroud_omega(t); };
  if (!(p > 0.0)) {  // no load: flat, unstressed sheet
    r.solved = true;
    return r;
  }
  if (h(0.5) < 0.0) return r;
  double lo = 0.25;
  for (int i = 0; i < 200 && h(lo) > 0.0; ++i) lo *= 0.5;
  if (h(lo) > 0.0) return r;
  const RootResult root = find_root(h, lo, 0.5, RootTolerance{1e-16, 1e-15, 200});
  r.solved = root.converged;
  r.iterations = root.iterations;
  r.y_over_b = root.x;
  r.sag_m = root.x * b;
  r.omega = giroud_omega(root.x);
  r.strain = giroud_strain(root.x);
  r.tension_N_per_m = p * r.lever_m * r.omega;
  return r;
}

}  // namespace voidspan::analytical
