// Staged runs (scene key "stages", run_stages): a restart at the second stage from the
// first stage's checkpoint is bitwise the straight run, on 1 and 2 threads (and those
// two agree); a prepared embankment is reusable with other parameters (the trapdoor
// region, the fibre stiffness, the interface friction), not with another mesh or
// another particle set. On the bundled example, shortened to 600 + 500 steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "dem_fem/core/simulation_state.h"
#include "dem_fem/scene/simulation.h"
#include "scene_config.h"
#include "thrown_error.h"

namespace voidspan::dem {
namespace {

namespace fs = std::filesystem;
using cli::Json;
using voidspan::test::contains_all;
using voidspan::test::thrown_message;

const std::string kExample = std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/trapdoor_small_scene.json";

Json shortened() {
  Json j = cli::load_json_file(kExample);
  j["stages"][0]["run"] = Json{{"steps", 600}};
  j["stages"][1]["run"] = Json{{"steps", 500}};
  j.erase("output");
  return j;
}

SceneDef scene_of(const Json& j, int threads) {
  SceneDef d = cli::read_scene_config(j, kExample).def;
  d.threads = threads;
  return d;
}

/// Writes <dir>/stage_<name>.checkpoint at the end of each stage (as simulate does).
struct StageCheckpoints : Observer {
  fs::path dir;
  void on_stage_end(const Simulation& s, const StageSummary& sum) override {
    write_checkpoint(s, (dir / ("stage_" + sum.name + ".checkpoint")).string());
  }
};

/// The stages of `d` run on `sim`, their checkpoints written to `dir` (created).
std::vector<StageSummary> run_stages_into(Simulation& sim, const SceneDef& d, const fs::path& dir) {
  fs::create_directories(dir);
  StageCheckpoints obs;
  obs.dir = dir;
  return run_stages(sim, d, obs);
}

/// Positions by particle id, then the sheet nodes.
std::vector<double> final_state(const Simulation& sim) {
  const ParticleView p = particles(sim);
  std::vector<std::size_t> by_id(p.size());
  std::iota(by_id.begin(), by_id.end(), 0);
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::vector<double> out;
  for (std::size_t i : by_id) out.insert(out.end(), {static_cast<double>(p.id[i]), p.x[i], p.y[i], p.z[i]});
  for (const Vec3d& n : sheets(sim).position) out.insert(out.end(), n.begin(), n.end());
  return out;
}

struct Runs {
  std::vector<double> straight, restarted;
  double inner_skin_straight = 0, inner_skin_restarted = 0;  ///< of the active pair sublist
  std::int64_t epochs_straight = 0, epochs_restarted = 0;    ///< its epochs at the end
  std::vector<StageSummary> stages;
  fs::path dir;
};

Runs straight_and_restarted(int threads) {
  Runs r;
  r.dir = fs::temp_directory_path() / ("voidspan_staged_restart_" + std::to_string(threads));
  const Json j = shortened();
  Simulation sim = build_simulation(scene_of(j, threads));
  r.stages = run_stages_into(sim, scene_of(j, threads), r.dir);
  r.straight = final_state(sim);
  r.inner_skin_straight = sim.state().neighbors.inner_skin;
  r.epochs_straight = sim.state().neighbors.epochs;
  SceneDef again = scene_of(j, threads);
  again.restart_from = (r.dir / "stage_fill.checkpoint").string();
  again.start_stage = "trapdoor";
  Simulation resumed = build_simulation(again);
  const auto rest = run_stages_into(resumed, again, r.dir / "resumed");
  EXPECT_EQ(rest.size(), 1u);
  r.restarted = final_state(resumed);
  r.inner_skin_restarted = resumed.state().neighbors.inner_skin;
  r.epochs_restarted = resumed.state().neighbors.epochs;
  return r;
}

TEST(StagedRun, ARestartAtTheSecondStageIsBitwiseTheStraightRun) {
  const Runs one = straight_and_restarted(1), two = straight_and_restarted(2);
  ASSERT_EQ(one.stages.size(), 2u);
  EXPECT_EQ(one.stages[0].removed_particles, 0);
  EXPECT_EQ(one.stages[1].removed_particles, 36) << "the subsoil spheres under the 0.12 m strip: 6 x 6";
  EXPECT_EQ(one.straight, one.restarted);
  EXPECT_EQ(two.straight, two.restarted);
  EXPECT_EQ(one.straight, two.straight) << "1 and 2 threads";
  // The restart keeps the active pair sublist: its epochs bound the Verlet rebuilds, so
  // without it a longer run rebuilds at other steps (the prepared compare rerun was
  // 5e-6 to 2e-4 off the straight run, docs/compare.md).
  EXPECT_GT(one.inner_skin_straight, 0.0);
  EXPECT_EQ(one.inner_skin_restarted, one.inner_skin_straight);
  EXPECT_EQ(one.epochs_restarted, one.epochs_straight);
}

TEST(StagedRun, APreparedEmbankmentTakesOtherParametersButNotAnotherMeshOrParticleSet) {
  const Runs base = straight_and_restarted(1);
  const std::string checkpoint = (base.dir / "stage_fill.checkpoint").string();
  auto restart = [&](Json j) {
    SceneDef d = scene_of(j, 1);
    d.restart_from = checkpoint;
    d.start_stage = "trapdoor";
    return d;
  };
  Json other = shortened();
  other["stages"][1]["actions"][0]["region"] =
      Json{{"kind", "vertical_cylinder"}, {"centre_m", {0.2, 0.06}}, {"radius_m", 0.05}};
  other["sheets"][0]["fibres"][0]["stiffness_N_per_m"] = 40000.0;
  other["sheets"][0]["interface"]["upper_friction_angle_deg"] = 20.0;
  const SceneDef d = restart(other);
  Simulation sim = build_simulation(d);
  const auto stages = run_stages_into(sim, d, base.dir / "other");
  ASSERT_EQ(stages.size(), 1u);
  EXPECT_GT(stages[0].removed_particles, 0);
  EXPECT_NE(stages[0].removed_particles, base.stages[1].removed_particles) << "the cylinder is another trapdoor";
  EXPECT_NE(final_state(sim), base.straight);

  Json moved = shortened();
  moved["sheets"][0]["mesh"]["origin_m"] = {0.0, 0.0, 0.023};  // same node and element counts
  auto refusal = [&](const Json& j) { return thrown_message<SceneError>([&] { build_simulation(restart(j)); }); };
  EXPECT_TRUE(contains_all(refusal(moved), {"sheet mesh"})) << "a checkpoint of another mesh";
  Json fewer = shortened();
  fewer["sources"][1]["count"] = 200;
  EXPECT_TRUE(contains_all(refusal(fewer), {"another particle set"})) << "a checkpoint of another particle set";
}

TEST(StagedRun, ALoweringSupportRestartedMidwayIsBitwiseTheStraightRun) {
  // The trapdoor lowered at 5 cm/s over two stages: the motion the first one starts goes
  // on in the second (its speed and floor are checkpoint state, not a parameter).
  Json j = shortened();
  Json lower = j["stages"][1];
  lower["name"] = "lower_a";
  lower["actions"][0] = {{"kind", "lower_support"}, {"material", "subsoil"}, {"region", lower["actions"][0]["region"]},
                         {"speed_m_per_s", 0.05}, {"depth_m", 0.01}};
  lower["run"] = Json{{"steps", 300}};
  const Json then = {{"name", "lower_b"}, {"run", {{"steps", 300}}}};
  j["stages"] = Json::array({j["stages"][0], lower, then});
  const fs::path dir = fs::temp_directory_path() / "voidspan_staged_lowering";
  Simulation sim = build_simulation(scene_of(j, 1));
  const double z0 = sim.state().support.z0[0];
  run_stages_into(sim, scene_of(j, 1), dir);
  const std::vector<double> straight = final_state(sim);
  double lowest = 0;
  for (double z : sim.state().support.z0) lowest = std::min(lowest, z - z0);
  EXPECT_LT(lowest, -1e-5) << "some support moved down";
  EXPECT_GT(lowest, -0.01) << "and has not arrived";
  SceneDef again = scene_of(j, 1);
  again.restart_from = (dir / "stage_lower_a.checkpoint").string();
  again.start_stage = "lower_b";
  Simulation resumed = build_simulation(again);
  run_stages_into(resumed, again, dir / "resumed");
  EXPECT_EQ(final_state(resumed), straight);
}

}  // namespace
}  // namespace voidspan::dem
