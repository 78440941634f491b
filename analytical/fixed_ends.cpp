#include "analytical/fixed_ends.h"

#include "analytical/roots.h"

namespace voidspan::analytical {

FixedEndsResult solve_fixed_ends(const ParabolaInput& in) {
  FixedEndsResult r;
  const double L = in.span_m;
  if (!(in.load_Pa > 0.0)) {  // no load: flat, unstressed sheet
    r.converged = true;
    return r;
  }
  auto g = [&](double f) {
    ParabolaInput p = in;
    p.sag_m = f;
    return parabola(p).unstretched_length - L;  // S0(f) increases from 0 with f
  };
  double lo = 1e-3 * L, hi = 0.5 * L;
  for (int i = 0; i < 200 && g(lo) >= 0.0; ++i) lo *= 0.5;
  if (g(lo) >= 0.0 || !expand_upper(g, hi, true)) return r;  // no bracket: not converged
  const RootResult root = find_root(g, lo, hi, RootTolerance{1e-15, 1e-15, 200});
  r.sag_m = root.x;
  r.iterations = root.iterations;
  r.converged = root.converged;
  ParabolaInput p = in;
  p.sag_m = root.x;
  r.membrane = parabola(p);
  return r;
}

}  // namespace voidspan::analytical
