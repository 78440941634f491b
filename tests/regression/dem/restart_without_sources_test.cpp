// Restart from a checkpoint with a scene that has NO sources (hang report): the engine
// used to derive skin, cell size, domain and stage list from zero particles before
// loading the checkpoint, so the first neighbour rebuild spun forever on a cell size of
// 0 and the stage list had no integrators. Now everything particle-derived comes from
// the restored state. Oracle: the uninterrupted run, compared bitwise. Step counts are
// small so a regression fails fast rather than hanging for long.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "dem_fem/model/cell_grid.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/core/simulation_state.h"
#include "regression/dem/bitwise_compare.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;


void steps(Simulation& sim, int n) {
  for (int k = 0; k < n; ++k) step(sim);
}

/// Two spheres falling onto a floor, one hitting the other: contacts with history, wall
/// contacts, several rebuilds.
SceneDef two_spheres() {
  SceneDef d = scene(material(1e5, 5e4, 0.5),
                     {list_source({item({0.0, 0.0, 0.011}, 0.02), item({0.004, 0.0, 0.05}, 0.02, {0, 0, -0.5})})},
                     {plane({0, 0, 0}, {0, 0, 1}, "floor")});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  return d;
}

/// Spheres plus clusters in a box (cluster stages must exist in the restart too).
SceneDef mixed_small() {
  SceneDef d = scene(material(1e5, 5e4, 0.4),
                     {list_source({item({0.02, 0.02, 0.012}, 0.02), item({0.045, 0.02, 0.012}, 0.02),
                                   item({0.03, 0.045, 0.03}, 0.018, {0.1, 0, 0}), item({0.05, 0.05, 0.05}, 0.02)}),
                      list_source({item({0.03, 0.03, 0.07}, 0.02, {0, 0, -0.3}, {0, 0, 0}, {1, 0, 0}),
                                   item({0.06, 0.06, 0.09}, 0.02, {0, 0, 0}, {0, 2, 0})},
                                  true)},
                     {box({0, 0, 0}, {0.08, 0.08, 0.12})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.neighbors.sort_every_rebuilds = 2;  // spatial sorts on both sides of the checkpoint
  return d;
}

void check_sourceless_restart(const SceneDef& def, int n, const char* file) {
  const std::string path = temp_path(file);
  Simulation full = build_simulation(def);
  steps(full, 2 * n);

  Simulation first = build_simulation(def);
  steps(first, n);
  write_checkpoint(first, path);

  SceneDef again = def;
  again.sources.clear();  // the reported case: restart_from and no sources
  again.restart_from = path;
  Simulation resumed = build_simulation(again);
  EXPECT_EQ(step_count(resumed), n);
  EXPECT_EQ(particles(resumed).size(), particles(first).size());
  EXPECT_EQ(stage_names(resumed), stage_names(full)) << "stage list must come from the restored state";
  EXPECT_GT(time_step_estimate(resumed).critical_s, 0.0);
  steps(resumed, n);
  expect_identical(full.state(), resumed.state());
  EXPECT_GT(full.state().neighbors.builds, 2) << "the run must cross neighbour rebuilds";
  std::remove(path.c_str());
}

TEST(RestartWithoutSources, TwoSpheresAreBitwiseIdentical) { check_sourceless_restart(two_spheres(), 400, "vs_two.ckpt"); }

TEST(RestartWithoutSources, SpheresAndClustersAreBitwiseIdentical) {
  check_sourceless_restart(mixed_small(), 400, "vs_mixed.ckpt");
}

TEST(RestartWithoutSources, SameResultAsRestartWithSources) {
  const std::string path = temp_path("vs_both.ckpt");
  Simulation first = build_simulation(mixed_small());
  steps(first, 150);
  write_checkpoint(first, path);
  SceneDef with = mixed_small(), without = mixed_small();
  with.restart_from = without.restart_from = path;
  without.sources.clear();
  Simulation a = build_simulation(with);
  Simulation b = build_simulation(without);
  steps(a, 100);
  steps(b, 100);
  expect_identical(a.state(), b.state());
  std::remove(path.c_str());
}

TEST(RestartWithoutSources, ZeroParticlesWithoutRestartNamesSources) {
  SceneDef d = two_spheres();
  d.sources.clear();
  EXPECT_TRUE(contains_all(scene_error(d), {"/sources"}));
}

TEST(RestartWithoutSources, InfiniteSkinIsASceneError) {
  SceneDef d = two_spheres();
  d.neighbors.skin_m = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(contains_all(scene_error(d), {"/neighbors/skin_m"}));
}

TEST(NeighbourGrid, DegenerateCellSizeFailsInsteadOfHanging) {
  const std::vector<double> x = {0.0, 0.5}, y = {0.0, 0.0}, z = {0.0, 0.25};
  std::vector<std::uint32_t> a, b, c;
  for (double h : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    EXPECT_THROW((void)bin_points(x.data(), y.data(), z.data(), x.size(), h, a, b, c), SimulationFailure) << h;
  const std::vector<double> far = {0.0, std::numeric_limits<double>::infinity()};
  EXPECT_THROW((void)bin_points(far.data(), y.data(), z.data(), far.size(), 0.1, a, b, c), SimulationFailure);
  // A huge extent with a tiny cell is bounded by enlarging the cell, not an error.
  const std::vector<double> wide = {0.0, 1e12};
  const CellGrid g = bin_points(wide.data(), y.data(), z.data(), wide.size(), 1e-6, a, b, c);
  EXPECT_LE(static_cast<double>(g.n[0]) * g.n[1] * g.n[2], 4.0 * 2 + 64.0);
}

}  // namespace
}  // namespace voidspan::dem
