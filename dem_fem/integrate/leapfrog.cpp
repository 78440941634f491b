#include "dem_fem/integrate/leapfrog.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem_fem/contacts/block_partition.h"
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


// Second-order ledger: time-centring of the contact work (derivation in energy.h).
// The leapfrog's kinetic energy changes exactly by
//   m/2 |v^{n+1/2}|^2 - m/2 |v^{n-1/2}|^2 = F^n . vbar^n dt,  vbar^n = (v^{n-1/2} + v^{n+1/2})/2,
// so every force does its work through vbar^n. The contact law books its dissipation
// with v^{n-1/2} (the velocity it sees); the difference for the part of the contact
// force that is not the normal spring, F_c = F - k_n delta n (dashpots, tangential
// spring and Coulomb cap), is -F_c . (v^{n+1/2} - v^{n-1/2}) dt/2 per step: an O(dt^2)
// term that does not cancel over a contact, i.e. an O(dt) ledger error. It is booked
// here, where both half-step velocities are at hand (one fma per DOF). Torques come
// only from tangential forces, so all of T is centred. The normal spring is left out:
// its v^{n-1/2} work error (k_n/2 |v_n dt|^2 per step, large) cancels its own
// centring exactly over the contact, and both are left out together.

/// One translational DOF: kick, drift, ledger terms. Written with the acceleration
/// a = F/m + g, so Cundall damping of the total force, F - alpha |F| sign(v), becomes
/// a - alpha |a| sign(v) and the step needs no mass (no division per sphere).
/// g_spring: the normal-spring part of f_contact (read only with the ledger).
template <bool Damped, bool Ledger>
inline void advance(double f_contact, [[maybe_unused]] double g_spring, double im, double g, double dt, double alpha,
                    double& v, double& x, BlockSums& bs) {
  const double a_free = f_contact * im + g;
  double a = a_free;
  const double v_old = v;
  if constexpr (Damped) a = local_damp(a, v_old, alpha);
  v = v_old + dt * a;
  x += dt * v;
  if constexpr (Ledger) {
    const double m = 1.0 / im;
    // Through vbar like every force (energy.h): sums to m g.(x^{N+1} + x^N)/2, the
    // potential at the half step N+1/2 where K^{N+1/2} lives.
    bs.gravity += m * g * 0.5 * (v_old + v) * dt;
    if constexpr (Damped) bs.damping += m * (a_free - a) * 0.5 * (v_old + v) * dt;
    bs.centring -= (f_contact - g_spring) * (v - v_old) * 0.5 * dt;
  }
}

template <bool Damped, bool Ledger>
inline void spin(double t_contact, double ii, double dt, double alpha, double& w, BlockSums& bs) {
  double t = t_contact;
  const double w_old = w;
  if constexpr (Damped) t = local_damp(t, w_old, alpha);
  w = w_old + dt * t * ii;
  if constexpr (Ledger && Damped) bs.damping += (t_contact - t) * 0.5 * (w_old + w) * dt;
  if constexpr (Ledger) bs.centring -= t_contact * (w - w_old) * 0.5 * dt;
}

template <Dofs D, bool Damped, bool Ledger>
void integrate_range(SimulationState& s, std::size_t first, std::size_t last, BlockSums& out) {
  ParticleStore& p = s.p;
  const NeighborState& nb = s.neighbors;
  const double dt = s.dt, alpha = s.local_alpha, gx = s.gx, gy = s.gy, gz = s.gz;
  const double lo0 = s.domain_min[0], lo1 = s.domain_min[1], lo2 = s.domain_min[2];
  const double hi0 = s.domain_max[0], hi1 = s.domain_max[1], hi2 = s.domain_max[2];
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  double* __restrict z = p.z.data();
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  double* __restrict wx = p.wx.data();
  double* __restrict wy = p.wy.data();
  double* __restrict wz = p.wz.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict fz = p.fz.data();
  const double* __restrict tx = p.tx.data();
  const double* __restrict ty = p.ty.data();
  const double* __restrict tz = p.tz.data();
  const double* __restrict im_ = p.inv_mass.data();
  const double* __restrict ii_ = p.inv_inertia.data();
  const double* __restrict x0 = nb.x0.data();
  const double* __restrict y0 = nb.y0.data();
  const double* __restrict z0 = nb.z0.data();
  double* __restrict gsx = Ledger ? s.ledger_gx.data() : nullptr;
  double* __restrict gsy = Ledger ? s.ledger_gy.data() : nullptr;
  double* __restrict gsz = Ledger ? s.ledger_gz.data() : nullptr;
  const long b0 = static_cast<long>(first / kReduceBlock), b1 = static_cast<long>((last + kReduceBlock - 1) / kReduceBlock);
  const long nblk = std::max(0L, b1 - b0);
  std::vector<BlockSums>& blocks = s.integrate_blocks;
  blocks.assign(static_cast<std::size_t>(nblk), BlockSums{});
  const std::uint32_t* ib = s.pairs.i_begin.data();
  const std::size_t n = p.size();
#pragma omp parallel num_threads(s.threads) if ((last - first) >= s.parallel_min_light)
  {
    // The pair kernel's split of the spheres (block_partition.h): this core's caches
    // already hold their forces. A reduce block never straddles two threads' ranges.
    const auto [lo, hi] = thread_spheres(ib, n, omp_get_thread_num(), omp_get_num_threads());
    for (long b = 0; b < nblk; ++b) {
      const std::size_t start = static_cast<std::size_t>(b0 + b) * kReduceBlock;
      if (start < lo || start >= hi) continue;
      BlockSums bs;
    const std::size_t i0 = std::max(first, static_cast<std::size_t>(b0 + b) * kReduceBlock);
    const std::size_t i1 = std::min(last, static_cast<std::size_t>(b0 + b + 1) * kReduceBlock);
    double max_d2 = 0.0;
    bool outside = false;
    for (std::size_t i = i0; i < i1; ++i) {
      const double im = im_[i];
      double gs[3] = {0.0, 0.0, 0.0};
      if constexpr (Ledger) {
        gs[0] = gsx[i];
        gs[1] = gsy[i];
        gs[2] = gsz[i];
        gsx[i] = gsy[i] = gsz[i] = 0.0;  // cleared for the next step's kernels
      }
      // This sphere's ledger terms are summed apart and added to the block once, which
      // shortens the chain of dependent adds (integration 119 -> 113 us on the 10k bed).
      BlockSums one;
      if constexpr (D != Dofs::vertical) {
        advance<Damped, Ledger>(fx[i], gs[0], im, gx, dt, alpha, vx[i], x[i], one);
        advance<Damped, Ledger>(fy[i], gs[1], im, gy, dt, alpha, vy[i], y[i], one);
      }
      advance<Damped, Ledger>(fz[i], gs[2], im, gz, dt, alpha, vz[i], z[i], one);
      if constexpr (D == Dofs::all) {
        const double ii = ii_[i];
        spin<Damped, Ledger>(tx[i], ii, dt, alpha, wx[i], one);
        spin<Damped, Ledger>(ty[i], ii, dt, alpha, wy[i], one);
        spin<Damped, Ledger>(tz[i], ii, dt, alpha, wz[i], one);
      }
      if constexpr (Ledger) {
        bs.gravity += one.gravity;
        bs.damping += one.damping;
        bs.centring += one.centring;
      }
      const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
      max_d2 = std::max(max_d2, dx * dx + dy * dy + dz * dz);
      outside |= !(x[i] >= lo0 && x[i] <= hi0 && y[i] >= lo1 && y[i] <= hi1 && z[i] >= lo2 && z[i] <= hi2);
    }
    bs.max_disp2 = max_d2;
    bs.outside = outside;
    blocks[static_cast<std::size_t>(b)] = bs;
    }
  }
  for (const BlockSums& bs : blocks) {
    out.gravity += bs.gravity;
    out.damping += bs.damping;
    out.centring += bs.centring;
    out.max_disp2 = std::max(out.max_disp2, bs.max_disp2);
    out.outside = out.outside || bs.outside;
  }
}

template <bool Damped, bool Ledger>
void integrate_all_ranges(SimulationState& s, BlockSums& sums) {
  const SphereRanges& r = s.ranges;
  integrate_range<Dofs::all, Damped, Ledger>(s, r.first(SphereRanges::kFree), r.last(SphereRanges::kFree),
                                                     sums);
  if (r.first(SphereRanges::kNoRotation) < r.last(SphereRanges::kNoRotation))
    integrate_range<Dofs::translation, Damped, Ledger>(s, r.first(SphereRanges::kNoRotation),
                                                               r.last(SphereRanges::kNoRotation), sums);
  if (r.first(SphereRanges::kVertical) < r.last(SphereRanges::kVertical))
    integrate_range<Dofs::vertical, Damped, Ledger>(s, r.first(SphereRanges::kVertical),
                                                            r.last(SphereRanges::kVertical), sums);
  if constexpr (Ledger) {  // fixed spheres do not move: their spring sums are only cleared
    const std::size_t f0 = r.first(SphereRanges::kFixed), f1 = r.last(SphereRanges::kFixed);
    for (auto* g : {&s.ledger_gx, &s.ledger_gy, &s.ledger_gz})
      std::fill(g->begin() + static_cast<long>(f0), g->begin() + static_cast<long>(f1), 0.0);
  }
}

template <bool Damped, bool Ledger>
void integrate_spheres_stage(SimulationState& s) {
  BlockSums sums;
  integrate_all_ranges<Damped, Ledger>(s, sums);
  if constexpr (Ledger) {
    s.energy.gravity += sums.gravity;
    s.energy.local_damping += sums.damping;
    s.energy.centring += sums.centring;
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
  if (!s.nonfinite) return;
  // The step is abandoned before the integrators clear the kernels' normal-spring sums
  // (second-order ledger): clear them here, so a rewind and replay sums the same terms.
  for (auto* g : {&s.ledger_gx, &s.ledger_gy, &s.ledger_gz}) std::fill(g->begin(), g->end(), 0.0);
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
  s.nonfinite = false;
  throw NonFiniteFailure(os.str());
}

}  // namespace voidspan::dem
