// Bracketed scalar root finding (GSL Brent) shared by every analytical method.
//
// Every function solved here is monotone on its domain, so the caller brackets the
// root first (expand_bracket) and only then calls find_root; a missing bracket is a
// physical outcome (regime) for the caller to report, never an abort inside GSL.
#pragma once

#include <gsl/gsl_math.h>

#include <utility>

namespace voidspan::analytical {

struct RootResult {
  double x = 0.0;
  int iterations = 0;
  bool converged = false;
};

struct RootTolerance {
  double abs = 1e-15;  ///< interval width test: |hi - lo| < abs + rel * min(|lo|, |hi|)
  double rel = 1e-15;
  int max_iterations = 200;
};

/// Brent on [lo, hi]; requires fn(lo) and fn(hi) of opposite sign (or one zero).
RootResult find_root_gsl(const gsl_function& fn, double lo, double hi, const RootTolerance& tol);

/// Convenience wrapper for any callable double(double), without allocation.
template <class F>
RootResult find_root(F& f, double lo, double hi, const RootTolerance& tol = {}) {
  gsl_function g;
  g.function = [](double x, void* p) { return (*static_cast<F*>(p))(x); };
  g.params = &f;
  return find_root_gsl(g, lo, hi, tol);
}

/// Geometric expansion of `hi` (hi *= factor) until f(hi) has the sign `want_positive`;
/// returns false when `max_steps` expansions do not reach it.
template <class F>
bool expand_upper(F& f, double& hi, bool want_positive, double factor = 2.0, int max_steps = 200) {
  for (int i = 0; i < max_steps; ++i) {
    const double v = f(hi);
    if ((v > 0.0) == want_positive || v == 0.0) return true;
    hi *= factor;
  }
  return false;
}

}  // namespace voidspan::analytical
