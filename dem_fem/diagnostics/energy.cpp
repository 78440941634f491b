#include "dem_fem/diagnostics/energy.h"

#include <cmath>

#include "dem_fem/model/cundall_strack.h"
#include "dem_fem/contacts/spring_lag.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/support/elastic_support.h"

namespace voidspan::dem {

double kinetic_translational(const SimulationState& s) {
  const ParticleStore& p = s.p;
  double e = 0.0;
  for (std::size_t i = 0; i < s.ranges.spheres_end(); ++i)
    if (p.inv_mass[i] > 0) e += 0.5 / p.inv_mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  const ClusterStore& c = s.clusters;
  for (std::size_t k = 0; k < c.size(); ++k)
    e += 0.5 * c.mass[k] * (c.vx[k] * c.vx[k] + c.vy[k] * c.vy[k] + c.vz[k] * c.vz[k]);
  return e;
}

double kinetic_rotational(const SimulationState& s) {
  const ParticleStore& p = s.p;
  double e = 0.0;
  for (std::size_t i = 0; i < s.ranges.spheres_end(); ++i)
    if (p.inv_inertia[i] > 0) e += 0.5 / p.inv_inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
  const ClusterStore& c = s.clusters;
  for (std::size_t k = 0; k < c.size(); ++k) e += 0.5 * (c.wx[k] * c.Lx[k] + c.wy[k] * c.Ly[k] + c.wz[k] * c.Lz[k]);
  return e;
}

// Time level (second-order ledger, energy.h): between steps the state holds x^{N+1},
// v^{N+1/2} and the springs xi^N. The kinetic energy is K^{N+1/2} and the booked work
// and heat run to N+1/2, so the normal springs are taken at N+1/2 too, as the mean of
// U_n(x^{N+1}) and U_n(x^N), x^N = x^{N+1} - dt v^{N+1/2} (exact for spheres, O(dt^2)
// for cluster members; walls at point - dt V). Pairing K^{N+1/2} with U_n(x^{N+1})
// leaves an O(dt) offset ~ dt/2 dU/dt (not cumulative, but visible in moving states).
// The same formula at build time gives the N = -1 level, so the initial values match.
double elastic_energy(const SimulationState& s) {
  const ParticleStore& p = s.p;
  const double h = s.dt;
  double e = 0.0;
  const PairStore& ps = s.pairs;
  // Every listed pair counts by its geometry, not its contact state: the state is that of
  // the last force evaluation, and at build time (no evaluation yet) a packing read from a
  // file already stores elastic energy in its overlaps. Apart pairs have xi = 0.
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const std::uint32_t i = ps.i[k], j = ps.j[k];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
    const double delta = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
    const double ex = dx - h * (p.vx[j] - p.vx[i]), ey = dy - h * (p.vy[j] - p.vy[i]), ez = dz - h * (p.vz[j] - p.vz[i]);
    const double delta_old = p.radius[i] + p.radius[j] - std::sqrt(ex * ex + ey * ey + ez * ez);
    const PairParams& pp = s.materials.get(static_cast<std::size_t>(p.material[i]), static_cast<std::size_t>(p.material[j]));
    const double d1 = delta > 0 ? delta : 0.0, d0 = delta_old > 0 ? delta_old : 0.0;
    e += contact_elastic_energy(pp, 0.0, ps.xix[k], ps.xiy[k], ps.xiz[k]) + 0.25 * pp.kn * (d1 * d1 + d0 * d0);
  }
  const WallContactStore& wc = s.wall_contacts;
  for (std::size_t k = 0; k < wc.size(); ++k) {  // by geometry too
    const std::uint32_t i = wc.p[k], w = wc.w[k];
    const auto& n = s.walls.normal[w];
    const auto& V = s.walls.velocity[w];
    const double delta = s.walls.overlap(w, p.x[i], p.y[i], p.z[i], p.radius[i]);
    const double delta_old = delta + h * ((p.vx[i] - V[0]) * n[0] + (p.vy[i] - V[1]) * n[1] + (p.vz[i] - V[2]) * n[2]);
    const PairParams& pp = s.materials.get(static_cast<std::size_t>(s.walls.material[w]), static_cast<std::size_t>(p.material[i]));
    const double d1 = delta > 0 ? delta : 0.0, d0 = delta_old > 0 ? delta_old : 0.0;
    e += contact_elastic_energy(pp, 0.0, wc.xix[k], wc.xiy[k], wc.xiz[k]) + 0.25 * pp.kn * (d1 * d1 + d0 * d0);
  }
  return e;
}

// Work of gravity without a per-step term. Through vbar (energy.h) gravity does
// m g.(v^{n-1/2} + v^{n+1/2}) dt/2 in step n; with x^{n+1} = x^n + dt v^{n+1/2} the sum
// over the steps telescopes to Phi^N - Phi^start, Phi = m g.(x - dt/2 v) taken between
// steps (x^{N+1}, v^{N+1/2}): exact up to round-off, and the integrators need neither
// the product nor the mass. Bodies that leave (policy "remove") and a change of dt bank
// their Phi in EnergyAccumulators::gravity_offset. Blocked DOFs keep x and v, so their
// terms are constant and cancel; fixed bodies are left out (no work, no finite mass).
double gravity_term_of_sphere(const SimulationState& s, std::size_t i) {
  const ParticleStore& p = s.p;
  if (!(p.inv_mass[i] > 0)) return 0.0;
  const double h = 0.5 * s.dt;
  return (s.gx * (p.x[i] - h * p.vx[i]) + s.gy * (p.y[i] - h * p.vy[i]) + s.gz * (p.z[i] - h * p.vz[i])) / p.inv_mass[i];
}

double gravity_term_of_cluster(const SimulationState& s, std::size_t c) {
  const ClusterStore& cs = s.clusters;
  if (!(cs.inv_mass[c] > 0)) return 0.0;
  const double h = 0.5 * s.dt;
  return cs.mass[c] * (s.gx * (cs.x[c] - h * cs.vx[c]) + s.gy * (cs.y[c] - h * cs.vy[c]) + s.gz * (cs.z[c] - h * cs.vz[c]));
}

double gravity_potential_term(const SimulationState& s) {
  if (s.gx == 0.0 && s.gy == 0.0 && s.gz == 0.0) return 0.0;
  double e = 0.0;
  for (std::size_t i = 0; i < s.ranges.last(SphereRanges::kVertical); ++i) e += gravity_term_of_sphere(s, i);
  for (std::size_t c = 0; c < s.clusters.size(); ++c) e += gravity_term_of_cluster(s, c);
  return e;
}

// The normal springs' lag (contacts/spring_lag.h) of the contacts that touched at the
// last step: booked when they open, so part of the centring until then.
static double pending_spring_lag(const SimulationState& s) {
  const ParticleStore& p = s.p;
  double e = 0.0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k)
    if (s.pairs.state[k] != 0)
      e += pair_spring_lag(s, k, s.materials.get(static_cast<std::size_t>(p.material[s.pairs.i[k]]),
                                                 static_cast<std::size_t>(p.material[s.pairs.j[k]])).kn);
  const WallContactStore& wc = s.wall_contacts;
  for (std::size_t k = 0; k < wc.size(); ++k)
    if (wc.state[k] != 0)
      e += wall_spring_lag(s, k, s.materials.get(static_cast<std::size_t>(s.walls.material[wc.w[k]]),
                                                 static_cast<std::size_t>(p.material[wc.p[k]])).kn);
  return e;
}

EnergyLedger compute_ledger(const SimulationState& s) {
  EnergyLedger L;
  L.kinetic_translational = kinetic_translational(s);
  L.kinetic_rotational = kinetic_rotational(s);
  L.elastic_contact = elastic_energy(s);
  L.friction_dissipation = s.energy.friction;
  L.viscous_dissipation = s.energy.viscous;
  L.local_damping_dissipation = s.energy.local_damping;
  L.work_gravity = gravity_potential_term(s) + s.energy.gravity_offset;
  L.work_walls = s.energy.walls;
  L.work_size_change = s.energy.size_change;
  L.contact_time_centring = s.energy.centring + (s.ledger ? pending_spring_lag(s) : 0.0);
  if (s.support.size() > 0) {  // exactly the old sums without supports
    L.support_elastic = support_elastic_energy(s);
    if (s.ledger) L.contact_time_centring += support_centring(s);
  }
  L.removed_energy = s.staging.removed_energy;
  L.initial_kinetic = s.energy.initial_kinetic;
  L.initial_elastic = s.energy.initial_elastic;
  if (s.add_sheet_ledger) s.add_sheet_ledger(s, L);
  return L;
}

void start_energy_ledger(SimulationState& s) {
  s.energy = EnergyAccumulators{};
  s.energy.initial_kinetic = kinetic_translational(s) + kinetic_rotational(s);
  s.energy.initial_elastic = elastic_energy(s);
  s.energy.gravity_offset = -gravity_potential_term(s);
}

double compute_unbalanced_force_ratio(const SimulationState& s) {
  const ParticleStore& p = s.p;
  double sum_res = 0.0, sum_contact = 0.0;
  std::size_t nb = 0, nc = 0;
  // A vertical-only sphere's lateral force is held by its constraint: only z is unbalanced.
  const std::size_t vertical = s.ranges.first(SphereRanges::kVertical);
  for (std::size_t i = 0; i < s.ranges.last(SphereRanges::kVertical); ++i) {
    const double m = 1.0 / p.inv_mass[i];
    const bool lateral = i < vertical;
    const double fx = lateral ? p.fx[i] + m * s.gx : 0.0, fy = lateral ? p.fy[i] + m * s.gy : 0.0,
                 fz = p.fz[i] + m * s.gz;
    sum_res += std::sqrt(fx * fx + fy * fy + fz * fz);
    ++nb;
  }
  const ClusterStore& c = s.clusters;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.inv_mass[k] == 0) continue;
    const double fx = c.fx[k] + c.mass[k] * s.gx, fy = c.fy[k] + c.mass[k] * s.gy, fz = c.fz[k] + c.mass[k] * s.gz;
    sum_res += std::sqrt(fx * fx + fy * fy + fz * fz);
    ++nb;
  }
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    if (s.pairs.state[k] == 0) continue;
    const PairForce& f = s.pairs.on_j(k);
    sum_contact += std::sqrt(f.fx * f.fx + f.fy * f.fy + f.fz * f.fz);
    ++nc;
  }
  for (std::size_t k = 0; k < s.wall_contacts.size(); ++k) {
    if (s.wall_contacts.state[k] == 0) continue;
    const auto& w = s.wall_contacts;
    sum_contact += std::sqrt(w.fx[k] * w.fx[k] + w.fy[k] * w.fy[k] + w.fz[k] * w.fz[k]);
    ++nc;
  }
  if (nb == 0 || nc == 0 || sum_contact == 0.0) return 0.0;
  return (sum_res / static_cast<double>(nb)) / (sum_contact / static_cast<double>(nc));
}

std::int64_t count_touching_pairs(const SimulationState& s) {
  std::int64_t n = 0;
  for (std::uint8_t st : s.pairs.state) n += st != 0;
  return n;
}

double compute_coordination_number(const SimulationState& s) {
  const std::size_t bodies = s.ranges.spheres_end() + s.clusters.size();
  if (bodies == 0) return 0.0;
  return 2.0 * static_cast<double>(count_touching_pairs(s)) / static_cast<double>(bodies);
}

}  // namespace voidspan::dem
