// Parabolic membrane under a uniform vertical load per horizontal metre
// (analytical-methods.md §2.1): tensions, geometry and the unstretched length S0.
#pragma once

#include "analytical/design.h"

namespace voidspan::analytical {

struct ParabolaInput {
  double span_m = 2.0;          ///< L
  double load_Pa = 0.0;         ///< q
  double sag_m = 0.1;           ///< f > 0
  double stiffness_N_per_m = 1.1e6;  ///< J
  CavityStrain cavity_strain = CavityStrain::local;
  int quadrature_points = 64;   ///< Gauss-Legendre points for S0
};

struct ParabolaResult {
  double T_H = 0.0;          ///< q L^2 / (8 f)
  double tan_theta = 0.0;    ///< a = 4 f / L (edge slope)
  double theta = 0.0;        ///< edge angle
  double T_edge = 0.0;       ///< T_H sqrt(1 + a^2) = T_max
  double arc_length = 0.0;   ///< S = (L/2) sqrt(1 + a^2) + L^2/(8 f) asinh(a)
  double unstretched_length = 0.0;  ///< S0 under the selected cavity_strain
  double strain_centre = 0.0;  ///< T_H / J
  double strain_edge = 0.0;    ///< T_edge / J
};

/// Everything of §2.1 for one sag; S0 by Gauss-Legendre (local) or S/(1 + eps) (uniform).
ParabolaResult parabola(const ParabolaInput& in);

/// y(x) = f (1 - 4 x^2 / L^2), x from the centre (positive downwards).
double parabola_sag(double L, double f, double x);
/// T(x) = T_H sqrt(1 + (8 f x / L^2)^2).
double parabola_tension(double L, double f, double T_H, double x);

/// Unstretched length of the material between x = a and x = b (|a|, |b| <= L/2) for the
/// state `p` of input `in`: int sqrt(1 + y'^2) / (1 + eps(x)) dx, with eps(x) = T(x)/J
/// (local) or the uniform strain of the cavity_strain switch.
double parabola_unstretched_between(const ParabolaInput& in, const ParabolaResult& p, double a,
                                    double b);

/// The integrand of S0 (exposed for the independent adaptive-quadrature check).
double parabola_s0_integrand(const ParabolaInput& in, const ParabolaResult& p, double x);

}  // namespace voidspan::analytical
