#include "dem_fem/walls/wall_forces.h"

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
  const long nc = static_cast<long>(wc.size());
  double friction = 0.0, viscous = 0.0;
  // Contact forces are independent: computed in parallel; the sums below are serial.
  // A wall contact costs about what the pairs of four spheres do (parallel_min counts
  // spheres), hence the lower threshold.
#pragma omp parallel for schedule(static) num_threads(s.threads) if (static_cast<std::size_t>(nc) >= s.parallel_min / 4)
  for (long kl = 0; kl < nc; ++kl) {
    const auto k = static_cast<std::size_t>(kl);
    const std::uint32_t i = wc.p[k], w = wc.w[k];
    const auto& pt = ws.point[w];
    const auto& nv = ws.normal[w];
    const double dist = (p.x[i] - pt[0]) * nv[0] + (p.y[i] - pt[1]) * nv[1] + (p.z[i] - pt[2]) * nv[2];
    const double delta = p.radius[i] - dist;
    if (delta <= 0.0) {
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
    }
  }
  for (std::size_t w = 0; w < ws.size(); ++w) {
    ws.force[w] = {0.0, 0.0, 0.0};
    ws.contact_count[w] = 0;
  }
  // Serial, in contact order: deterministic sums per sphere and per wall.
  double work = 0.0;
  const std::uint8_t* __restrict st = wc.state.data();
  for (std::size_t k = 0; k < wc.size(); ++k) {
    if (st[k] == 0) continue;
    const std::uint32_t i = wc.p[k], w = wc.w[k];
    const double fx = wc.fx[k], fy = wc.fy[k], fz = wc.fz[k];
    p.fx[i] += fx;
    p.fy[i] += fy;
    p.fz[i] += fz;
    p.tx[i] += wc.tx[k];
    p.ty[i] += wc.ty[k];
    p.tz[i] += wc.tz[k];
    auto& F = ws.force[w];
    F[0] -= fx;
    F[1] -= fy;
    F[2] -= fz;
    ++ws.contact_count[w];
    if constexpr (Ledger) {
      const auto& V = ws.velocity[w];
      work += (fx * V[0] + fy * V[1] + fz * V[2]) * dt;
      friction += wc.diss_friction[k];
      viscous += wc.diss_viscous[k];
    }
  }
  if constexpr (Ledger) {
    s.energy.walls += work;
    s.energy.friction += friction;
    s.energy.viscous += viscous;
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
