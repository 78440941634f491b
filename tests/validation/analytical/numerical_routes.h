// Independent numerical routes for the closed forms of the analytical module:
// the anchorage by shooting on J u'' = tau(u) with a GSL ODE solver, and the
// unstretched length by adaptive quadrature (gsl_integration_qag).
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

namespace voidspan::analytical::numerical {

// physics.md: closed forms to ~1e-9 relative against these routes. The ODE runs at 1e-14
// local tolerance; the kink of tau(u) at U0 costs a few digits. The anchorages dominate
// the whole Briançon-Villard route too (coupled_numerical_test.cpp).
inline constexpr double kOdeTol = 1e-9;

struct FrictionLaw {
  double J, tau_max, U0;
  double tau(double u) const { return tau_max * std::min(u / U0, 1.0); }  // §6.3 item 4
};

// State along Y = LG - X (from the free end): y = {u, T}, du/dY = T/J, dT/dY = tau(u)
// (J u'' = tau with T = -J du/dX).
inline int anchorage_rhs(double, const double y[], double dydt[], void* p) {
  const auto* law = static_cast<const FrictionLaw*>(p);
  dydt[0] = y[1] / law->J;
  dydt[1] = law->tau(y[0]);
  return GSL_SUCCESS;
}

/// Integrates from the free end (u = u_end, T = 0) to each Y in `Ys` (ascending) and
/// returns {u, T} there. Error control is scaled per component (U0 for u, tau_max x 1 m
/// for T) so that the zero initial tension does not stall the step control.
inline std::vector<std::array<double, 2>> integrate(const FrictionLaw& law, double u_end,
                                                     const std::vector<double>& Ys) {
  gsl_odeiv2_system sys{anchorage_rhs, nullptr, 2, const_cast<FrictionLaw*>(&law)};
  const double scale[2] = {law.U0, law.tau_max};
  gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_scaled_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-15,
                                                            1e-14, 1.0, 0.0, scale);
  double y[2] = {u_end, 0.0}, t = 0.0;
  std::vector<std::array<double, 2>> out;
  for (double Y : Ys) {
    if (Y > t && gsl_odeiv2_driver_apply(d, &t, Y, y) != GSL_SUCCESS) {
      gsl_odeiv2_driver_free(d);
      throw std::runtime_error("ODE integration failed");
    }
    out.push_back({y[0], y[1]});
  }
  gsl_odeiv2_driver_free(d);
  return out;
}

struct ShotAnchorage {
  double length;   ///< integrated length (LG, or a long stand-in for infinite)
  double u_end;    ///< free-end displacement found by shooting
  double U;        ///< edge displacement
};

/// Shooting on ln(u_end) so that T(edge) = T_A. `length` empty = infinite, replaced by
/// T_A/tau_max (> plastic length) + 45/lambda: the tail left out is e^-45 ~ 3e-20 of U0.
inline ShotAnchorage shoot(const FrictionLaw& law, double T_A, std::optional<double> length) {
  const double lambda = std::sqrt(law.tau_max / law.U0 / law.J);
  const double LG = length ? *length : T_A / law.tau_max + 45.0 / lambda;
  auto T_edge_minus = [&](double w) { return integrate(law, std::exp(w), {LG})[0][1] - T_A; };
  struct Ctx { decltype(T_edge_minus)* f; };
  Ctx ctx{&T_edge_minus};
  gsl_function F{[](double w, void* p) { return (*static_cast<Ctx*>(p)->f)(w); }, &ctx};
  double lo = std::log(law.U0) - 250.0, hi = std::log(law.U0);  // u_end = U0: fully plastic
  if (!(T_edge_minus(lo) < 0.0 && T_edge_minus(hi) > 0.0)) throw std::runtime_error("shoot: no bracket");
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, lo, hi);
  for (int i = 0; i < 300; ++i) {
    gsl_root_fsolver_iterate(s);
    if (gsl_root_fsolver_x_upper(s) - gsl_root_fsolver_x_lower(s) < 1e-15) break;
  }
  const double w = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  return {LG, std::exp(w), integrate(law, std::exp(w), {LG})[0][0]};
}

/// {T, u} at distance X from the edge of a shot anchorage.
inline std::array<double, 2> shot_state_at(const FrictionLaw& law, const ShotAnchorage& a, double X) {
  const auto s = integrate(law, a.u_end, {a.length - X});
  return {s[0][1], s[0][0]};
}

/// Adaptive 61-point Gauss-Kronrod quadrature to relative 1e-13 of any integrand.
template <class F>
double adaptive_integral(F& f, double a, double b) {
  gsl_function G{[](double x, void* p) { return (*static_cast<F*>(p))(x); }, &f};
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
  double result = 0.0, err = 0.0;
  gsl_integration_qag(&G, a, b, 0.0, 1e-13, 1000, GSL_INTEG_GAUSS61, w, &result, &err);
  gsl_integration_workspace_free(w);
  return result;
}

}  // namespace voidspan::analytical::numerical
