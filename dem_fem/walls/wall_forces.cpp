#include "dem_fem/walls/wall_forces.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem_fem/contacts/block_partition.h"
#include "dem_fem/contacts/cundall_strack.h"
#include "dem_fem/scene/simulation_state.h"

namespace voidspan::dem {

namespace {

/// Layout of one scatter block's row in SimulationState::wall_block_sums: per wall the
/// force on it and its contact count, then the block's ledger terms and finite flag.
struct WallRow {
  std::size_t walls;
  std::size_t size() const { return 4 * walls + kScalars; }
  static constexpr std::size_t kScalars = 5;
  std::size_t force(std::size_t w) const { return 4 * w; }
  std::size_t count(std::size_t w) const { return 4 * w + 3; }
  std::size_t friction() const { return 4 * walls; }
  std::size_t viscous() const { return 4 * walls + 1; }
  std::size_t centring() const { return 4 * walls + 2; }
  std::size_t work() const { return 4 * walls + 3; }
  std::size_t nonfinite() const { return 4 * walls + 4; }
};

/// The wall contacts of spheres [i0, i1): forces and torques added to the spheres in
/// contact order, the per-wall and ledger sums into `row`.
template <bool Viscous, bool Zeta, bool Ledger>
void block_wall_contacts(SimulationState& s, std::size_t k0, std::size_t k1, const WallRow& L, double* row) {
  ParticleStore& p = s.p;
  WallContactStore& wc = s.wall_contacts;
  const WallStore& ws = s.walls;
  const double dt = s.dt;
  std::fill(row, row + L.size(), 0.0);
  bool nonfinite = false;
  for (std::size_t k = k0; k < k1; ++k) {
    const std::uint32_t i = wc.p[k], w = wc.w[k];
    const auto& pt = ws.point[w];
    const auto& nv = ws.normal[w];
    const double dist = (p.x[i] - pt[0]) * nv[0] + (p.y[i] - pt[1]) * nv[1] + (p.z[i] - pt[2]) * nv[2];
    const double delta = p.radius[i] - dist;
    const PairParams& pp = s.materials.get(static_cast<std::size_t>(ws.material[w]), static_cast<std::size_t>(p.material[i]));
    if (delta <= 0.0) {
      // Contact just opened: the tangential spring is released, its energy leaves the
      // elastic term and is booked as friction heat. With dashpots F_n = k_n delta -
      // c_n v_n is not small at separation, so neither is the capped spring (without
      // this the ledger misses an O(1) amount per contact, whatever dt).
      if (Ledger && wc.state[k] != 0)
        row[L.friction()] += 0.5 * pp.kt * (wc.xix[k] * wc.xix[k] + wc.xiy[k] * wc.xiy[k] + wc.xiz[k] * wc.xiz[k]);
      wc.state[k] = 0;
      wc.xix[k] = wc.xiy[k] = wc.xiz[k] = 0.0;
      continue;
    }
    ContactKinematics kin;
    kin.nx = nv[0];
    kin.ny = nv[1];
    kin.nz = nv[2];
    kin.delta = delta;
    const double a = p.radius[i] - 0.5 * delta;
    const auto& V = ws.velocity[w];
    // v_rel = v_p + w_p x (-a n) - V_wall
    kin.vx = p.vx[i] - V[0] - a * (p.wy[i] * kin.nz - p.wz[i] * kin.ny);
    kin.vy = p.vy[i] - V[1] - a * (p.wz[i] * kin.nx - p.wx[i] * kin.nz);
    kin.vz = p.vz[i] - V[2] - a * (p.wx[i] * kin.ny - p.wy[i] * kin.nx);
    kin.m_eff = 1.0 / p.inv_mass[i];
    ContactDissipation diss;
    const ContactForce f = cundall_strack<Viscous, Zeta, Ledger>(pp, kin, dt, wc.xix[k], wc.xiy[k], wc.xiz[k], diss);
    wc.state[k] = f.sliding ? 2 : 1;
    wc.fx[k] = f.fx;
    wc.fy[k] = f.fy;
    wc.fz[k] = f.fz;
    wc.tx[k] = -a * (kin.ny * f.ftz - kin.nz * f.fty);
    wc.ty[k] = -a * (kin.nz * f.ftx - kin.nx * f.ftz);
    wc.tz[k] = -a * (kin.nx * f.fty - kin.ny * f.ftx);
    p.fx[i] += wc.fx[k];
    p.fy[i] += wc.fy[k];
    p.fz[i] += wc.fz[k];
    p.tx[i] += wc.tx[k];
    p.ty[i] += wc.ty[k];
    p.tz[i] += wc.tz[k];
    double* F = row + L.force(w);
    F[0] -= f.fx;
    F[1] -= f.fy;
    F[2] -= f.fz;
    row[L.count(w)] += 1.0;
    // Wall terms arrive after the pair gather's finite check: check them here.
    nonfinite = nonfinite || !std::isfinite(f.fx + f.fy + f.fz + wc.tx[k] + wc.ty[k] + wc.tz[k]);
    if constexpr (Ledger) {
      // Second-order ledger (energy.h): the normal-spring force k_n delta n for the
      // time-centring, and the law's sticking-spring term.
      const double gn = pp.kn * delta;
      s.ledger_gx[i] += gn * nv[0];
      s.ledger_gy[i] += gn * nv[1];
      s.ledger_gz[i] += gn * nv[2];
      row[L.work()] += (f.fx * V[0] + f.fy * V[1] + f.fz * V[2]) * dt;
      row[L.friction()] += diss.friction;
      row[L.viscous()] += diss.viscous;
      row[L.centring()] += diss.centring;
    }
  }
  row[L.nonfinite()] = nonfinite ? 1.0 : 0.0;
}

template <bool Viscous, bool Zeta, bool Ledger>
void wall_forces_stage(SimulationState& s) {
  const WallContactStore& wc = s.wall_contacts;
  WallStore& ws = s.walls;
  const std::size_t n = s.p.size(), nc = wc.size();
  const std::size_t nblocks = (n + kScatterBlock - 1) / kScatterBlock;
  const WallRow L{ws.size()};
  s.wall_block_sums.resize(nblocks * L.size());
  // Each thread takes the contacts of its own spheres, one scatter block at a time (the
  // pair kernel's split, block_partition.h; candidates are sorted by sphere), adds them
  // to those spheres in contact order and sums each block's per-wall forces and ledger
  // terms in its own row; the rows are then added in block order. So no sphere's or
  // contact's data moves to another core and no sum depends on the thread count. A wall
  // contact costs about what the pairs of four spheres do (parallel_min counts
  // spheres), hence the lower threshold.
  const std::uint32_t* ib = s.pairs.i_begin.data();
  double* rows = s.wall_block_sums.data();
#pragma omp parallel num_threads(s.threads) if (nc >= s.parallel_min / 4)
  {
    const auto [bfirst, blast] = thread_blocks(ib, n, nblocks, omp_get_thread_num(), omp_get_num_threads(), s.neighbors.part_cut);
    auto k = static_cast<std::size_t>(
        std::lower_bound(wc.p.begin(), wc.p.end(), static_cast<std::uint32_t>(bfirst * kScatterBlock)) - wc.p.begin());
    for (std::size_t b = bfirst; b < blast; ++b) {
      const auto end = static_cast<std::uint32_t>(std::min(n, (b + 1) * kScatterBlock));
      const auto k1 = static_cast<std::size_t>(
          std::lower_bound(wc.p.begin() + static_cast<long>(k), wc.p.end(), end) - wc.p.begin());
      block_wall_contacts<Viscous, Zeta, Ledger>(s, k, k1, L, rows + b * L.size());
      k = k1;
    }
  }
  for (std::size_t w = 0; w < ws.size(); ++w) {
    ws.force[w] = {0.0, 0.0, 0.0};
    ws.contact_count[w] = 0;
  }
  bool nonfinite = false;
  for (std::size_t b = 0; b < nblocks; ++b) {
    const double* row = rows + b * L.size();
    for (std::size_t w = 0; w < ws.size(); ++w) {
      for (int a = 0; a < 3; ++a) ws.force[w][static_cast<std::size_t>(a)] += row[L.force(w) + static_cast<std::size_t>(a)];
      ws.contact_count[w] += static_cast<std::int64_t>(row[L.count(w)]);
    }
    nonfinite = nonfinite || row[L.nonfinite()] != 0.0;
    if constexpr (Ledger) {
      s.energy.walls += row[L.work()];
      s.energy.friction += row[L.friction()];
      s.energy.viscous += row[L.viscous()];
      s.energy.centring += row[L.centring()];
    }
  }
  s.nonfinite = s.nonfinite || nonfinite;
}

}  // namespace

StageFn select_wall_forces_stage(const MaterialTable& m, bool ledger) {
  if (ledger) {
    if (!m.any_viscous) return &wall_forces_stage<false, false, true>;
    return m.any_zeta ? &wall_forces_stage<true, true, true> : &wall_forces_stage<true, false, true>;
  }
  if (!m.any_viscous) return &wall_forces_stage<false, false, false>;
  return m.any_zeta ? &wall_forces_stage<true, true, false> : &wall_forces_stage<true, false, false>;
}

void walls_move_stage(SimulationState& s) {
  for (std::size_t w = 0; w < s.walls.size(); ++w)
    for (int a = 0; a < 3; ++a) s.walls.point[w][a] += s.walls.velocity[w][a] * s.dt;
}

}  // namespace voidspan::dem
