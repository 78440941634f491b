#include "dem_fem/clusters/cluster_integrate.h"

#include <algorithm>
#include <cmath>

#include "dem_fem/clusters/quaternion.h"
#include "dem_fem/scene/simulation_state.h"

namespace voidspan::dem {

namespace {

inline double local_damp(double f, double v, double alpha) {
  const double d = alpha * std::fabs(f);
  return v > 0.0 ? f - d : (v < 0.0 ? f + d : f);
}

/// Members of cluster c from its centroid, orientation and velocities; returns the
/// largest squared member displacement since the Verlet build and flags leaving.
double place_members(SimulationState& s, std::size_t c, bool& outside) {
  ClusterStore& cs = s.clusters;
  ParticleStore& p = s.p;
  const NeighborState& nb = s.neighbors;
  const Quat q{cs.qw[c], cs.qx[c], cs.qy[c], cs.qz[c]};
  const std::size_t base = cs.member_begin[0];
  double max_d2 = 0.0;
  for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) {
    double rx, ry, rz;
    rotate(q, cs.ox[m - base], cs.oy[m - base], cs.oz[m - base], rx, ry, rz);
    p.x[m] = cs.x[c] + rx;
    p.y[m] = cs.y[c] + ry;
    p.z[m] = cs.z[c] + rz;
    p.vx[m] = cs.vx[c] + (cs.wy[c] * rz - cs.wz[c] * ry);
    p.vy[m] = cs.vy[c] + (cs.wz[c] * rx - cs.wx[c] * rz);
    p.vz[m] = cs.vz[c] + (cs.wx[c] * ry - cs.wy[c] * rx);
    p.wx[m] = cs.wx[c];
    p.wy[m] = cs.wy[c];
    p.wz[m] = cs.wz[c];
    if (!nb.x0.empty()) {
      const double dx = p.x[m] - nb.x0[m], dy = p.y[m] - nb.y0[m], dz = p.z[m] - nb.z0[m];
      max_d2 = std::max(max_d2, dx * dx + dy * dy + dz * dz);
    }
    outside = outside || !(p.x[m] >= s.domain_min[0] && p.x[m] <= s.domain_max[0] && p.y[m] >= s.domain_min[1] &&
                           p.y[m] <= s.domain_max[1] && p.z[m] >= s.domain_min[2] && p.z[m] <= s.domain_max[2]);
  }
  return max_d2;
}

template <bool Damped, bool Ledger>
void integrate_one(SimulationState& s, std::size_t c, BlockSums& sums) {
  ClusterStore& cs = s.clusters;
  const double dt = s.dt, alpha = s.local_alpha;
  const auto mob = static_cast<Mobility>(cs.mobility[c]);
  // Second-order ledger (energy.h, leapfrog.cpp): the non-spring part of the contact
  // force and torque about the centroid, F - G and T - sum r x g (g = normal-spring
  // force of the members, r = member offset at step n), does its work through the
  // time-centred v-bar and w-bar; the contact law booked it with v^{n-1/2}.
  [[maybe_unused]] double G[3] = {0, 0, 0}, TG[3] = {0, 0, 0};
  if constexpr (Ledger) {
    for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) {
      const double gx = s.ledger_gx[m], gy = s.ledger_gy[m], gz = s.ledger_gz[m];
      const double rx = s.p.x[m] - cs.x[c], ry = s.p.y[m] - cs.y[c], rz = s.p.z[m] - cs.z[c];
      G[0] += gx;
      G[1] += gy;
      G[2] += gz;
      TG[0] += ry * gz - rz * gy;
      TG[1] += rz * gx - rx * gz;
      TG[2] += rx * gy - ry * gx;
      s.ledger_gx[m] = s.ledger_gy[m] = s.ledger_gz[m] = 0.0;
    }
  }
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
    *v[a] = v_old + dt * f * im;
    *x[a] += dt * *v[a];
    if constexpr (Ledger) {
      sums.gravity += m * g[a] * 0.5 * (v_old + *v[a]) * dt;  // through vbar (energy.h)
      if constexpr (Damped) sums.damping += (F[a] + m * g[a] - f) * 0.5 * (v_old + *v[a]) * dt;
      if constexpr (Ledger) sums.centring -= (F[a] - G[a]) * (*v[a] - v_old) * 0.5 * dt;
    }
  }
  if (mob == Mobility::free) {
    const double T0[3] = {cs.tx[c], cs.ty[c], cs.tz[c]};
    double T[3] = {T0[0], T0[1], T0[2]};
    const double w_old[3] = {cs.wx[c], cs.wy[c], cs.wz[c]};
    if constexpr (Damped)
      for (int a = 0; a < 3; ++a) T[a] = local_damp(T[a], w_old[a], alpha);
    // Angular-momentum leapfrog with quaternions (fem-dem §3.2):
    //   L^n = L^{n-1/2} + dt/2 T,  w_b^n = I^-1 R(q^n)^T L^n,  q^{n+1/2} = q^n + dt/2 * 1/2 q^n (x) w_b^n
    //   L^{n+1/2} = L^{n-1/2} + dt T,  w_b^{n+1/2} = I^-1 R(q^{n+1/2})^T L^{n+1/2}
    //   q^{n+1} = normalise(q^n + dt * 1/2 q^{n+1/2} (x) w_b^{n+1/2}),  w^{n+1/2} = R(q^{n+1}) w_b^{n+1/2}
    const Quat q{cs.qw[c], cs.qx[c], cs.qy[c], cs.qz[c]};
    const double Lh[3] = {cs.Lx[c] + 0.5 * dt * T[0], cs.Ly[c] + 0.5 * dt * T[1], cs.Lz[c] + 0.5 * dt * T[2]};
    double bx, by, bz;
    rotate_inverse(q, Lh[0], Lh[1], Lh[2], bx, by, bz);
    bx *= cs.inv_i1[c];
    by *= cs.inv_i2[c];
    bz *= cs.inv_i3[c];
    const Quat dq = mul_pure(q, bx, by, bz);
    const double hh = 0.25 * dt;
    const Quat qh{q.w + hh * dq.w, q.x + hh * dq.x, q.y + hh * dq.y, q.z + hh * dq.z};
    cs.Lx[c] += dt * T[0];
    cs.Ly[c] += dt * T[1];
    cs.Lz[c] += dt * T[2];
    rotate_inverse(qh, cs.Lx[c], cs.Ly[c], cs.Lz[c], bx, by, bz);
    bx *= cs.inv_i1[c];
    by *= cs.inv_i2[c];
    bz *= cs.inv_i3[c];
    const Quat dq2 = mul_pure(qh, bx, by, bz);
    const Quat qn = normalised(Quat{q.w + 0.5 * dt * dq2.w, q.x + 0.5 * dt * dq2.x, q.y + 0.5 * dt * dq2.y,
                                    q.z + 0.5 * dt * dq2.z});
    cs.qw[c] = qn.w;
    cs.qx[c] = qn.x;
    cs.qy[c] = qn.y;
    cs.qz[c] = qn.z;
    rotate(qn, bx, by, bz, cs.wx[c], cs.wy[c], cs.wz[c]);
    if constexpr (Ledger && Damped) {
      const double w_new[3] = {cs.wx[c], cs.wy[c], cs.wz[c]};
      for (int a = 0; a < 3; ++a)
        sums.damping += (T0[a] - T[a]) * 0.5 * (w_old[a] + w_new[a]) * dt;
    }
    if constexpr (Ledger) {
      const double w_new[3] = {cs.wx[c], cs.wy[c], cs.wz[c]};
      for (int a = 0; a < 3; ++a) sums.centring -= (T0[a] - TG[a]) * (w_new[a] - w_old[a]) * 0.5 * dt;
    }
  }
  sums.max_disp2 = std::max(sums.max_disp2, place_members(s, c, sums.outside));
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
    for (std::size_t c = c0; c < c1; ++c) integrate_one<Damped, Ledger>(s, c, sums);
    blocks[static_cast<std::size_t>(b)] = sums;
  }
  for (const BlockSums& cs : blocks) {
    if constexpr (Ledger) {
      s.energy.gravity += cs.gravity;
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
#pragma omp parallel for schedule(static) num_threads(s.threads) if (cs.size() >= s.parallel_min)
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
  }
}

StageFn select_cluster_integrate_stage(bool local_damping, bool ledger) {
  if (local_damping) return ledger ? &cluster_integrate_stage<true, true> : &cluster_integrate_stage<true, false>;
  return ledger ? &cluster_integrate_stage<false, true> : &cluster_integrate_stage<false, false>;
}

void update_cluster_members(SimulationState& s) {
  bool outside = false;
  for (std::size_t c = 0; c < s.clusters.size(); ++c) place_members(s, c, outside);
}

}  // namespace voidspan::dem
