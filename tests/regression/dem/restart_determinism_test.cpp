// Checkpoint/restart and determinism (issue 3, point 3 and 5): a run of 2N steps equals
// N steps + checkpoint + restart + N steps bitwise (contact history included), 1 and 2
// threads give bitwise identical states (fixed-order gathers and block reductions), and
// truncated / foreign checkpoint files are input errors. The oracle is the state
// itself, compared array by array.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "dem_fem/core/archive.h"
#include "dem_fem/core/block_partition.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/core/simulation_state.h"
#include "regression/dem/bitwise_compare.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;
constexpr int kSteps = 1500;  // crosses several rebuilds and spatial sorts


SceneDef mixed_scene(int threads) {
  SceneDef d = spheres_and_clusters(120, 11, 30, 12);
  d.neighbors.sort_every_rebuilds = 3;  // exercise the spatial sort + history permutation
  d.threads = threads;
  return d;
}

void steps(Simulation& sim, int n) {
  for (int k = 0; k < n; ++k) step(sim);
}

/// The mixed scene on one thread after `n` steps, its checkpoint written to `path`.
Simulation checkpointed(const std::string& path, int n) {
  Simulation sim = build_simulation(mixed_scene(1));
  steps(sim, n);
  write_checkpoint(sim, path);
  return sim;
}

TEST(Restart, CheckpointRestartIsBitwiseIdentical) {
  const std::string path = temp_path("voidspan_dem_restart.ckpt");
  Simulation full = build_simulation(mixed_scene(1));
  steps(full, 2 * kSteps);

  checkpointed(path, kSteps);
  SceneDef again = mixed_scene(1);
  again.restart_from = path;
  Simulation resumed = build_simulation(again);
  EXPECT_EQ(step_count(resumed), kSteps);
  steps(resumed, kSteps);
  expect_identical(full.state(), resumed.state());
  EXPECT_GT(full.state().neighbors.builds, 2) << "the run must cross neighbour rebuilds";
  EXPECT_GT(full.state().neighbors.epochs, 0) << "and epochs of the active pair sublist (checkpointed)";
  std::remove(path.c_str());
}

TEST(Restart, AGivenTimeStepOverridesTheCheckpointsAndIsChecked) {
  const std::string path = temp_path("voidspan_dem_restart_dt.ckpt");
  const Simulation first = checkpointed(path, 50);
  const double dt0 = time_step_s(first);
  SceneDef keep = mixed_scene(1);
  keep.restart_from = path;
  EXPECT_EQ(time_step_s(build_simulation(keep)), dt0);  // none given: the checkpoint's
  SceneDef shorter = keep;
  shorter.time_step.dt_s = 0.5 * dt0;
  Simulation resumed = build_simulation(shorter);
  EXPECT_EQ(time_step_s(resumed), 0.5 * dt0);
  steps(resumed, 20);
  EXPECT_EQ(step_count(resumed), 70);
  SceneDef unstable = keep;
  unstable.time_step.dt_s = 100.0 * dt0;
  EXPECT_TRUE(contains_all(scene_error(unstable), {"/time_step/dt_s"})) << "a dt above the stable limit";
  std::remove(path.c_str());
}

TEST(Restart, TruncatedOrForeignFilesAreInputErrors) {
  const std::string path = temp_path("voidspan_dem_bad.ckpt");
  Simulation sim = checkpointed(path, 10);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto expect_error = [&](const std::string& content, const char* what) {
    { std::ofstream(path, std::ios::binary | std::ios::trunc) << content; }
    EXPECT_TRUE(contains_all(thrown_message<SceneError>([&] { read_checkpoint(sim, path); }), {what}));
  };
  expect_error(bytes.substr(0, bytes.size() / 2), "truncated");
  expect_error("P3\n2 2\n255\n", "not a voidspan DEM checkpoint");
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x40;
  expect_error(flipped, "checksum");
  std::remove(path.c_str());
}

TEST(Restart, SectionsAreMatchedByNameAndAMissingOrForeignOneIsNamed) {
  // A body type adds its own checkpoint section (core/state_registry.h): a checkpoint
  // of a scene without it, or with one this scene lacks, must say which.
  const std::string path = temp_path("voidspan_dem_sections.ckpt");
  checkpointed(path, 10);
  Simulation more = build_simulation(mixed_scene(1));
  more.state().sections.push_back({"sheet", [](Archive&, SimulationState&) {}});
  EXPECT_TRUE(contains_all(thrown_message<SceneError>([&] { read_checkpoint(more, path); }), {"no \"sheet\" section"}));
  Simulation fewer = build_simulation(mixed_scene(1));
  fewer.state().sections.pop_back();  // "domain"
  EXPECT_TRUE(contains_all(thrown_message<SceneError>([&] { read_checkpoint(fewer, path); }),
                           {"\"domain\" section that this scene has no part for"}));
  std::remove(path.c_str());
}

/// Settles the mixed scene on one thread, then continues the same contact-rich state
/// on 1 and on `threads` threads (few steps: thread wake-ups dominate such a small
/// scene) and compares bitwise.
void expect_threads_identical(int threads, const char* file) {
  const std::string path = temp_path(file);
  Simulation settle = build_simulation(mixed_scene(1));
  steps(settle, 3 * kSteps);  // the cloud has landed: contacts on every thread's share
  write_checkpoint(settle, path);
  SceneDef one = mixed_scene(1), more = mixed_scene(threads);
  one.restart_from = more.restart_from = path;
  Simulation a = build_simulation(one);
  Simulation b = build_simulation(more);
  b.state().parallel_min = 0;  // really split these small loops between the threads
  steps(a, 60);
  steps(b, 60);
  EXPECT_GT(contacts(a).size(), 0u) << "the continued state must have contacts";
  expect_identical(a.state(), b.state());
  std::remove(path.c_str());
}

TEST(Determinism, OneAndTwoThreadsAreBitwiseIdentical) { expect_threads_identical(2, "voidspan_dem_threads.ckpt"); }



/// 2592 free spheres (18 x 18 x 8, touching lattice) dropped into a box: large enough
/// for the two-part sphere order, for the parallel paths of every stage (default
/// thresholds) and for a wall stage split between the threads (324 floor contacts plus
/// the side walls).
SceneDef dropped_lattice(int threads) {
  ParticleSourceDef lat;
  lat.kind = ParticleSourceDef::Kind::lattice;
  lat.counts = {18, 18, 8};
  lat.spacing_m = 0.02;
  lat.diameter_m = 0.02;
  lat.origin = {0.01, 0.01, 0.0101};
  SceneDef d = scene(material(1e5, 5e4, 0.5), {lat}, {box({0, 0, 0}, {0.36, 0.36, 0.4})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.damping.local_alpha = 0.1;
  d.threads = threads;
  return d;
}

TEST(Determinism, TwoThreadsSplitAtTheTwoPartCutAndStayBitwiseIdentical) {
  Simulation a = build_simulation(dropped_lattice(1));
  Simulation b = build_simulation(dropped_lattice(2));
  EXPECT_EQ(b.state().neighbors.part_cut, 1024u) << "the block boundary at or below 2592 / 2";
  steps(a, 250);
  steps(b, 250);
  EXPECT_GT(contacts(a).size(), 4000u);
  expect_identical(a.state(), b.state());
}

TEST(Determinism, ThreeThreadsOnTwoCoresStayBitwiseIdentical) {
  // Three threads split the 6 scatter blocks by pair count; the fused sphere stage
  // completes the blocks that an earlier thread's pairs reach only after that thread's
  // flag, and that thread may not even be running (2 cores).
  Simulation a = build_simulation(dropped_lattice(1));
  Simulation b = build_simulation(dropped_lattice(3));
  const PairStore& ps = b.state().pairs;
  const auto [first, last] = thread_blocks(ps.i_begin.data(), b.state().p.size(), ps.block_min_i.size(), 1, 3, 0);
  bool reached = false;
  for (std::size_t blk = first; blk < last; ++blk) reached = reached || ps.block_min_i[blk] < first * kScatterBlock;
  EXPECT_TRUE(reached) << "thread 1 must own a block that thread 0's pairs reach";
  steps(a, 250);
  steps(b, 250);
  expect_identical(a.state(), b.state());
}

TEST(ContactHistory, SurvivesNeighbourRebuilds) {
  // Forcing a rebuild before every step must not change anything: the merge carries
  // every spring over, and sums run in the same order.
  SceneDef d = settling_bed(100, 21, 0.0, false);
  d.neighbors.sort_every_rebuilds = 0;
  Simulation a = build_simulation(d);
  Simulation b = build_simulation(d);
  bool any_spring = false;
  for (int k = 0; k < 2 * kSteps; ++k) {
    step(a);
    b.state().neighbors.rebuild_requested = true;
    step(b);
    const auto& pa = a.state().pairs;
    for (std::size_t q = 0; q < pa.size(); ++q) any_spring = any_spring || pa.xix[q] != 0.0;
  }
  EXPECT_TRUE(any_spring);
  EXPECT_TRUE(same(a.state().p.x, b.state().p.x) && same(a.state().p.vz, b.state().p.vz));
  EXPECT_TRUE(same(a.state().p.wx, b.state().p.wx));
}

}  // namespace
}  // namespace voidspan::dem
