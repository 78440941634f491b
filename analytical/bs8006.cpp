#include "analytical/bs8006.h"

#include <cmath>

#include "analytical/roots.h"

namespace voidspan::analytical {

double bs8006_tension(double lambda, double w_T, double D, double eps) {
  return 0.5 * lambda * w_T * D * std::sqrt(1.0 + 1.0 / (6.0 * eps));
}

Bs8006Result bs8006_design(const Bs8006Input& in) {
  Bs8006Result r;
  // h(eps) = J eps - T_rs(eps): T_rs falls and J eps rises, so the root is unique.
  auto h = [&](double e) { return in.stiffness_N_per_m * e - bs8006_tension(in.lambda, in.load_Pa, in.width_m, e); };
  double lo = 1e-3, hi = 1e-3;
  for (int i = 0; i < 200 && h(lo) > 0.0; ++i) lo *= 0.5;
  if (h(lo) > 0.0 || !expand_upper(h, hi, true)) return r;  // no bracket: not converged
  const RootResult root = find_root(h, lo, hi, RootTolerance{1e-17, 1e-15, 200});
  r.strain = root.x;
  r.iterations = root.iterations;
  r.converged = root.converged;
  r.tension_N_per_m = in.stiffness_N_per_m * root.x;
  r.sag_m = in.width_m * std::sqrt(3.0 * root.x / 8.0);
  return r;
}

double bs8006_bond_length(double f_n, double f_p, double T, double sigma_v, double alpha_u,
                          double tan_delta_u, double alpha_l, double tan_delta_l) {
  return f_n * f_p * T / (sigma_v * (alpha_u * tan_delta_u + alpha_l * tan_delta_l));
}

}  // namespace voidspan::analytical
