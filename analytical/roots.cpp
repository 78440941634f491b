#include "analytical/roots.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace voidspan::analytical {
namespace {

struct SolverDeleter {
  void operator()(gsl_root_fsolver* s) const { gsl_root_fsolver_free(s); }
};
using SolverPtr = std::unique_ptr<gsl_root_fsolver, SolverDeleter>;

// One Brent workspace per nesting level and thread, allocated once: the coupled
// solve nests a root (anchorage elastic length) inside a root (sag), and a sweep
// runs thousands of designs, so no allocation happens inside the solve loop.
constexpr int kMaxNesting = 4;
thread_local std::array<SolverPtr, kMaxNesting> t_solvers;
thread_local int t_depth = 0;

struct DepthGuard {
  DepthGuard() { ++t_depth; }
  ~DepthGuard() { --t_depth; }
};

}  // namespace

RootResult find_root_gsl(const gsl_function& fn, double lo, double hi, const RootTolerance& tol) {
  RootResult r;
  const double flo = GSL_FN_EVAL(&fn, lo);
  const double fhi = GSL_FN_EVAL(&fn, hi);
  if (flo == 0.0) return {lo, 0, true};
  if (fhi == 0.0) return {hi, 0, true};
  if ((flo > 0.0) == (fhi > 0.0) || std::isnan(flo) || std::isnan(fhi))
    throw std::logic_error("find_root: root not bracketed (caller must bracket first)");
  if (t_depth >= kMaxNesting) throw std::logic_error("find_root: nesting too deep");
  DepthGuard guard;
  SolverPtr& slot = t_solvers[static_cast<std::size_t>(t_depth - 1)];
  if (!slot) slot.reset(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  gsl_root_fsolver* s = slot.get();
  gsl_function f = fn;
  gsl_root_fsolver_set(s, &f, lo, hi);
  for (r.iterations = 1; r.iterations <= tol.max_iterations; ++r.iterations) {
    const int status = gsl_root_fsolver_iterate(s);
    r.x = gsl_root_fsolver_root(s);
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    if (status != GSL_SUCCESS) break;
    // GSL's Brent collapses the interval onto an exact zero, so one test suffices.
    if (std::fabs(b - a) < tol.abs + tol.rel * std::fmin(std::fabs(a), std::fabs(b))) {
      r.converged = true;
      return r;
    }
  }
  return r;
}

}  // namespace voidspan::analytical
