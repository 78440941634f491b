// The memory estimate of a scene (issue 15 finding 4): what it counts, from the
// SceneDef alone. Its agreement with a measured run is a CLI test
// (tests/cli/memory_estimate_case.cmake, bench_packed_10000 within a factor 2).
#include <gtest/gtest.h>

#include <cmath>

#include "dem_fem/scene/memory_estimate.h"

namespace voidspan::dem {
namespace {

ParticleSourceDef cloud(std::int64_t count, double d, bool clusters = false) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::random_cloud;
  s.count = count;
  s.diameter_min_m = s.diameter_max_m = d;
  s.box_min = {0, 0, 0};
  s.box_max = {1, 1, 1};
  s.clusters = clusters;
  return s;
}

TEST(MemoryEstimate, PairsOfASettledBedFromTheSkin) {
  SceneDef def;
  def.sources = {cloud(1000, 0.01)};
  def.neighbors.skin_m = 0.001;  // s / d = 0.1
  const SceneMemoryEstimate e = estimate_scene_memory(def);
  EXPECT_EQ(e.spheres, 1000);
  EXPECT_EQ(e.clusters, 0);
  // Half of (6 contacts + the centres in the shell [d, d + s] at solid fraction 0.64):
  // 0.64 * 8 * ((1 + s/d)^3 - 1) = 1.69472 per sphere.
  EXPECT_NEAR(e.neighbour_pairs, 1000 * 0.5 * (6 + 0.64 * 8 * (std::pow(1.1, 3) - 1)), 1e-9);
  const SceneMemoryCosts c;
  EXPECT_NEAR(e.bytes, c.program_bytes + 1000 * c.sphere_bytes + e.neighbour_pairs * c.pair_bytes, 1e-6);
}

TEST(MemoryEstimate, AHugeSkinListsEveryPairOnce) {
  SceneDef def;
  def.sources = {cloud(10000, 0.01)};
  def.neighbors.skin_m = 1e12;  // the malformed-config test's mutant: an O(N^2) list
  EXPECT_EQ(estimate_scene_memory(def).neighbour_pairs, 0.5 * 10000.0 * 9999.0);
}

TEST(MemoryEstimate, ClustersCountTheirMembersAndLatticesTheirSites) {
  SceneDef def;
  def.sources = {cloud(100, 0.02, true)};  // the default cluster: two members
  ParticleSourceDef lattice;
  lattice.kind = ParticleSourceDef::Kind::lattice;
  lattice.counts = {10, 20, 30};
  lattice.diameter_m = 0.01;
  lattice.spacing_m = 0.011;
  def.sources.push_back(lattice);
  const SceneMemoryEstimate e = estimate_scene_memory(def);
  EXPECT_EQ(e.spheres, 200 + 6000);
  EXPECT_EQ(e.clusters, 100);
}

TEST(MemoryEstimate, ACloudOfABillionSpheresNeedsATerabyte) {
  SceneDef def;
  def.sources = {cloud(1000000000, 0.0125)};
  const SceneMemoryEstimate e = estimate_scene_memory(def);
  EXPECT_EQ(e.spheres, 1e9);
  EXPECT_GT(e.bytes, 1e12);  // 710 B per sphere alone: 0.71 TB
  EXPECT_LT(e.bytes, 2e12);
  EXPECT_EQ(format_bytes(e.bytes), "1.3 TB");
}

}  // namespace
}  // namespace voidspan::dem
