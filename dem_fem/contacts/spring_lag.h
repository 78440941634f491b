// The normal spring's lag of the second-order ledger (cundall_strack.h, energy.h),
// k_n dt/2 (delta n)^n.u^{n+1/2}, of a contact that touched at the last force evaluation,
// from the present state (x^{n+1}, v^{n+1/2}): booked by the kernels when the contact
// opens, and added by the ledger read for the contacts still touching.
#pragma once

#include <cmath>
#include <cstddef>

#include "dem_fem/model/cundall_strack.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

inline double pair_spring_lag(const SimulationState& s, std::size_t k, double kn) {
  const ParticleStore& p = s.p;
  const std::uint32_t i = s.pairs.i[k], j = s.pairs.j[k];
  const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
  const double ux = p.vx[j] - p.vx[i], uy = p.vy[j] - p.vy[i], uz = p.vz[j] - p.vz[i];
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double un = (dx * ux + dy * uy + dz * uz) / r;
  return 0.5 * kn * s.dt * spring_pair_previous(p.radius[i] + p.radius[j], r, un, ux * ux + uy * uy + uz * uz, s.dt);
}

inline double wall_spring_lag(const SimulationState& s, std::size_t k, double kn) {
  const ParticleStore& p = s.p;
  const std::uint32_t i = s.wall_contacts.p[k], w = s.wall_contacts.w[k];
  const auto& n = s.walls.normal[w];
  const auto& V = s.walls.velocity[w];
  const double delta = s.walls.overlap(w, p.x[i], p.y[i], p.z[i], p.radius[i]);
  const double un = p.vx[i] * n[0] + p.vy[i] * n[1] + p.vz[i] * n[2];
  return 0.5 * kn * s.dt * spring_wall_previous(delta, un, un - (V[0] * n[0] + V[1] * n[1] + V[2] * n[2]), s.dt);
}

}  // namespace voidspan::dem
