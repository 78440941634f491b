// Bad scene input is a SceneError naming the field (issue 3, point 3), and the stage
// list contains only what the scene needs (point 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "dem_fem/scene/errors.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

void expect_scene_error(const SceneDef& d, const std::string& field) {
  try {
    build_simulation(d);
    ADD_FAILURE() << "expected SceneError naming " << field;
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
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

TEST(SceneInput, UnsatisfiableRandomCloud) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::random_cloud;
  s.count = 1000;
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
