#include "dem_fem/clusters/cluster_integrate.h"

#include <algorithm>
#include <cstdint>
#include <cmath>

#include "dem_fem/model/quaternion.h"
#include "dem_fem/model/simd_clones.h"
#include "dem_fem/model/local_damping.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

/// The rotation's ledger terms of one reduce block, summed after the vector loop.
struct alignas(64) ClusterTerms {
  double damping[kReduceBlock], centring[kReduceBlock];
};

/// Translation of cluster c.
template <bool Damped, bool Ledger>
void translate_one(SimulationState& s, std::size_t c, BlockSums& sums) {
  ClusterStore& cs = s.clusters;
  const double dt = s.dt, kick = s.kick_dt(), alpha = s.local_alpha;
  const auto mob = static_cast<Mobility>(cs.mobility[c]);
  if (mob == Mobility::fixed) return;
  const double m = cs.mass[c], im = cs.inv_mass[c];
  const double g[3] = {s.gx, s.gy, s.gz};
  double* const v[3] = {&cs.vx[c], &cs.vy[c], &cs.vz[c]};
  double* const x[3] = {&cs.x[c], &cs.y[c], &cs.z[c]};
  const double F[3] = {cs.fx[c], cs.fy[c], cs.fz[c]};
  for (int a = mob == Mobility::vertical_only ? 2 : 0; a < 3; ++a) {
    double f = F[a] + m * g[a];
    const double v_old = *v[a];
    if constexpr (Damped) f = local_damp(f, v_old, alpha);
    *v[a] = v_old + kick * f * im;
    *x[a] += dt * *v[a];
    if constexpr (Ledger) {
      if constexpr (Damped) sums.damping += (F[a] + m * g[a] - f) * 0.5 * (v_old + *v[a]) * dt;
      // Second-order ledger (energy.h, leapfrog.cpp): the contact force works through
      // v-bar; the contact law booked it with v^{n-1/2}.
      sums.centring -= F[a] * (*v[a] - v_old) * 0.5 * dt;
    }
  }
}

/// Rotation of the free clusters of [c0, c1), one vector lane per cluster: no indexed
/// access and no branch (the others keep their state through selects).
///   L^n = L^{n-1/2} + dt/2 T,  w_b^n = I^-1 R(q^n)^T L^n,  q^{n+1/2} = q^n + dt/2 * 1/2 q^n (x) w_b^n
///   L^{n+1/2} = L^{n-1/2} + dt T,  w_b^{n+1/2} = I^-1 R(q^{n+1/2})^T L^{n+1/2}
/// with the step's kick k (SimulationState::kick_dt) for dt in the two L updates:
/// L^n = L + (k - dt/2) T, L^{n+1/2} = L + k T; the first step (k = dt/2) starts from
/// the given L(0) = L^0.
///   q^{n+1} = normalise(q^n + dt * 1/2 q^{n+1/2} (x) w_b^{n+1/2}),  w^{n+1/2} = R(q^{n+1}) w_b^{n+1/2}
/// (fem-dem §3.2). Same operations in the same order as one cluster at a time.
template <bool Damped, bool Ledger>
VOIDSPAN_SIMD_CLONES void rotate_block(ClusterStore& cs, std::size_t c0, std::size_t c1, double dt, double kick,
                                       double alpha, ClusterTerms& t) {
  const double to_mid = kick - 0.5 * dt;  // exactly dt/2 when kick = dt
  double* __restrict Lx = cs.Lx.data();
  double* __restrict Ly = cs.Ly.data();
  double* __restrict Lz = cs.Lz.data();
  double* __restrict wx = cs.wx.data();
  double* __restrict wy = cs.wy.data();
  double* __restrict wz = cs.wz.data();
  double* __restrict qw = cs.qw.data();
  double* __restrict qx = cs.qx.data();
  double* __restrict qy = cs.qy.data();
  double* __restrict qz = cs.qz.data();
  const double* __restrict tx = cs.tx.data();
  const double* __restrict ty = cs.ty.data();
  const double* __restrict tz = cs.tz.data();
  const double* __restrict i1 = cs.inv_i1.data();
  const double* __restrict i2 = cs.inv_i2.data();
  const double* __restrict i3 = cs.inv_i3.data();
  const std::int32_t* __restrict mob = cs.mobility.data();
  double* __restrict td = t.damping;
  double* __restrict tc = t.centring;
#pragma GCC ivdep
  for (std::size_t c = c0; c < c1; ++c) {
    const std::size_t q_ = c - c0;
    const bool free = mob[c] == static_cast<std::int32_t>(Mobility::free);
    const double T0[3] = {tx[c], ty[c], tz[c]};
    double T[3] = {T0[0], T0[1], T0[2]};
    const double w_old[3] = {wx[c], wy[c], wz[c]};
    if constexpr (Damped)
      for (int a = 0; a < 3; ++a) T[a] = local_damp(T[a], w_old[a], alpha);
    const Quat q{qw[c], qx[c], qy[c], qz[c]};
    const double Lh[3] = {Lx[c] + to_mid * T[0], Ly[c] + to_mid * T[1], Lz[c] + to_mid * T[2]};
    double bx, by, bz;
    rotate_inverse(q, Lh[0], Lh[1], Lh[2], bx, by, bz);
    bx *= i1[c];
    by *= i2[c];
    bz *= i3[c];
    const Quat dq = mul_pure(q, bx, by, bz);
    const double hh = 0.25 * dt;
    const Quat qh{q.w + hh * dq.w, q.x + hh * dq.x, q.y + hh * dq.y, q.z + hh * dq.z};
    const double L1[3] = {Lx[c] + kick * T[0], Ly[c] + kick * T[1], Lz[c] + kick * T[2]};
    rotate_inverse(qh, L1[0], L1[1], L1[2], bx, by, bz);
    bx *= i1[c];
    by *= i2[c];
    bz *= i3[c];
    const Quat dq2 = mul_pure(qh, bx, by, bz);
    const Quat qn = normalised(Quat{q.w + 0.5 * dt * dq2.w, q.x + 0.5 * dt * dq2.x, q.y + 0.5 * dt * dq2.y,
                                    q.z + 0.5 * dt * dq2.z});
    double w_new[3];
    rotate(qn, bx, by, bz, w_new[0], w_new[1], w_new[2]);
    Lx[c] = free ? L1[0] : Lx[c];
    Ly[c] = free ? L1[1] : Ly[c];
    Lz[c] = free ? L1[2] : Lz[c];
    qw[c] = free ? qn.w : q.w;
    qx[c] = free ? qn.x : q.x;
    qy[c] = free ? qn.y : q.y;
    qz[c] = free ? qn.z : q.z;
    wx[c] = free ? w_new[0] : w_old[0];
    wy[c] = free ? w_new[1] : w_old[1];
    wz[c] = free ? w_new[2] : w_old[2];
    if constexpr (Ledger) {
      double d = 0.0, ce = 0.0;
      if constexpr (Damped)
        for (int a = 0; a < 3; ++a) d += (T0[a] - T[a]) * 0.5 * (w_old[a] + w_new[a]) * dt;
      for (int a = 0; a < 3; ++a) ce -= T0[a] * (w_new[a] - w_old[a]) * 0.5 * dt;
      td[q_] = free ? d : 0.0;
      tc[q_] = free ? ce : 0.0;
    }
  }
}

/// Members [m0, m1) from their clusters' centroid, orientation and velocities:
/// x_m = x_G + R(q) s_m, v_m = v_G + w x (x_m - x_G), w_m = w. Members of fixed clusters
/// are left as they are unless `all` (build, restart). Returns the largest squared
/// displacement since x0 (0 before the first build); flags leaving. One
/// pass over the members, the cluster's state an indexed load (GCC 12 does not
/// vectorise it).
double place_member_range(SimulationState& s, std::size_t m0, std::size_t m1, bool all, bool& outside) {
  const ClusterStore& cs = s.clusters;
  ParticleStore& p = s.p;
  const NeighborState& nb = s.neighbors;
  const std::size_t base = cs.member_begin[0];
  const std::int32_t* __restrict cl = p.cluster.data();
  const std::int32_t* __restrict mob = cs.mobility.data();
  const double *__restrict cx = cs.x.data(), *__restrict cy = cs.y.data(), *__restrict cz = cs.z.data();
  const double *__restrict cvx = cs.vx.data(), *__restrict cvy = cs.vy.data(), *__restrict cvz = cs.vz.data();
  const double *__restrict cwx = cs.wx.data(), *__restrict cwy = cs.wy.data(), *__restrict cwz = cs.wz.data();
  const double *__restrict qw = cs.qw.data(), *__restrict qx = cs.qx.data(), *__restrict qy = cs.qy.data(),
               *__restrict qz = cs.qz.data();
  const double *__restrict ox = cs.ox.data(), *__restrict oy = cs.oy.data(), *__restrict oz = cs.oz.data();
  double *__restrict x = p.x.data(), *__restrict y = p.y.data(), *__restrict z = p.z.data();
  double *__restrict vx = p.vx.data(), *__restrict vy = p.vy.data(), *__restrict vz = p.vz.data();
  double *__restrict wx = p.wx.data(), *__restrict wy = p.wy.data(), *__restrict wz = p.wz.data();
  const double *__restrict x0 = nb.x0.data(), *__restrict y0 = nb.y0.data(), *__restrict z0 = nb.z0.data();
  const bool built = !nb.x0.empty();
  const double lo0 = s.domain_min[0], lo1 = s.domain_min[1], lo2 = s.domain_min[2];
  const double hi0 = s.domain_max[0], hi1 = s.domain_max[1], hi2 = s.domain_max[2];
  double max_d2 = 0.0;
  unsigned out = 0;
#pragma GCC ivdep
  for (std::size_t m = m0; m < m1; ++m) {
    const auto c = static_cast<std::size_t>(cl[m]);
    const bool moves = all || mob[c] != static_cast<std::int32_t>(Mobility::fixed);
    double rx, ry, rz;
    rotate(Quat{qw[c], qx[c], qy[c], qz[c]}, ox[m - base], oy[m - base], oz[m - base], rx, ry, rz);
    const double px = cx[c] + rx, py = cy[c] + ry, pz = cz[c] + rz;
    const double old[9] = {x[m], y[m], z[m], vx[m], vy[m], vz[m], wx[m], wy[m], wz[m]};
    x[m] = moves ? px : old[0];
    y[m] = moves ? py : old[1];
    z[m] = moves ? pz : old[2];
    vx[m] = moves ? cvx[c] + (cwy[c] * rz - cwz[c] * ry) : old[3];
    vy[m] = moves ? cvy[c] + (cwz[c] * rx - cwx[c] * rz) : old[4];
    vz[m] = moves ? cvz[c] + (cwx[c] * ry - cwy[c] * rx) : old[5];
    wx[m] = moves ? cwx[c] : old[6];
    wy[m] = moves ? cwy[c] : old[7];
    wz[m] = moves ? cwz[c] : old[8];
    const double dx = built ? px - x0[m] : 0.0, dy = built ? py - y0[m] : 0.0, dz = built ? pz - z0[m] : 0.0;
    const double d2 = moves ? dx * dx + dy * dy + dz * dz : 0.0;
    max_d2 = max_d2 < d2 ? d2 : max_d2;
    const bool inside = (px >= lo0) & (px <= hi0) & (py >= lo1) & (py <= hi1) & (pz >= lo2) & (pz <= hi2);
    out |= (moves & !inside) ? 1u : 0u;
  }
  outside = outside || out != 0;
  return max_d2;
}

template <bool Damped, bool Ledger>
void integrate_block(SimulationState& s, std::size_t c0, std::size_t c1, BlockSums& sums) {
  ClusterStore& cs = s.clusters;
  ClusterTerms t;
  for (std::size_t c = c0; c < c1; ++c) translate_one<Damped, Ledger>(s, c, sums);
  rotate_block<Damped, Ledger>(cs, c0, c1, s.dt, s.kick_dt(), s.local_alpha, t);
  if constexpr (Ledger) {
    for (std::size_t q = 0; q < c1 - c0; ++q) {
      sums.damping += t.damping[q];
      sums.centring += t.centring[q];
    }
  }
  sums.max_disp2 =
      std::max(sums.max_disp2, place_member_range(s, cs.member_begin[c0], cs.member_begin[c1], false, sums.outside));
}

template <bool Damped, bool Ledger>
void cluster_integrate_stage(SimulationState& s) {
  const std::size_t n = s.clusters.size();
  const std::size_t nblocks = (n + kReduceBlock - 1) / kReduceBlock;
  std::vector<BlockSums>& blocks = s.integrate_blocks;  // reused: no allocation per step
  blocks.assign(nblocks, BlockSums{});
  const long nb = static_cast<long>(nblocks);
#pragma omp parallel for schedule(static) num_threads(s.threads) if (static_cast<std::size_t>(n) >= s.parallel_min)
  for (long b = 0; b < nb; ++b) {
    BlockSums sums;
    const std::size_t c0 = static_cast<std::size_t>(b) * kReduceBlock, c1 = std::min(n, c0 + kReduceBlock);
    integrate_block<Damped, Ledger>(s, c0, c1, sums);
    blocks[static_cast<std::size_t>(b)] = sums;
  }
  for (const BlockSums& cs : blocks) {
    if constexpr (Ledger) {
      s.energy.local_damping += cs.damping;
      s.energy.centring += cs.centring;
    }
    s.neighbors.max_disp2 = std::max(s.neighbors.max_disp2, cs.max_disp2);
    s.left_domain = s.left_domain || cs.outside;
  }
}

}  // namespace

void cluster_reduce_stage(SimulationState& s) {
  ClusterStore& cs = s.clusters;
  const ParticleStore& p = s.p;
  const long n = static_cast<long>(cs.size());
  // The finite check of the member forces, where they are read (core/sphere_pipeline.h).
  bool bad = false;
#pragma omp parallel for schedule(static) num_threads(s.threads) if (cs.size() >= s.parallel_min) reduction(|| : bad)
  for (long cl = 0; cl < n; ++cl) {
    const auto c = static_cast<std::size_t>(cl);
    double F[3] = {0, 0, 0}, T[3] = {0, 0, 0};
    for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) {
      const double rx = p.x[m] - cs.x[c], ry = p.y[m] - cs.y[c], rz = p.z[m] - cs.z[c];
      F[0] += p.fx[m];
      F[1] += p.fy[m];
      F[2] += p.fz[m];
      T[0] += p.tx[m] + (ry * p.fz[m] - rz * p.fy[m]);
      T[1] += p.ty[m] + (rz * p.fx[m] - rx * p.fz[m]);
      T[2] += p.tz[m] + (rx * p.fy[m] - ry * p.fx[m]);
    }
    cs.fx[c] = F[0];
    cs.fy[c] = F[1];
    cs.fz[c] = F[2];
    cs.tx[c] = T[0];
    cs.ty[c] = T[1];
    cs.tz[c] = T[2];
    bad = bad || !std::isfinite(F[0] + F[1] + F[2] + T[0] + T[1] + T[2]);
  }
  s.nonfinite = s.nonfinite || bad;
}

StageFn select_cluster_integrate_stage(bool local_damping, bool ledger) {
  if (local_damping) return ledger ? &cluster_integrate_stage<true, true> : &cluster_integrate_stage<true, false>;
  return ledger ? &cluster_integrate_stage<false, true> : &cluster_integrate_stage<false, false>;
}

void update_cluster_members(SimulationState& s) {
  bool outside = false;
  if (s.clusters.size() > 0)
    place_member_range(s, s.clusters.member_begin[0], s.clusters.member_begin[s.clusters.size()], true, outside);
}

}  // namespace voidspan::dem
