// Small scene builders shared by the DEM tests (explicit sphere/cluster lists, no files),
// and the message of the SceneError a bad scene is refused with.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dem_fem/def/errors.h"
#include "dem_fem/def/scene_def.h"
#include "dem_fem/scene/simulation.h"
#include "thrown_error.h"

namespace voidspan::dem::test {

using voidspan::test::contains_all;
using voidspan::test::thrown_message;

inline MaterialDef material(double kn, double kt, double mu, double density = 2650.0) {
  return {.density_kg_per_m3 = density,
          .normal_stiffness_N_per_m = kn,
          .tangential_stiffness_N_per_m = kt,
          .friction_coefficient = mu,
          .viscous = {}};
}

inline ParticleSourceDef::Item item(Vec3d pos, double d, Vec3d v = {0, 0, 0}, Vec3d w = {0, 0, 0}, Vec3d axis = {0, 0, 1}) {
  return {.position = pos, .diameter_m = d, .velocity = v, .angular_velocity = w, .axis = axis};
}

inline ParticleSourceDef list_source(std::vector<ParticleSourceDef::Item> items, bool clusters = false,
                                     Mobility mob = Mobility::free) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::list;
  s.items = std::move(items);
  s.clusters = clusters;
  s.mobility = mob;
  return s;
}

/// A seeded random cloud of `count` spheres, diameters in [d_min, d_max], in the box lo..hi.
inline ParticleSourceDef random_cloud(std::uint64_t seed, int count, Vec3d lo, Vec3d hi, double d_min, double d_max) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::random_cloud;
  s.seed = seed;
  s.count = count;
  s.box_min = lo;
  s.box_max = hi;
  s.diameter_min_m = d_min;
  s.diameter_max_m = d_max;
  return s;
}

inline WallDef plane(Vec3d point, Vec3d normal, const char* name = "plane") {
  WallDef w;
  w.kind = WallDef::Kind::plane;
  w.point = point;
  w.normal = normal;
  w.name = name;
  return w;
}

inline WallDef box(Vec3d lo, Vec3d hi) {
  WallDef w;
  w.kind = WallDef::Kind::box;
  w.box_min = lo;
  w.box_max = hi;
  w.name = "box";
  return w;
}

/// Zero gravity, one material, the given sources and walls.
inline SceneDef scene(const MaterialDef& m, std::vector<ParticleSourceDef> src, std::vector<WallDef> walls = {}) {
  SceneDef d;
  d.materials = {m};
  d.sources = std::move(src);
  d.walls = std::move(walls);
  d.gravity_m_per_s2 = {0, 0, 0};
  return d;
}

/// A settling bed: seeded random cloud of spheres in a box with gravity and friction.
inline SceneDef settling_bed(int count, std::uint64_t seed, double alpha, bool viscous) {
  MaterialDef m = material(1e5, 5e4, 0.5);
  if (viscous) {
    m.viscous.mode = ViscousDampingDef::Mode::ratio;
    m.viscous.normal = 0.3;
    m.viscous.tangential = 0.1;
  }
  SceneDef d = scene(m, {random_cloud(seed, count, {0, 0, 0}, {0.12, 0.12, 0.3}, 0.012, 0.02)},
                     {box({0, 0, 0}, {0.12, 0.12, 0.3})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.damping.local_alpha = alpha;
  return d;
}

/// A settling bed of `spheres` spheres plus `clusters` two-sphere clusters (second
/// random cloud in the same box, its own seed): the mixed scene of the regressions.
inline SceneDef spheres_and_clusters(int spheres, std::uint64_t seed, int clusters, std::uint64_t cluster_seed) {
  SceneDef d = settling_bed(spheres, seed, 0.1, true);
  ParticleSourceDef c = d.sources[0];
  c.clusters = true;
  c.count = clusters;
  c.seed = cluster_seed;
  d.sources.push_back(c);
  return d;
}

/// `steps` steps through run() (its checks, observers and stop rules, unlike step()).
inline RunSummary run_for_steps(Simulation& sim, std::int64_t steps) {
  RunDef r;
  r.steps = steps;
  return run(sim, r);
}

/// The message of the SceneError that building `d` throws ("" and a test failure when it builds).
inline std::string scene_error(const SceneDef& d) {
  return thrown_message<SceneError>([&] { (void)build_simulation(d); });
}

inline double norm(const Vec3d& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace voidspan::dem::test
