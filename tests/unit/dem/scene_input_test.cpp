// Bad scene input is a SceneError naming the field (issue 3, point 3), and the stage
// list contains only what the scene needs (point 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "dem_fem/def/errors.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

void expect_scene_error(const SceneDef& d, const std::string& field) {
  EXPECT_TRUE(contains_all(scene_error(d), {field}));
}

SceneDef one_sphere() { return scene(material(1e6, 5e5, 0.5), {list_source({item({0, 0, 0}, 0.02)})}); }

TEST(SceneInput, ZeroRadius) {
  SceneDef d = one_sphere();
  d.sources[0].items[0].diameter_m = 0.0;
  expect_scene_error(d, "/sources/0/items/0/diameter_m");
}

TEST(SceneInput, NegativeStiffnessAndFriction) {
  SceneDef d = one_sphere();
  d.materials[0].normal_stiffness_N_per_m = -1;
  d.materials[0].friction_coefficient = -0.1;
  expect_scene_error(d, "/materials/0/normal_stiffness_N_per_m");
  expect_scene_error(d, "/materials/0/friction_coefficient");
}

TEST(SceneInput, UnknownMaterial) {
  SceneDef d = one_sphere();
  d.sources[0].material = "sand";
  expect_scene_error(d, "/sources/0/material");
}

// No moving body means no contact stiffness limits the step, so none can be derived:
// a step nobody chose (1e-5 s before) would still set how far a moving wall goes per
// step and the output times. It must be given.
TEST(SceneInput, WithoutAMovingParticleTheTimeStepMustBeGiven) {
  SceneDef d = scene(material(1e6, 5e5, 0.5), {list_source({item({0, 0, 0.01}, 0.02), item({0.05, 0, 0.01}, 0.02)},
                                                           false, Mobility::fixed)});
  expect_scene_error(d, "/time_step/dt_s: is required when no particle can move");
  d.time_step.dt_s = 2e-4;
  const Simulation sim = build_simulation(d);
  EXPECT_EQ(time_step_s(sim), 2e-4);
}

// An unknown wall material is refused, never taken as the first material.
TEST(SceneInput, UnknownWallMaterialIsNamedWithASuggestion) {
  SceneDef d = one_sphere();
  d.materials[0].name = "sand";
  d.sources[0].material = "sand";
  d.walls = {plane({0, 0, -0.5}, {0, 0, 1}, "floor"), plane({0, 0, 0.5}, {0, 0, -1}, "lid")};
  d.walls[0].material = "sand";
  d.walls[1].material = "sandd";
  expect_scene_error(d, "/walls/1/material: unknown material \"sandd\" (did you mean \"sand\"?)");
}

TEST(SceneInput, UnsatisfiableRandomCloud) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::random_cloud;
  // 250 spheres fill 0.6 of the box grown by one diameter: below random close packing
  // (0.64, above which validate_scene rejects the count outright), so the generator
  // tries, and fails after its attempts.
  s.count = 250;
  s.box_min = {0, 0, 0};
  s.box_max = {0.1, 0.1, 0.1};
  s.diameter_min_m = s.diameter_max_m = 0.02;
  s.max_attempts_per_particle = 50;
  expect_scene_error(scene(material(1e6, 5e5, 0.5), {s}), "/sources/0: random cloud cannot be satisfied");
}

TEST(SceneInput, MissingParticleFile) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::file;
  s.path = "/nonexistent/particles.txt";
  expect_scene_error(scene(material(1e6, 5e5, 0.5), {s}), "/sources/0/path");
}

TEST(SceneInput, ReadsTheBenchmarkFileFormat) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::file;
  s.path = std::string(VOIDSPAN_SOURCE_DIR) + "/data/packings/scene_packed_10000.txt";
  ASSERT_TRUE(std::ifstream(s.path).good()) << "the repo ships " << s.path;
  Simulation sim = build_simulation(scene(material(1e6, 5e5, 0.5), {s}));
  EXPECT_EQ(particles(sim).size(), 10000u);
}

ParticleSourceDef cluster_lattice(double spacing, std::uint64_t seed) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::lattice;
  s.clusters = true;
  s.random_orientation = true;
  s.seed = seed;
  s.origin = {0, 0, 0};
  s.counts = {4, 4, 4};
  s.spacing_m = spacing;
  s.diameter_m = 0.02;
  return s;
}

// A randomly oriented cluster lattice may be denser than the cluster length (1.5 D)
// allows when aligned: every cluster is turned until it misses the ones before.
TEST(SceneInput, RandomlyOrientedClusterLatticeHasNoOverlaps) {
  const Simulation sim = build_simulation(scene(material(1e6, 5e5, 0.5), {cluster_lattice(0.028, 7)}));
  const ParticleView p = particles(sim);
  ASSERT_EQ(p.size(), 2u * 64u);
  double min_gap = 1e300;
  int tilted = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.cluster[i] == p.cluster[j]) {  // the two members of one cluster: its axis
        if (std::abs(p.z[j] - p.z[i]) < 0.99 * 0.01) ++tilted;
        continue;
      }
      const double d = std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]);
      min_gap = std::min(min_gap, d - p.radius[i] - p.radius[j]);
    }
  EXPECT_GE(min_gap, 0.0) << "members of different clusters overlap";
  EXPECT_GT(tilted, 32) << "axes should be random, not all along z";
  // Same seed, same lattice.
  const Simulation again = build_simulation(scene(material(1e6, 5e5, 0.5), {cluster_lattice(0.028, 7)}));
  const ParticleView q = particles(again);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(q.x[i], p.x[i]);
}

TEST(SceneInput, TooDenseRandomLatticeIsAnInputError) {
  // At 1.0 D no orientation of a 1.5 D cluster misses all six face neighbours.
  ParticleSourceDef s = cluster_lattice(0.02, 1);
  s.max_attempts_per_particle = 50;
  expect_scene_error(scene(material(1e6, 5e5, 0.5), {s}), "/sources/0: lattice site");
}

TEST(SceneInput, StageListHoldsOnlyWhatTheSceneContains) {
  Simulation bare = build_simulation(one_sphere());
  const auto names = stage_names(bare);
  auto has = [&](const std::vector<std::string>& v, const char* n) { return std::find(v.begin(), v.end(), n) != v.end(); };
  EXPECT_FALSE(has(names, "wall_forces"));
  EXPECT_FALSE(has(names, "cluster_reduce"));
  EXPECT_FALSE(has(names, "integrate_clusters"));
  EXPECT_FALSE(has(names, "walls_move"));
  SceneDef d = scene(material(1e6, 5e5, 0.5), {list_source({item({0, 0, 0.05}, 0.02)}, true)}, {plane({0, 0, 0}, {0, 0, 1})});
  const auto full = stage_names(build_simulation(d));
  EXPECT_TRUE(has(full, "wall_forces"));
  EXPECT_TRUE(has(full, "cluster_reduce"));
  EXPECT_TRUE(has(full, "integrate_clusters"));
  EXPECT_FALSE(has(full, "integrate_spheres")) << "no free spheres, no sphere integration";
}

}  // namespace
}  // namespace voidspan::dem
