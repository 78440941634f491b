// More threads than cores (issue 14, "More than 2 threads"): 4 and 8 threads on the
// 2-core machine give bitwise the 1-thread trajectories on scenes that every thread
// gets blocks of: the settled 10k bench bed with its walls, and a box of colliding
// clusters. A thread may not be running when another waits on its flag
// (the fused sphere stage, core/sphere_pipeline.cpp), so this also checks that the
// wait neither deadlocks nor reads a block before its pairs are done.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "dem_fem/core/block_partition.h"
#include "dem_fem/core/simulation_state.h"
#include "regression/dem/bitwise_compare.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

/// The peer benchmark's settled bed (data/examples/bench_packed_10000.json): 10,000
/// spheres of 10-20 mm radius, 22k contacts, six walls, viscous damping.
SceneDef packed_bed(int threads) {
  MaterialDef m = material(1e6, 5e5, 0.5);
  m.viscous.mode = ViscousDampingDef::Mode::rate;
  m.viscous.normal = 2770;
  m.viscous.tangential = 1385;
  ParticleSourceDef src;
  src.kind = ParticleSourceDef::Kind::file;
  src.path = std::string(VOIDSPAN_SOURCE_DIR) + "/data/packings/scene_packed_10000.txt";
  SceneDef d = scene(m, {src}, {box({0, 0, 0}, {0.714, 0.714, 1.512})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.time_step.dt_s = 1e-5;
  d.neighbors.skin_m = 0.005;
  d.threads = threads;
  return d;
}

/// 2304 two-sphere clusters (4608 spheres) upright on a lattice 3 mm apart, with seeded
/// random velocities (up to 0.5 m/s) and spins, in a box under gravity: they collide
/// within a few dozen steps, and the list is rebuilt several times.
SceneDef colliding_clusters(int threads) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> v(-0.5, 0.5), w(-20.0, 20.0);
  std::vector<ParticleSourceDef::Item> items;
  for (int ix = 0; ix < 16; ++ix)
    for (int iy = 0; iy < 16; ++iy)
      for (int iz = 0; iz < 9; ++iz)
        items.push_back(item({0.0115 + 0.023 * ix, 0.0115 + 0.023 * iy, 0.016 + 0.033 * iz}, 0.02, {v(rng), v(rng), v(rng)},
                             {w(rng), w(rng), w(rng)}));
  SceneDef d = scene(material(1e5, 5e4, 0.5), {list_source(items, true)}, {box({0, 0, 0}, {0.37, 0.37, 0.3})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.damping.local_alpha = 0.1;
  d.threads = threads;
  return d;
}

/// Every thread of `threads` owns a block, and some thread owns a block that an
/// earlier thread's pairs reach (so the flag wait is exercised).
void expect_split(const SimulationState& s, int threads) {
  const PairStore& ps = s.pairs;
  bool reached = false;
  for (int t = 0; t < threads; ++t) {
    const auto [first, last] = thread_blocks(ps.i_begin.data(), s.p.size(), ps.block_min_i.size(), t, threads,
                                             s.neighbors.part_cut);
    EXPECT_LT(first, last) << "thread " << t << " of " << threads << " owns no block";
    for (std::size_t b = first; b < last; ++b) reached = reached || ps.block_min_i[b] < first * kScatterBlock;
  }
  EXPECT_TRUE(reached) << "no thread of " << threads << " owns a block that an earlier thread's pairs reach";
}

void expect_threads_match_one(SceneDef (*make)(int), int steps, std::int64_t min_contacts, std::int64_t min_builds) {
  Simulation one = build_simulation(make(1));
  for (int k = 0; k < steps; ++k) step(one);
  EXPECT_GT(contact_count(one), min_contacts);
  EXPECT_GE(one.state().neighbors.builds, min_builds);
  for (int threads : {4, 8}) {
    Simulation more = build_simulation(make(threads));
    for (int k = 0; k < steps; ++k) step(more);
    expect_split(more.state(), threads);
    expect_identical(one.state(), more.state());
  }
}

TEST(Determinism, FourAndEightThreadsOnTwoCoresMatchOneOnTheBenchBed) { expect_threads_match_one(&packed_bed, 100, 20000, 1); }

TEST(Determinism, FourAndEightThreadsOnTwoCoresMatchOneWithClusters) {
  expect_threads_match_one(&colliding_clusters, 200, 100, 4);
}

}  // namespace
}  // namespace voidspan::dem
