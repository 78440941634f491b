#include "dem_fem/integrate/leapfrog.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem_fem/scene/errors.h"
#include "dem_fem/scene/simulation_state.h"

namespace voidspan::dem {

namespace {

/// Cundall local damping of one force component; returns the damped force.
/// The sign uses v^{n-1/2} (the classical form, fem-dem §3.4).
inline double local_damp(double f, double v, double alpha) {
  const double d = alpha * std::fabs(f);
  return v > 0.0 ? f - d : (v < 0.0 ? f + d : f);
}

enum class Dofs { all, translation, vertical };

struct BlockSums {
  double gravity = 0.0, damping = 0.0;
  double max_disp2 = 0.0;
  bool outside = false;
};

template <Dofs D, bool Damped, bool Ledger>
void integrate_range(SimulationState& s, std::size_t first, std::size_t last, BlockSums& out) {
  ParticleStore& p = s.p;
  const NeighborState& nb = s.neighbors;
  const double dt = s.dt, alpha = s.local_alpha;
  const double g[3] = {s.gx, s.gy, s.gz};
  const double lo[3] = {s.domain_min[0], s.domain_min[1], s.domain_min[2]};
  const double hi[3] = {s.domain_max[0], s.domain_max[1], s.domain_max[2]};
  double* const xs[3] = {p.x.data(), p.y.data(), p.z.data()};
  double* const vs[3] = {p.vx.data(), p.vy.data(), p.vz.data()};
  const double* const fs[3] = {p.fx.data(), p.fy.data(), p.fz.data()};
  const double* const x0[3] = {nb.x0.data(), nb.y0.data(), nb.z0.data()};
  double* const ws[3] = {p.wx.data(), p.wy.data(), p.wz.data()};
  const double* const ts[3] = {p.tx.data(), p.ty.data(), p.tz.data()};
  const long b0 = static_cast<long>(first / kReduceBlock), b1 = static_cast<long>((last + kReduceBlock - 1) / kReduceBlock);
  const long nblk = std::max(0L, b1 - b0);
  std::vector<BlockSums> blocks(static_cast<std::size_t>(nblk));
#pragma omp parallel for schedule(static) num_threads(s.threads) if ((last - first) >= s.parallel_min)
  for (long b = 0; b < nblk; ++b) {
    BlockSums bs;
    const std::size_t i0 = std::max(first, static_cast<std::size_t>(b0 + b) * kReduceBlock);
    const std::size_t i1 = std::min(last, static_cast<std::size_t>(b0 + b + 1) * kReduceBlock);
    constexpr int a0 = D == Dofs::vertical ? 2 : 0;
    for (std::size_t i = i0; i < i1; ++i) {
      const double im = p.inv_mass[i];
      const double m = 1.0 / im;
      double d2 = 0.0;
      for (int a = a0; a < 3; ++a) {
        double f = fs[a][i] + m * g[a];
        const double v_old = vs[a][i];
        if constexpr (Damped) f = local_damp(f, v_old, alpha);
        const double v_new = v_old + dt * f * im;
        vs[a][i] = v_new;
        xs[a][i] += dt * v_new;
        if constexpr (Ledger) {
          bs.gravity += m * g[a] * v_new * dt;
          if constexpr (Damped) bs.damping += (fs[a][i] + m * g[a] - f) * 0.5 * (v_old + v_new) * dt;
        }
      }
      for (int a = 0; a < 3; ++a) {
        const double d = xs[a][i] - x0[a][i];
        d2 += d * d;
        bs.outside = bs.outside || !(xs[a][i] >= lo[a] && xs[a][i] <= hi[a]);
      }
      bs.max_disp2 = std::max(bs.max_disp2, d2);
      if constexpr (D == Dofs::all) {
        const double ii = p.inv_inertia[i];
        for (int a = 0; a < 3; ++a) {
          double t = ts[a][i];
          const double w_old = ws[a][i];
          if constexpr (Damped) t = local_damp(t, w_old, alpha);
          const double w_new = w_old + dt * t * ii;
          ws[a][i] = w_new;
          if constexpr (Ledger && Damped) bs.damping += (ts[a][i] - t) * 0.5 * (w_old + w_new) * dt;
        }
      }
    }
    blocks[static_cast<std::size_t>(b)] = bs;
  }
  for (const BlockSums& bs : blocks) {
    out.gravity += bs.gravity;
    out.damping += bs.damping;
    out.max_disp2 = std::max(out.max_disp2, bs.max_disp2);
    out.outside = out.outside || bs.outside;
  }
}

template <bool Damped, bool Ledger>
void integrate_spheres_stage(SimulationState& s) {
  BlockSums sums;
  const SphereRanges& r = s.ranges;
  integrate_range<Dofs::all, Damped, Ledger>(s, r.first(SphereRanges::kFree), r.last(SphereRanges::kFree), sums);
  if (r.first(SphereRanges::kNoRotation) < r.last(SphereRanges::kNoRotation))
    integrate_range<Dofs::translation, Damped, Ledger>(s, r.first(SphereRanges::kNoRotation),
                                                       r.last(SphereRanges::kNoRotation), sums);
  if (r.first(SphereRanges::kVertical) < r.last(SphereRanges::kVertical))
    integrate_range<Dofs::vertical, Damped, Ledger>(s, r.first(SphereRanges::kVertical),
                                                    r.last(SphereRanges::kVertical), sums);
  if constexpr (Ledger) {
    s.energy.gravity += sums.gravity;
    s.energy.local_damping += sums.damping;
  }
  s.neighbors.max_disp2 = std::max(s.neighbors.max_disp2, sums.max_disp2);
  s.left_domain = s.left_domain || sums.outside;
}

}  // namespace

StageFn select_sphere_integrate_stage(bool local_damping, bool ledger) {
  if (local_damping) return ledger ? &integrate_spheres_stage<true, true> : &integrate_spheres_stage<true, false>;
  return ledger ? &integrate_spheres_stage<false, true> : &integrate_spheres_stage<false, false>;
}

void check_finite_stage(SimulationState& s) {
  const ParticleStore& p = s.p;
  const long n = static_cast<long>(p.size());
  bool bad = false;
#pragma omp parallel for schedule(static) num_threads(s.threads) reduction(|| : bad) if (p.size() >= s.parallel_min)
  for (long il = 0; il < n; ++il) {
    const auto i = static_cast<std::size_t>(il);
    bad = bad || !std::isfinite(p.fx[i] + p.fy[i] + p.fz[i] + p.tx[i] + p.ty[i] + p.tz[i]);
  }
  if (!bad) return;
  std::ostringstream os;
  os << "non-finite force or torque at step " << s.step << " on sphere id(s)";
  int listed = 0;
  for (std::size_t i = 0; i < p.size() && listed < 20; ++i) {
    if (!std::isfinite(p.fx[i] + p.fy[i] + p.fz[i] + p.tx[i] + p.ty[i] + p.tz[i])) {
      os << ' ' << s.cold.id[i];
      ++listed;
    }
  }
  os << "; the state of step " << s.step << " (before the failing update) is kept";
  throw SimulationFailure(os.str());
}

}  // namespace voidspan::dem
