#include "dem_fem/diagnostics/energy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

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
    L.work_walls += s.support.work;  // a lowered support is a moving boundary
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

namespace {

/// The arrays LedgerStart keeps: positions, then the velocities (2 v0 - v1 is taken of
/// these only).
constexpr int kSpherePos = 3, kSphereArrays = 9, kClusterPos = 3, kClusterArrays = 12;

template <class State>  // SimulationState or const SimulationState
auto sphere_arrays(State& s) {
  auto& p = s.p;
  return std::array<decltype(&p.x), kSphereArrays>{&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz};
}
template <class State>
auto cluster_arrays(State& s) {
  auto& c = s.clusters;
  return std::array<decltype(&c.x), kClusterArrays>{&c.x,  &c.y,  &c.z,  &c.vx, &c.vy, &c.vz,
                                                    &c.wx, &c.wy, &c.wz, &c.Lx, &c.Ly, &c.Lz};
}

template <class Ptr, std::size_t N>
std::vector<double> copy_out(const std::array<Ptr, N>& arrays) {
  std::vector<double> out;
  for (const auto* v : arrays) out.insert(out.end(), v->begin(), v->end());
  return out;
}

template <std::size_t N>
void copy_in(const std::array<std::vector<double>*, N>& arrays, const std::vector<double>& in) {
  std::size_t at = 0;
  for (auto* v : arrays) {
    std::copy(in.begin() + static_cast<std::ptrdiff_t>(at), in.begin() + static_cast<std::ptrdiff_t>(at + v->size()),
              v->begin());
    at += v->size();
  }
}

/// Index of each id of `now` in `before` (-1 if gone): the first step may sort or
/// remove bodies.
std::vector<std::ptrdiff_t> match_ids(const std::vector<std::int64_t>& before, const std::vector<std::int64_t>& now) {
  std::vector<std::ptrdiff_t> at(now.size(), -1);
  if (before == now) {
    for (std::size_t i = 0; i < now.size(); ++i) at[i] = static_cast<std::ptrdiff_t>(i);
    return at;
  }
  std::unordered_map<std::int64_t, std::ptrdiff_t> where;
  for (std::size_t i = 0; i < before.size(); ++i) where.emplace(before[i], static_cast<std::ptrdiff_t>(i));
  for (std::size_t i = 0; i < now.size(); ++i)
    if (auto it = where.find(now[i]); it != where.end()) at[i] = it->second;
  return at;
}

/// Writes the start state into the arrays: positions x0 and velocities v0, or with
/// `equivalent` 2 v0 - v1 (v1 = `now`, the state after the first step). `before` holds
/// the captured arrays one after the other, `n_before` bodies each.
template <std::size_t N>
void put_start(const std::array<std::vector<double>*, N>& arrays, int positions, const std::vector<double>& before,
               std::size_t n_before, const std::vector<std::ptrdiff_t>& at, const std::vector<double>& now,
               bool equivalent) {
  const std::size_t n = at.size();
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t i = 0; i < n; ++i) {
      if (at[i] < 0) continue;
      const double v0 = before[a * n_before + static_cast<std::size_t>(at[i])];
      (*arrays[a])[i] = equivalent && static_cast<int>(a) >= positions ? 2.0 * v0 - now[a * n + i] : v0;
    }
}

struct StartLevel {
  double kinetic, elastic, phi;
};
StartLevel start_level(const SimulationState& s) {
  return {kinetic_translational(s) + kinetic_rotational(s), elastic_energy(s), gravity_potential_term(s)};
}

}  // namespace

LedgerStart capture_ledger_start(const SimulationState& s) {
  return {s.cold.id, s.clusters.id, copy_out(sphere_arrays(s)), copy_out(cluster_arrays(s))};
}

void correct_ledger_start(SimulationState& s, const LedgerStart& st) {
  const auto sa = sphere_arrays(s);
  const auto ca = cluster_arrays(s);
  const std::vector<double> sphere_now = copy_out(sa), cluster_now = copy_out(ca);
  const auto at = match_ids(st.sphere_id, s.cold.id);
  const auto atc = match_ids(st.cluster_id, s.clusters.id);
  const std::size_t ns = st.sphere_id.size(), nc = st.cluster_id.size();
  put_start(sa, kSpherePos, st.sphere_v, ns, at, sphere_now, false);
  put_start(ca, kClusterPos, st.cluster_v, nc, atc, cluster_now, false);
  const StartLevel given = start_level(s);
  put_start(sa, kSpherePos, st.sphere_v, ns, at, sphere_now, true);
  put_start(ca, kClusterPos, st.cluster_v, nc, atc, cluster_now, true);
  const StartLevel equivalent = start_level(s);
  copy_in(sa, sphere_now);
  copy_in(ca, cluster_now);
  s.energy.initial_kinetic += equivalent.kinetic - given.kinetic;
  s.energy.initial_elastic += equivalent.elastic - given.elastic;
  s.energy.gravity_offset -= equivalent.phi - given.phi;
}

void bank_kick_change(SimulationState& s, const LedgerStart& st, double kick) {
  const ParticleStore& p = s.p;
  const ClusterStore& c = s.clusters;
  const auto at = match_ids(st.sphere_id, s.cold.id);
  const auto atc = match_ids(st.cluster_id, c.id);
  const std::size_t ns = st.sphere_id.size(), nc = st.cluster_id.size();
  const double g[3] = {s.gx, s.gy, s.gz};
  double sum = 0.0;   // sum m g.(v^- + v^+) / 2
  double dkin = 0.0;  // the step's kinetic energy change, every body and dof
  const auto before = [](const std::vector<double>& v, int array, std::size_t n, std::size_t j) {
    return v[static_cast<std::size_t>(array) * n + j];
  };
  for (std::size_t i = 0; i < s.ranges.spheres_end(); ++i) {
    if (at[i] < 0 || !(p.inv_mass[i] > 0)) continue;
    const std::size_t j = static_cast<std::size_t>(at[i]);
    const double v1[3] = {p.vx[i], p.vy[i], p.vz[i]}, w1[3] = {p.wx[i], p.wy[i], p.wz[i]};
    double e = 0.0, k = 0.0, r = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double v0 = before(st.sphere_v, kSpherePos + a, ns, j), w0 = before(st.sphere_v, kSpherePos + 3 + a, ns, j);
      e += g[a] * 0.5 * (v0 + v1[a]);
      k += v1[a] * v1[a] - v0 * v0;
      r += w1[a] * w1[a] - w0 * w0;
    }
    sum += e / p.inv_mass[i];
    dkin += 0.5 * k / p.inv_mass[i] + (p.inv_inertia[i] > 0 ? 0.5 * r / p.inv_inertia[i] : 0.0);
  }
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (atc[k] < 0 || !(c.inv_mass[k] > 0)) continue;
    const std::size_t j = static_cast<std::size_t>(atc[k]);
    const double v1[3] = {c.vx[k], c.vy[k], c.vz[k]};
    const double w1[3] = {c.wx[k], c.wy[k], c.wz[k]}, L1[3] = {c.Lx[k], c.Ly[k], c.Lz[k]};
    double e = 0.0, t = 0.0, r = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double v0 = before(st.cluster_v, kClusterPos + a, nc, j);
      const double w0 = before(st.cluster_v, kClusterPos + 3 + a, nc, j), L0 = before(st.cluster_v, kClusterPos + 6 + a, nc, j);
      e += g[a] * 0.5 * (v0 + v1[a]);
      t += v1[a] * v1[a] - v0 * v0;
      r += w1[a] * L1[a] - w0 * L0;
    }
    sum += c.mass[k] * e;
    dkin += 0.5 * (c.mass[k] * t + r);
  }
  // Every force did its work through vbar over the kick, dK = kick F.vbar, but the ledger
  // books it over dt: gravity through Phi (banked here), the contacts, supports and local
  // damping through their dt-based terms. Their share of the difference, (kick - dt) / kick
  // dK less gravity's, goes to the time-centring term (without it a restart or a set_time_step
  // on a loaded bed left a jump of (kick - dt) F_contact.vbar: 3.6 % of the kinetic energy
  // on the settled cluster bench bed, dt 5e-5 -> 1e-5 s).
  const double gravity = (kick - s.dt) * sum;
  s.energy.gravity_offset += gravity;
  if (s.ledger && kick > 0) s.energy.centring -= (kick - s.dt) / kick * dkin - gravity;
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

std::int64_t count_free_bodies(const SimulationState& s) {
  std::int64_t n = static_cast<std::int64_t>(s.ranges.last(SphereRanges::kVertical));
  for (std::size_t k = 0; k < s.clusters.size(); ++k) n += s.clusters.inv_mass[k] != 0;
  return n;
}

std::int64_t count_touching_wall_contacts(const SimulationState& s) {
  std::int64_t n = 0;
  for (std::uint8_t st : s.wall_contacts.state) n += st != 0;
  return n;
}

double compute_coordination_number(const SimulationState& s) {
  const std::size_t bodies = s.ranges.spheres_end() + s.clusters.size();
  if (bodies == 0) return 0.0;
  return 2.0 * static_cast<double>(count_touching_pairs(s)) / static_cast<double>(bodies);
}

}  // namespace voidspan::dem
