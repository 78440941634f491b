// BS 8006 (1995; 8006-1:2010) void spanning (analytical-methods.md §3): full factored
// overburden, T_rs = 0.5 lambda w_T D sqrt(1 + 1/(6 eps)), solved with T = J eps.
#pragma once

namespace voidspan::analytical {

struct Bs8006Input {
  double width_m = 2.0;     ///< D
  double load_Pa = 0.0;     ///< w_T = f_fs gamma H + f_q w_s (already factored)
  double lambda = 1.0;      ///< 1.0 long voids, 0.67 often quoted for circular
  double stiffness_N_per_m = 1.1e6;  ///< J
};

struct Bs8006Result {
  double strain = 0.0;            ///< self-consistent eps
  double tension_N_per_m = 0.0;   ///< T_rs = J eps
  double sag_m = 0.0;             ///< y = D sqrt(3 eps / 8), from eps = (8/3)(y/D)^2
  int iterations = 0;
  bool converged = false;
};

/// T_rs at a given strain.
double bs8006_tension(double lambda, double w_T, double D, double strain);

Bs8006Result bs8006_design(const Bs8006Input& in);

/// Bond length, two faces, rigid-plastic (§3):
/// L_b = f_n f_p T / (sigma_v (alpha_u tan delta_u + alpha_l tan delta_l)).
double bs8006_bond_length(double f_n, double f_p, double T, double sigma_v, double alpha_u,
                          double tan_delta_u, double alpha_l, double tan_delta_l);

}  // namespace voidspan::analytical
