#include "dem_fem/walls/wall_forces.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem_fem/contacts/block_partition.h"
#include "dem_fem/contacts/cundall_strack.h"
#include "dem_fem/scene/simulation_state.h"

namespace voidspan::dem {

namespace {

template <bool Viscous, bool Zeta, bool Ledger>
void wall_forces_stage(SimulationState& s) {
  ParticleStore& p = s.p;
  WallContactStore& wc = s.wall_contacts;
  WallStore& ws = s.walls;
  const double dt = s.dt;
  const std::size_t nc = wc.size();
  double friction = 0.0, viscous = 0.0, centring = 0.0;
  // Second-order ledger (energy.h): per contact, the normal-spring force k_n delta and
  // the sticking-spring term k_t/2 |v_t dt|^2 of the time-centring.
  if (Ledger && s.wall_ledger_gn.size() != wc.size()) {
    s.wall_ledger_gn.assign(wc.size(), 0.0);
    s.wall_ledger_centring.assign(wc.size(), 0.0);
  }
  // Each thread takes the contacts of its own spheres (the pair kernel's split,
  // block_partition.h; candidates are sorted by sphere) and adds them to those spheres
  // in contact order, so no sphere's data moves to another core and the sums do not
  // depend on the thread count. The per-wall and ledger sums below are serial. A wall
  // contact costs about what the pairs of four spheres do (parallel_min counts spheres),
  // hence the lower threshold.
  const std::uint32_t* ib = s.pairs.i_begin.data();
#pragma omp parallel num_threads(s.threads) if (nc >= s.parallel_min / 4)
  {
    const auto [lo, hi] = thread_spheres(ib, p.size(), omp_get_thread_num(), omp_get_num_threads());
    const auto first = std::lower_bound(wc.p.begin(), wc.p.end(), static_cast<std::uint32_t>(lo));
    const auto last = std::lower_bound(first, wc.p.end(), static_cast<std::uint32_t>(hi));
    for (auto k = static_cast<std::size_t>(first - wc.p.begin()); k < static_cast<std::size_t>(last - wc.p.begin()); ++k) {
      const std::uint32_t i = wc.p[k], w = wc.w[k];
      const auto& pt = ws.point[w];
      const auto& nv = ws.normal[w];
      const double dist = (p.x[i] - pt[0]) * nv[0] + (p.y[i] - pt[1]) * nv[1] + (p.z[i] - pt[2]) * nv[2];
      const double delta = p.radius[i] - dist;
      if (delta <= 0.0) {
        if constexpr (Ledger) {
          // Contact just opened: the tangential spring is released, its energy leaves the
          // elastic term and is booked as friction heat. With dashpots F_n = k_n delta -
          // c_n v_n is not small at separation, so neither is the capped spring (without
          // this the ledger misses an O(1) amount per contact, whatever dt).
          double released = 0.0;
          if (wc.state[k] != 0) {
            const PairParams& pq =
                s.materials.get(static_cast<std::size_t>(ws.material[w]), static_cast<std::size_t>(p.material[i]));
            released = 0.5 * pq.kt * (wc.xix[k] * wc.xix[k] + wc.xiy[k] * wc.xiy[k] + wc.xiz[k] * wc.xiz[k]);
          }
          wc.diss_friction[k] = released;
          wc.diss_viscous[k] = 0.0;
        }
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
      const PairParams& pp = s.materials.get(static_cast<std::size_t>(ws.material[w]), static_cast<std::size_t>(p.material[i]));
      ContactDissipation diss;  // per contact, summed serially below (deterministic)
      const ContactForce f = cundall_strack<Viscous, Zeta, Ledger>(pp, kin, dt, wc.xix[k], wc.xiy[k], wc.xiz[k], diss);
      wc.state[k] = f.sliding ? 2 : 1;
      wc.fx[k] = f.fx;
      wc.fy[k] = f.fy;
      wc.fz[k] = f.fz;
      wc.tx[k] = -a * (kin.ny * f.ftz - kin.nz * f.fty);
      wc.ty[k] = -a * (kin.nz * f.ftx - kin.nx * f.ftz);
      wc.tz[k] = -a * (kin.nx * f.fty - kin.ny * f.ftx);
      if constexpr (Ledger) {
        wc.diss_friction[k] = diss.friction;
        wc.diss_viscous[k] = diss.viscous;
        s.wall_ledger_gn[k] = pp.kn * delta;
        s.wall_ledger_centring[k] = diss.centring;  // the law's sticking-spring term (energy.h)
      }
      p.fx[i] += wc.fx[k];
      p.fy[i] += wc.fy[k];
      p.fz[i] += wc.fz[k];
      p.tx[i] += wc.tx[k];
      p.ty[i] += wc.ty[k];
      p.tz[i] += wc.tz[k];
      if constexpr (Ledger) {
        const double gn = s.wall_ledger_gn[k];
        s.ledger_gx[i] += gn * nv[0];
        s.ledger_gy[i] += gn * nv[1];
        s.ledger_gz[i] += gn * nv[2];
      }
    }
  }
  for (std::size_t w = 0; w < ws.size(); ++w) {
    ws.force[w] = {0.0, 0.0, 0.0};
    ws.contact_count[w] = 0;
  }
  // Serial, in contact order: deterministic sums per wall and for the ledger.
  bool nonfinite = false;
  double work = 0.0;
  const std::uint8_t* __restrict st = wc.state.data();
  for (std::size_t k = 0; k < wc.size(); ++k) {
    if (st[k] == 0) {
      if constexpr (Ledger) friction += wc.diss_friction[k];  // released spring (0 if apart before)
      continue;
    }
    const std::uint32_t w = wc.w[k];
    const double fx = wc.fx[k], fy = wc.fy[k], fz = wc.fz[k];
    auto& F = ws.force[w];
    F[0] -= fx;
    F[1] -= fy;
    F[2] -= fz;
    ++ws.contact_count[w];
    // Wall terms arrive after the pair gather's finite check: check them here.
    nonfinite = nonfinite || !std::isfinite(fx + fy + fz + wc.tx[k] + wc.ty[k] + wc.tz[k]);
    if constexpr (Ledger) {
      const auto& V = ws.velocity[w];
      work += (fx * V[0] + fy * V[1] + fz * V[2]) * dt;
      friction += wc.diss_friction[k];
      viscous += wc.diss_viscous[k];
      centring += s.wall_ledger_centring[k];
    }
  }
  s.nonfinite = s.nonfinite || nonfinite;
  if constexpr (Ledger) {
    s.energy.walls += work;
    s.energy.friction += friction;
    s.energy.viscous += viscous;
    s.energy.centring += centring;
  }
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
