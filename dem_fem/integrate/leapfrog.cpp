#include "dem_fem/integrate/leapfrog.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <sstream>

#include "dem_fem/store/pair_store.h"
#include "dem_fem/model/simd_clones.h"
#include "dem_fem/model/local_damping.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

enum class Dofs { all, translation, vertical };

/// The step's scalars, passed by value into the vectorised loop.
struct StepConstants {
  double dt, kick, alpha, gx, gy, gz;  // kick: SimulationState::kick_dt()
  double lo[3], hi[3];  // domain box
};

// Second-order ledger: time-centring of the contact work (derivation in energy.h).
// The leapfrog's kinetic energy changes exactly by
//   m/2 |v^{n+1/2}|^2 - m/2 |v^{n-1/2}|^2 = F^n . vbar^n dt,  vbar^n = (v^{n-1/2} + v^{n+1/2})/2,
// so every force does its work through vbar^n. The contact law books its dissipation
// with v^{n-1/2} (the velocity it sees); the difference, -F . (v^{n+1/2} - v^{n-1/2}) dt/2
// per step, is an O(dt^2) term that does not cancel over a contact, i.e. an O(dt)
// ledger error. It is booked here, where both half-step velocities are at hand (one
// fma per DOF), for the whole contact force and torque. The normal spring needs no
// centring (energy.h); the kernels book the opposite of its share per contact.

/// A sphere's ledger terms, without their common factor dt/2 (applied once per sphere).
struct DofSums {
  double damping = 0.0;  // (F_damp) . (v^- + v^+), F_damp the force Cundall damping removed
  double contact = 0.0;  // F_contact . (v^+ - v^-)
};

/// One translational DOF: kick, drift, ledger terms. Written with the acceleration
/// a = F/m + g, so Cundall damping of the total force, F - alpha |F| sign(v), becomes
/// a - alpha |a| sign(v) and the step needs no mass (no division per sphere unless the
/// ledger books damping: m is read only then).
template <bool Damped, bool Ledger>
inline void advance(double f_contact, double im, [[maybe_unused]] double m, double g, double dt, double kick,
                    double alpha, double& v, double& x, DofSums& ds) {
  const double a_free = f_contact * im + g;
  double a = a_free;
  const double v_old = v;
  if constexpr (Damped) a = local_damp(a, v_old, alpha);
  v = v_old + kick * a;
  x += dt * v;
  if constexpr (Ledger) {
    // Gravity's work needs no term here: it is a state function (energy.cpp).
    if constexpr (Damped) ds.damping += m * (a_free - a) * (v_old + v);
    ds.contact += f_contact * (v - v_old);
  }
}

template <bool Damped, bool Ledger>
inline void spin(double t_contact, double ii, double kick, double alpha, double& w, DofSums& ds) {
  double t = t_contact;
  const double w_old = w;
  if constexpr (Damped) t = local_damp(t, w_old, alpha);
  w = w_old + kick * t * ii;
  if constexpr (Ledger && Damped) ds.damping += (t_contact - t) * (w_old + w);
  if constexpr (Ledger) ds.contact += t_contact * (w - w_old);
}

/// Pointers into the stores for one integrated range.
struct SphereArrays {
  double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz;
  const double *fx, *fy, *fz, *tx, *ty, *tz, *im, *ii, *x0, *y0, *z0;
};

/// Bits of BlockTerms::outside.
constexpr std::uint8_t kOutside = 1, kNonFinite = 2;

/// Per-sphere terms of one reduce block, written by the update loop and summed after it:
/// with no reduction inside, the update loop vectorises (the leapfrog is a few flops per
/// load, so scalar code was latency-bound on its chains of ledger adds).
struct alignas(64) BlockTerms {
  double damping[kReduceBlock], centring[kReduceBlock], disp2[kReduceBlock];
  std::uint8_t outside[kReduceBlock];
};

/// Integrates spheres [i0, i1) of one reduce block, leaving the per-sphere ledger terms,
/// squared displacements since x0 (the sublist epoch's start, neighbors/active_pairs.h) and
/// outside flags in t[0 .. i1 - i0).
template <Dofs D, bool Damped, bool Ledger>
VOIDSPAN_SIMD_CLONES void update_block(const SphereArrays& a, const StepConstants& c, std::size_t i0, std::size_t i1,
                                       BlockTerms& t) {
  double* __restrict x = a.x;
  double* __restrict y = a.y;
  double* __restrict z = a.z;
  double* __restrict vx = a.vx;
  double* __restrict vy = a.vy;
  double* __restrict vz = a.vz;
  double* __restrict wx = a.wx;
  double* __restrict wy = a.wy;
  double* __restrict wz = a.wz;
  const double* __restrict fx = a.fx;
  const double* __restrict fy = a.fy;
  const double* __restrict fz = a.fz;
  const double* __restrict tx = a.tx;
  const double* __restrict ty = a.ty;
  const double* __restrict tz = a.tz;
  const double* __restrict im_ = a.im;
  const double* __restrict ii_ = a.ii;
  const double* __restrict x0 = a.x0;
  const double* __restrict y0 = a.y0;
  const double* __restrict z0 = a.z0;
  double* __restrict td = t.damping;
  double* __restrict tc = t.centring;
  double* __restrict t2 = t.disp2;
  std::uint8_t* __restrict to = t.outside;
  const double dt = c.dt, kick = c.kick, alpha = c.alpha;
#pragma GCC ivdep
  for (std::size_t i = i0; i < i1; ++i) {
    const std::size_t q = i - i0;
    const double im = im_[i];
    const double m = Ledger && Damped ? 1.0 / im : 0.0;
    DofSums one;
    if constexpr (D != Dofs::vertical) {
      advance<Damped, Ledger>(fx[i], im, m, c.gx, dt, kick, alpha, vx[i], x[i], one);
      advance<Damped, Ledger>(fy[i], im, m, c.gy, dt, kick, alpha, vy[i], y[i], one);
    }
    advance<Damped, Ledger>(fz[i], im, m, c.gz, dt, kick, alpha, vz[i], z[i], one);
    if constexpr (D == Dofs::all) {
      const double ii = ii_[i];
      spin<Damped, Ledger>(tx[i], ii, kick, alpha, wx[i], one);
      spin<Damped, Ledger>(ty[i], ii, kick, alpha, wy[i], one);
      spin<Damped, Ledger>(tz[i], ii, kick, alpha, wz[i], one);
    }
    if constexpr (Ledger) {
      // Damping works through v-bar; the contact force's centring is -F.(v^+ - v^-) dt/2.
      if constexpr (Damped) td[q] = 0.5 * dt * one.damping;
      tc[q] = -0.5 * dt * one.contact;
    }
    const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
    t2[q] = dx * dx + dy * dy + dz * dz;
    // & not &&: no branch in the loop (NaN compares false, so it counts as outside).
    const bool inside = (x[i] >= c.lo[0]) & (x[i] <= c.hi[0]) & (y[i] >= c.lo[1]) & (y[i] <= c.hi[1]) &
                        (z[i] >= c.lo[2]) & (z[i] <= c.hi[2]);
    // The one finite check of the forces (every producer has added to them by now):
    // f * 0 is 0 for a finite f and NaN otherwise.
    const double probe = fx[i] * 0.0 + fy[i] * 0.0 + fz[i] * 0.0 + tx[i] * 0.0 + ty[i] * 0.0 + tz[i] * 0.0;
    to[q] = static_cast<std::uint8_t>((inside ? 0 : kOutside) | (probe == 0.0 ? 0 : kNonFinite));
  }
}

/// Sums the block's per-sphere terms in kLanes interleaved partial sums, combined in lane
/// order: a fixed order (the blocks do not depend on the thread count) that vectorises.
template <bool Damped, bool Ledger>
BlockSums reduce_block(BlockTerms& t, std::size_t nq) {
  constexpr std::size_t kLanes = 8;
  const std::size_t padded = (nq + kLanes - 1) / kLanes * kLanes;
  for (std::size_t q = nq; q < padded; ++q) {
    t.damping[q] = t.centring[q] = t.disp2[q] = 0.0;
    t.outside[q] = 0;
  }
  double d[kLanes] = {}, c[kLanes] = {}, m[kLanes] = {};
  unsigned o = 0;
  for (std::size_t q = 0; q < padded; q += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      if constexpr (Ledger && Damped) d[l] += t.damping[q + l];
      if constexpr (Ledger) c[l] += t.centring[q + l];
      m[l] = m[l] < t.disp2[q + l] ? t.disp2[q + l] : m[l];
      o |= t.outside[q + l];
    }
  }
  BlockSums bs;
  for (std::size_t l = 0; l < kLanes; ++l) {
    bs.damping += d[l];
    bs.centring += c[l];
    bs.max_disp2 = std::max(bs.max_disp2, m[l]);
  }
  bs.outside = (o & kOutside) != 0;
  bs.nonfinite = (o & kNonFinite) != 0;
  return bs;
}

/// The integrated mobility ranges, in the order their block sums are added.
constexpr SphereRanges::Range kIntegrated[] = {SphereRanges::kFree, SphereRanges::kNoRotation, SphereRanges::kVertical};
constexpr std::size_t kRanges = std::size(kIntegrated);

template <Dofs D, bool Damped, bool Ledger>
void integrate_part(SimulationState& s, std::size_t i0, std::size_t i1, BlockSums& out) {
  ParticleStore& p = s.p;
  const NeighborState& nb = s.neighbors;
  const SphereArrays a{p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
                       p.wx.data(), p.wy.data(), p.wz.data(), p.fx.data(), p.fy.data(), p.fz.data(),
                       p.tx.data(), p.ty.data(), p.tz.data(), p.inv_mass.data(), p.inv_inertia.data(),
                       nb.x0.data(), nb.y0.data(), nb.z0.data()};
  const StepConstants c{s.dt, s.kick_dt(), s.local_alpha, s.gx, s.gy, s.gz,
                        {s.domain_min[0], s.domain_min[1], s.domain_min[2]},
                        {s.domain_max[0], s.domain_max[1], s.domain_max[2]}};
  BlockTerms terms;
  update_block<D, Damped, Ledger>(a, c, i0, i1, terms);
  out = reduce_block<Damped, Ledger>(terms, i1 - i0);
}

/// Block b's part of each integrated range: one set of partial sums per (range, block).
template <bool Damped, bool Ledger>
void integrate_block(SimulationState& s, std::size_t b, std::uint32_t) {
  static_assert(kReduceBlock == kScatterBlock, "the integration's reduce blocks are the scatter blocks");
  const std::size_t nblocks = s.integrate_blocks.size() / kRanges;
  const std::size_t start = b * kReduceBlock, end = start + kReduceBlock;
  for (std::size_t r = 0; r < kRanges; ++r) {
    const std::size_t i0 = std::max(start, s.ranges.first(kIntegrated[r])), i1 = std::min(end, s.ranges.last(kIntegrated[r]));
    if (i0 >= i1) continue;
    BlockSums& out = s.integrate_blocks[r * nblocks + b];
    if (r == 0) integrate_part<Dofs::all, Damped, Ledger>(s, i0, i1, out);
    else if (r == 1) integrate_part<Dofs::translation, Damped, Ledger>(s, i0, i1, out);
    else integrate_part<Dofs::vertical, Damped, Ledger>(s, i0, i1, out);
  }
}

void integrate_prepare(SimulationState& s) {
  s.integrate_blocks.assign(kRanges * ((s.p.size() + kReduceBlock - 1) / kReduceBlock), BlockSums{});
}

/// The blocks' sums, range by range in block order (a fixed order: the blocks do not
/// depend on the thread count).
template <bool Ledger>
void integrate_finish(SimulationState& s) {
  const std::size_t nblocks = s.integrate_blocks.size() / kRanges;
  BlockSums sums;
  for (std::size_t r = 0; r < kRanges; ++r) {
    const std::size_t first = s.ranges.first(kIntegrated[r]), last = s.ranges.last(kIntegrated[r]);
    if (first >= last) continue;
    for (std::size_t b = first / kReduceBlock; b < (last + kReduceBlock - 1) / kReduceBlock; ++b) {
      const BlockSums& bs = s.integrate_blocks[r * nblocks + b];
      sums.damping += bs.damping;
      sums.centring += bs.centring;
      sums.max_disp2 = std::max(sums.max_disp2, bs.max_disp2);
      sums.outside = sums.outside || bs.outside;
      sums.nonfinite = sums.nonfinite || bs.nonfinite;
    }
  }
  if constexpr (Ledger) {
    s.energy.local_damping += sums.damping;
    s.energy.centring += sums.centring;
  }
  s.neighbors.max_disp2 = std::max(s.neighbors.max_disp2, sums.max_disp2);
  s.left_domain = s.left_domain || sums.outside;
  s.nonfinite = s.nonfinite || sums.nonfinite;
}

template <bool Damped, bool Ledger>
BlockPhase integrate_phase() {
  return BlockPhase{&integrate_prepare, &integrate_block<Damped, Ledger>, &integrate_finish<Ledger>};
}

}  // namespace

BlockPhase select_sphere_integrate_phase(bool local_damping, bool ledger) {
  if (local_damping) return ledger ? integrate_phase<true, true>() : integrate_phase<true, false>();
  return ledger ? integrate_phase<false, true>() : integrate_phase<false, false>();
}

void check_finite_stage(SimulationState& s) {
  const ParticleStore& p = s.p;
  if (!s.nonfinite) return;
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
