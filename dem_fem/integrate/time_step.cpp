#include "dem_fem/integrate/time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dem_fem/core/simulation_state.h"
#include "dem_fem/def/errors.h"

namespace voidspan::dem {

namespace {

struct BodyStiffness {
  double k[3] = {0, 0, 0};
  double kr[3] = {0, 0, 0};
};

/// Adds one contact seen from sphere i with unit normal n and contact point c.
void add_contact(const SimulationState& s, std::vector<BodyStiffness>& K, std::size_t i, const double n[3],
                 const double c[3], const PairParams& pp) {
  const ParticleStore& p = s.p;
  const std::int32_t cl = p.cluster[i];
  const std::size_t body = cl >= 0 ? s.ranges.end() + static_cast<std::size_t>(cl) : i;
  double g[3];  // centre of the body
  if (cl >= 0) {
    const auto cu = static_cast<std::size_t>(cl);
    g[0] = s.clusters.x[cu];
    g[1] = s.clusters.y[cu];
    g[2] = s.clusters.z[cu];
  } else {
    g[0] = p.x[i];
    g[1] = p.y[i];
    g[2] = p.z[i];
  }
  const double r[3] = {c[0] - g[0], c[1] - g[1], c[2] - g[2]};
  BodyStiffness& b = K[body];
  for (int a = 0; a < 3; ++a) {
    b.k[a] += (pp.kn - pp.kt) * n[a] * n[a] + pp.kt;
    // e_a x r
    double e[3] = {0, 0, 0};
    e[a] = 1.0;
    const double w[3] = {e[1] * r[2] - e[2] * r[1], e[2] * r[0] - e[0] * r[2], e[0] * r[1] - e[1] * r[0]};
    const double wn = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
    const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    b.kr[a] += pp.kn * wn * wn + pp.kt * (w2 - wn * wn);
  }
}

}  // namespace

TimeStepEstimate estimate_critical_time_step(const SimulationState& s) {
  const ParticleStore& p = s.p;
  const ClusterStore& cs = s.clusters;
  std::vector<BodyStiffness> K(s.ranges.end() + cs.size());
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const std::uint32_t i = s.pairs.i[k], j = s.pairs.j[k];
    const double d[3] = {p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]};
    const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double delta = p.radius[i] + p.radius[j] - dist;
    if (delta <= 0 || dist <= 0) continue;
    const double n[3] = {d[0] / dist, d[1] / dist, d[2] / dist};
    const double a = p.radius[i] - 0.5 * delta;
    const double c[3] = {p.x[i] + a * n[0], p.y[i] + a * n[1], p.z[i] + a * n[2]};
    const PairParams& pp = s.materials.get(static_cast<std::size_t>(p.material[i]), static_cast<std::size_t>(p.material[j]));
    add_contact(s, K, i, n, c, pp);
    add_contact(s, K, j, n, c, pp);
  }
  for (std::size_t k = 0; k < s.wall_contacts.size(); ++k) {
    const std::uint32_t i = s.wall_contacts.p[k], w = s.wall_contacts.w[k];
    const auto& nv = s.walls.normal[w];
    const double delta = s.walls.overlap(w, p.x[i], p.y[i], p.z[i], p.radius[i]);
    if (delta <= 0) continue;
    const double n[3] = {nv[0], nv[1], nv[2]};
    const double a = p.radius[i] - 0.5 * delta;
    const double c[3] = {p.x[i] - a * n[0], p.y[i] - a * n[1], p.z[i] - a * n[2]};
    add_contact(s, K, i, n, c, s.materials.get(static_cast<std::size_t>(s.walls.material[w]), static_cast<std::size_t>(p.material[i])));
  }

  // An elastic support adds its k_s to the sphere's vertical stiffness.
  for (std::size_t k = 0; k < s.support.size(); ++k) K[s.support.sphere[k]].k[2] += s.support.k[k];

  TimeStepEstimate est;
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](double inertia, double k, std::int64_t id, bool cluster, std::int32_t mat, const char* dof) {
    if (!(k > 0) || !(inertia > 0)) return;
    const double t = std::sqrt(2.0 * inertia / k);
    if (t < best) {
      best = t;
      est.limiting_id = id;
      est.limiting_is_cluster = cluster;
      est.limiting_material = s.def.materials[static_cast<std::size_t>(mat)].name;
      est.limiting_dof = dof;
    }
  };
  const SphereRanges& r = s.ranges;
  for (std::size_t i = 0; i < r.spheres_end(); ++i) {
    if (i >= r.first(SphereRanges::kFixed) && i < r.last(SphereRanges::kFixed)) continue;
    const double m = 1.0 / p.inv_mass[i];
    const double floor_k = s.materials.get(static_cast<std::size_t>(p.material[i]), static_cast<std::size_t>(p.material[i])).kn;
    const int a0 = i >= r.first(SphereRanges::kVertical) ? 2 : 0;
    for (int a = a0; a < 3; ++a) consider(m, std::max(K[i].k[a], floor_k), s.cold.id[i], false, p.material[i], "translation");
    if (i < r.last(SphereRanges::kFree))
      for (int a = 0; a < 3; ++a) consider(1.0 / p.inv_inertia[i], K[i].kr[a], s.cold.id[i], false, p.material[i], "rotation");
  }
  for (std::size_t c = 0; c < cs.size(); ++c) {
    const auto mob = static_cast<Mobility>(cs.mobility[c]);
    if (mob == Mobility::fixed) continue;
    const BodyStiffness& b = K[r.end() + c];
    const std::int32_t mat = p.material[cs.member_begin[c]];
    const double floor_k = s.materials.get(static_cast<std::size_t>(mat), static_cast<std::size_t>(mat)).kn;
    for (int a = mob == Mobility::vertical_only ? 2 : 0; a < 3; ++a)
      consider(cs.mass[c], std::max(b.k[a], floor_k), cs.id[c], true, mat, "translation");
    if (mob == Mobility::free)
      for (int a = 0; a < 3; ++a) consider(cs.i_min[c], b.kr[a], cs.id[c], true, mat, "rotation");
  }
  est.critical_s = best;
  est.chosen_s = s.dt;
  return est;
}

TimeStepLimits particle_time_step_limit(const SimulationState& s, double safety) {
  double kmax = 0.0;
  for (const PairParams& pp : s.materials.pairs) kmax = std::max(kmax, pp.kn);
  double t = std::numeric_limits<double>::infinity();
  TimeStepLimits L;
  L.safety = safety;
  // Strictly smaller only: the first body in store order names the limit (deterministic).
  auto consider = [&](double dt, std::int64_t id, bool cluster, std::int32_t mat, const char* term) {
    if (!(dt < t)) return;
    t = dt;
    L.particle_id = id;
    L.particle_is_cluster = cluster;
    L.particle_material = s.def.materials[static_cast<std::size_t>(mat)].name;
    L.particle_term = term;
  };
  const ParticleStore& p = s.p;
  for (std::size_t i = 0; i < s.ranges.spheres_end(); ++i)
    if (p.inv_mass[i] > 0) consider(std::sqrt(1.0 / (p.inv_mass[i] * kmax)), s.cold.id[i], false, p.material[i], "translation");
  for (std::size_t k = 0; k < s.support.size(); ++k) {  // a supported sphere: contact + support
    const std::uint32_t i = s.support.sphere[k];
    if (p.inv_mass[i] > 0)
      consider(std::sqrt(1.0 / (p.inv_mass[i] * (kmax + s.support.k[k]))), s.cold.id[i], false, p.material[i],
               "translation + elastic support");
  }
  const ClusterStore& cs = s.clusters;
  for (std::size_t c = 0; c < cs.size(); ++c) {
    const std::int32_t mat = p.material[cs.member_begin[c]];
    consider(std::sqrt(cs.mass[c] / kmax), cs.id[c], true, mat, "translation");
    double rmax = 0.0;
    for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) {
      const std::size_t o = m - cs.member_begin[0];
      rmax = std::max(rmax, std::sqrt(cs.ox[o] * cs.ox[o] + cs.oy[o] * cs.oy[o] + cs.oz[o] * cs.oz[o]) + p.radius[m]);
    }
    consider(std::sqrt(cs.i_min[c] / (kmax * rmax * rmax)), cs.id[c], true, mat, "rotation");
  }
  L.particles_s = safety * t;  // +inf when no body can move
  return L;
}

double default_time_step(const SimulationState& s, const TimeStepLimits& limits) {
  const double t = limits.particles_s;
  if (!std::isfinite(t)) {
    // No body limits the step (every sphere is fixed and there is no cluster, or there
    // is no particle), so none can be derived. A made-up one would still set how far
    // moving walls go per step and when the outputs are written, without anyone having
    // chosen it: ask for it.
    if (s.def.time_step.dt_s) return *s.def.time_step.dt_s;  // the caller applies it
    throw SceneError(
        "/time_step/dt_s: is required when no particle can move (every sphere is fixed and there is no cluster, "
        "or there is no particle): no contact stiffness limits the step, so none can be derived; give dt_s in s "
        "(it sets how far moving walls go per step and the times of the outputs)");
  }
  return t;
}

}  // namespace voidspan::dem
