// The spatial sort (Morton order of cells; clusters by centroid, members following) is
// a pure re-indexing: it must keep every cluster's members rigidly attached and owned,
// and change the dynamics only at round-off level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "dem_fem/model/quaternion.h"
#include "dem_fem/store/pair_store.h"
#include "dem_fem/neighbors/spatial_sort.h"
#include "dem_fem/core/simulation_state.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

SceneDef clusters_and_spheres(int sort_every) {
  SceneDef d = spheres_and_clusters(80, 31, 60, 32);
  d.neighbors.sort_every_rebuilds = sort_every;
  return d;
}

/// Members sit at centroid + R(q) offset and point back to their cluster.
void expect_rigid_and_owned(const SimulationState& s) {
  const ClusterStore& cs = s.clusters;
  const std::size_t base = cs.member_begin[0];
  ASSERT_EQ(base, s.ranges.first(SphereRanges::kMembers));
  for (std::size_t c = 0; c < cs.size(); ++c) {
    const Quat q{cs.qw[c], cs.qx[c], cs.qy[c], cs.qz[c]};
    for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) {
      EXPECT_EQ(s.p.cluster[m], static_cast<std::int32_t>(c));
      double rx, ry, rz;
      rotate(q, cs.ox[m - base], cs.oy[m - base], cs.oz[m - base], rx, ry, rz);
      EXPECT_NEAR(s.p.x[m], cs.x[c] + rx, 1e-12);
      EXPECT_NEAR(s.p.y[m], cs.y[c] + ry, 1e-12);
      EXPECT_NEAR(s.p.z[m], cs.z[c] + rz, 1e-12);
    }
  }
}

TEST(SpatialSort, ReordersClustersAndKeepsMembersAttached) {
  Simulation sim = build_simulation(clusters_and_spheres(1));
  SimulationState& s = sim.state();
  std::vector<std::int64_t> generated(s.clusters.size());
  for (std::size_t c = 0; c < generated.size(); ++c) generated[c] = static_cast<std::int64_t>(c);
  EXPECT_NE(s.clusters.id, generated) << "the first list build sorts the clusters of a random cloud";
  expect_rigid_and_owned(s);
  for (int k = 0; k < 3000; ++k) step(sim);  // falling: many rebuilds, each one sorting
  EXPECT_GT(s.neighbors.builds, 5);
  expect_rigid_and_owned(s);
}

TEST(SpatialSort, ChangesTheDynamicsOnlyAtRoundOff) {
  // Sorting at every rebuild vs never: only the summation order differs. Over a short
  // run (before granular chaos amplifies round-off) the bodies match to 1e-10 m.
  Simulation a = build_simulation(clusters_and_spheres(1));
  Simulation b = build_simulation(clusters_and_spheres(0));
  for (int k = 0; k < 300; ++k) {
    step(a);
    step(b);
  }
  std::map<std::int64_t, std::size_t> where;
  const ClusterStore& cb = b.state().clusters;
  for (std::size_t c = 0; c < cb.size(); ++c) where[cb.id[c]] = c;
  const ClusterStore& ca = a.state().clusters;
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t c = 0; c < ca.size(); ++c) {
    const std::size_t o = where.at(ca.id[c]);
    EXPECT_NEAR(ca.x[c], cb.x[o], 1e-10);
    EXPECT_NEAR(ca.z[c], cb.z[o], 1e-10);
    EXPECT_NEAR(ca.qw[c], cb.qw[o], 1e-9);
  }
  EXPECT_NEAR(energies(a).kinetic_translational, energies(b).kinetic_translational,
              1e-9 * energies(b).kinetic_translational);
}

TEST(SpatialSort, SplitsALargeBedInTwoWithTheInterfaceLayersAtTheCut) {
  // 24 x 12 x 16 = 4608 touching spheres (>= 4 scatter blocks): the longest extent is x.
  ParticleSourceDef lat;
  lat.kind = ParticleSourceDef::Kind::lattice;
  lat.counts = {24, 12, 16};
  lat.spacing_m = 0.02;  // touching lattice neighbours: each is a Verlet pair
  lat.diameter_m = 0.02;
  lat.origin = {0.01, 0.01, 0.01};
  Simulation sim = build_simulation(scene(material(1e5, 5e4, 0.5), {lat}));
  const SimulationState& s = sim.state();
  const std::size_t n = s.p.size(), cut = s.neighbors.part_cut;
  ASSERT_EQ(n, 4608u);
  ASSERT_EQ(cut, 2048u) << "the scatter-block boundary at or below n / 2 (blocks of " << kScatterBlock << ")";
  const double plane = *std::min_element(s.p.x.begin() + static_cast<long>(cut), s.p.x.end());
  for (std::size_t i = 0; i < cut; ++i) ASSERT_LE(s.p.x[i], plane) << "low side of the cut plane first";
  // Every pair that crosses the cut reaches into the leading layer of the high side,
  // which is a small, contiguous part of it.
  std::size_t layer_end = cut;
  while (layer_end < n && s.p.x[layer_end] < plane + 2.0 * s.neighbors.max_radius + s.neighbors.skin) ++layer_end;
  for (std::size_t i = layer_end; i < n; ++i) ASSERT_GE(s.p.x[i], plane + 2.0 * s.neighbors.max_radius + s.neighbors.skin);
  // The low side ends with its own layer within reach of the plane.
  std::size_t layer_begin = cut;
  while (layer_begin > 0 && s.p.x[layer_begin - 1] > plane - 2.0 * s.neighbors.max_radius - s.neighbors.skin) --layer_begin;
  for (std::size_t i = 0; i < layer_begin; ++i) ASSERT_LE(s.p.x[i], plane - 2.0 * s.neighbors.max_radius - s.neighbors.skin);
  std::size_t crossing = 0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    if (s.pairs.i[k] >= cut || s.pairs.j[k] < cut) continue;
    ++crossing;
    EXPECT_LT(s.pairs.j[k], layer_end);
    EXPECT_GE(s.pairs.i[k], layer_begin);
  }
  EXPECT_GT(crossing, 0u);
  EXPECT_LT(layer_end - cut, (n - cut) / 4) << "the layer is a thin slab next to the plane";
  EXPECT_LT(cut - layer_begin, cut / 4) << "so is the low side's";
  // So only the low side's last blocks reach the high side (the fused stage runs those
  // first), and only the high side's first blocks are reached from the low side.
  const std::size_t last_low_block = (cut - 1) / kScatterBlock, first_low_reaching = layer_begin / kScatterBlock;
  for (std::size_t b = 0; b < first_low_reaching; ++b) EXPECT_LT(s.pairs.block_max_j[b], cut) << "block " << b;
  EXPECT_GE(s.pairs.block_max_j[last_low_block], cut);
  // The slots of the pairs across the cut (written by one thread, read by the other)
  // are the last ones, so they share no cache line with slots that stay in one core.
  const std::size_t slots = s.pairs.cross_js.size();
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    if (s.pairs.slot[k] == kInBlock) continue;
    const bool across = s.pairs.i[k] < cut && s.pairs.j[k] >= cut;
    EXPECT_EQ(s.pairs.slot[k] >= slots - crossing, across) << "pair " << k;
  }
}

TEST(SpatialSort, AClusterSceneIsCutBetweenClusters) {
  // 1200 two-sphere clusters (2400 member spheres, no free spheres): the cut falls at
  // sphere 1024, i.e. after cluster 512, and the pairs across it reach only the high
  // part's leading clusters.
  ParticleSourceDef cloud;
  cloud.kind = ParticleSourceDef::Kind::random_cloud;
  cloud.clusters = true;
  cloud.count = 1200;
  cloud.seed = 9;
  cloud.box_min = {0, 0, 0};
  cloud.box_max = {0.5, 0.3, 0.3};
  cloud.diameter_min_m = cloud.diameter_max_m = 0.02;
  Simulation sim = build_simulation(scene(material(1e5, 5e4, 0.5), {cloud}));
  const SimulationState& s = sim.state();
  ASSERT_EQ(s.p.size(), 2400u);
  const std::size_t cut = s.neighbors.part_cut;
  ASSERT_EQ(cut, 1024u);
  const double plane = *std::min_element(s.clusters.x.begin() + 512, s.clusters.x.end());
  for (std::size_t c = 0; c < 512; ++c) ASSERT_LE(s.clusters.x[c], plane) << "low side first (x is the longest extent)";
  std::size_t crossing = 0, deepest = 0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    if (s.pairs.i[k] >= cut || s.pairs.j[k] < cut) continue;
    ++crossing;
    deepest = std::max<std::size_t>(deepest, s.pairs.j[k]);
  }
  EXPECT_GT(crossing, 0u);
  EXPECT_LT(deepest - cut, (s.p.size() - cut) / 3) << "crossing pairs reach only the leading layer";
}

}  // namespace
}  // namespace voidspan::dem
