#include "analytical/membrane_parabola.h"

#include <cmath>

#include "analytical/gauss_legendre.h"

namespace voidspan::analytical {
namespace {

struct IntegrandParams {
  const ParabolaInput* in;
  const ParabolaResult* p;
};

double integrand_cb(double x, void* params) {
  const auto* ip = static_cast<const IntegrandParams*>(params);
  return parabola_s0_integrand(*ip->in, *ip->p, x);
}

}  // namespace

double parabola_sag(double L, double f, double x) { return f * (1.0 - 4.0 * x * x / (L * L)); }

double parabola_tension(double L, double f, double T_H, double x) {
  const double slope = 8.0 * f * x / (L * L);  // |y'(x)|
  return T_H * std::sqrt(1.0 + slope * slope);
}

double parabola_s0_integrand(const ParabolaInput& in, const ParabolaResult& p, double x) {
  const double L = in.span_m;
  const double slope = 8.0 * in.sag_m * x / (L * L);
  // sqrt rather than hypot: |y'| <= 4f/L is far from overflow and sqrt is several times faster.
  const double ds = std::sqrt(1.0 + slope * slope);
  const double J = in.stiffness_N_per_m;
  switch (in.cavity_strain) {
    case CavityStrain::local: return ds / (1.0 + p.T_H * ds / J);  // T(x) = T_H ds
    case CavityStrain::uniform_TH: return ds / (1.0 + p.strain_centre);
    case CavityStrain::uniform_Tedge: return ds / (1.0 + p.strain_edge);
  }
  return ds;
}

double parabola_unstretched_between(const ParabolaInput& in, const ParabolaResult& p, double a,
                                    double b) {
  IntegrandParams ip{&in, &p};
  gsl_function F{&integrand_cb, &ip};
  return gsl_integration_glfixed(&F, a, b, gauss_legendre_table(in.quadrature_points));
}

ParabolaResult parabola(const ParabolaInput& in) {
  ParabolaResult r;
  const double L = in.span_m, f = in.sag_m, q = in.load_Pa, J = in.stiffness_N_per_m;
  r.T_H = q * L * L / (8.0 * f);                      // §2.1, horizontal equilibrium of a half span
  r.tan_theta = 4.0 * f / L;                          // y'(L/2)
  r.theta = std::atan(r.tan_theta);
  const double sec = std::hypot(1.0, r.tan_theta);
  r.T_edge = r.T_H * sec;
  r.arc_length = 0.5 * L * sec + L * L / (8.0 * f) * std::asinh(r.tan_theta);
  r.strain_centre = r.T_H / J;
  r.strain_edge = r.T_edge / J;
  switch (in.cavity_strain) {
    case CavityStrain::local:
      r.unstretched_length = parabola_unstretched_between(in, r, -0.5 * L, 0.5 * L);
      break;
    case CavityStrain::uniform_TH: r.unstretched_length = r.arc_length / (1.0 + r.strain_centre); break;
    case CavityStrain::uniform_Tedge: r.unstretched_length = r.arc_length / (1.0 + r.strain_edge); break;
  }
  return r;
}

}  // namespace voidspan::analytical
