#include "dem_fem/sheet/sheet_integrate.h"

#include <algorithm>
#include <cmath>

#include "dem_fem/model/local_damping.h"
#include "dem_fem/sheet/sheet_error.h"

namespace voidspan::dem {

namespace {

/// Cundall local damping of one component (fem-dem §3.4): the particles' law
/// (model/local_damping.h), so both sides of the coupling damp alike.
inline double damp(double f, double v, double alpha) { return local_damp(f, v, alpha); }

/// A node's ledger terms, without their common factor dt/2.
struct Terms {
  double external = 0, internal = 0, supports = 0, damping = 0, lag = 0;
};

/// One DOF. free = 1 integrates it; free = 0 sets the prescribed velocity vp (0 if
/// fixed) and books the reaction's work, which is what keeps the DOF on its path:
/// R vbar dt = dK + (f_int - f) vbar dt (R = m dv/dt - (f - f_int)).
template <bool Ledger>
inline void advance(double f, double fi, double im, double m, double free, double vp, double dt, double kick,
                    double alpha, double& v, double& x, Terms& t) {
  const double v_old = v;
  const double F = f - fi;
  const double Fd = damp(F, v_old, alpha);
  const double v_new = free * (v_old + kick * Fd * im) + (1.0 - free) * vp;
  v = v_new;
  x += dt * v_new;
  if constexpr (Ledger) {
    const double vs = v_old + v_new;  // 2 vbar
    t.external += f * vs;
    t.internal += fi * vs;
    t.lag += fi * v_new;
    t.damping += free * (F - Fd) * vs;
    // dK = m (v_new^2 - v_old^2) / 2 = (m (v_new - v_old) / k) vs (k / 2), k the kick.
    t.supports += (1.0 - free) * (m * (v_new - v_old) / kick + fi - f) * vs;
  }
}

template <bool Ledger>
void integrate(SheetStore& s, SheetGather& g, double dt, double kick, double alpha) {
  const std::size_t n = s.node_count();
  constexpr auto kFree = static_cast<std::uint8_t>(Motion::free);
  for_each_sheet_block(g, n, [&](std::size_t b, std::size_t i0, std::size_t i1) {
    Terms t;
    for (std::size_t i = i0; i < i1; ++i) {
      const double im = s.inv_mass[i], m = s.mass[i];
      advance<Ledger>(s.fx[i], s.fint_x[i], im, m, s.motion_x[i] == kFree ? 1.0 : 0.0, s.v_prescribed_x[i], dt, kick, alpha,
                      s.vx[i], s.x[i], t);
      advance<Ledger>(s.fy[i], s.fint_y[i], im, m, s.motion_y[i] == kFree ? 1.0 : 0.0, s.v_prescribed_y[i], dt, kick, alpha,
                      s.vy[i], s.y[i], t);
      advance<Ledger>(s.fz[i], s.fint_z[i], im, m, s.motion_z[i] == kFree ? 1.0 : 0.0, s.v_prescribed_z[i], dt, kick, alpha,
                      s.vz[i], s.z[i], t);
    }
    if constexpr (Ledger) {
      double* out = &g.block_sums[b * kSheetBlockTerms];
      out[0] = t.external, out[1] = t.internal, out[2] = t.supports, out[3] = t.damping, out[4] = t.lag;
    }
  });
  if constexpr (Ledger) {
    const std::size_t nb = sheet_block_count(n);
    const double h = 0.5 * dt;
    s.ledger.work_external_J += h * sum_sheet_blocks(g, nb, 0);
    s.ledger.work_internal_J += h * sum_sheet_blocks(g, nb, 1);
    s.ledger.work_supports_J += h * sum_sheet_blocks(g, nb, 2);
    s.ledger.damping_J += h * sum_sheet_blocks(g, nb, 3);
    s.ledger.elastic_lag_J = h * sum_sheet_blocks(g, nb, 4);
  }
}

}  // namespace

void clear_sheet_forces(SheetStore& s) {
  std::fill(s.fx.begin(), s.fx.end(), 0.0);
  std::fill(s.fy.begin(), s.fy.end(), 0.0);
  std::fill(s.fz.begin(), s.fz.end(), 0.0);
}

void integrate_sheet(SheetStore& s, SheetGather& g, const SheetIntegrateDef& d) {
  if (!(d.dt_s > 0.0) || !std::isfinite(d.dt_s)) throw SheetError("dt_s", "must be > 0 and finite");
  if (!(d.local_damping >= 0.0 && d.local_damping < 1.0)) throw SheetError("local_damping", "must be in [0, 1)");
  if (!(d.kick_s >= 0.0) || !std::isfinite(d.kick_s)) throw SheetError("kick_s", "must be >= 0 and finite");
  const double kick = d.kick_s > 0.0 ? d.kick_s : d.dt_s;
  if (d.ledger)
    integrate<true>(s, g, d.dt_s, kick, d.local_damping);
  else
    integrate<false>(s, g, d.dt_s, kick, d.local_damping);
}

std::size_t sheet_step(SheetStore& s, SheetGather& g, const SheetForceStep& st, const SheetIntegrateDef& d) {
  clear_sheet_forces(s);
  SheetForceStep fs = st;
  fs.dt_s = d.dt_s;  // the break energy at x^{n-1/2}, where the ledger's work reaches
  const std::size_t breaks = compute_sheet_forces(s, g, fs);
  integrate_sheet(s, g, d);
  return breaks;
}

}  // namespace voidspan::dem
