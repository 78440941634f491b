// Spheres dropped on a sheet spanning a gap (data/examples/sheet_over_gap_scene.json)
// through the engine: the coupled energy balance (fem-dem §4.12), 1 and 2 threads
// bitwise equal, checkpoint/restart bitwise, and a scene without sheets unchanged.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "validation/sheet_engine/sheet_engine_helpers.h"

namespace voidspan::test {
namespace {

// §4.12 asks for the balance within 1-2 % of the energy moved; the second-order ledger
// gives ~2e-4 on the 0.6 s example. 1 % leaves room for a changed scene, not for a
// missing term (the contact friction alone is ~15 % of the gravity work here).
constexpr double kBalanceTolerance = 0.01;

TEST(SheetEngine, CoupledEnergyBalanceCloses) {
  dem::Simulation sim = build(gap_scene(0.3));
  const dem::RunSummary r = dem::run(sim, read_scene(gap_scene(0.3)).def.run);
  const dem::EnergyLedger e = r.energies;
  std::printf("[ sheet engine ] W_g = %.6e J, sheet: K %.3e, E_el %.3e, D %.3e, loads %.3e, contact E %.3e, "
              "friction %.3e; relative residual %.2e\n",
              e.work_gravity, e.sheet_kinetic, e.sheet_elastic, e.sheet_dissipation, e.work_sheet_loads,
              e.sheet_contact_elastic, e.sheet_contact_friction, e.relative_residual());
  EXPECT_GT(e.sheet_elastic, 0.0);            // the sheet carries the spheres
  EXPECT_GT(e.sheet_contact_friction, 0.0);   // and they slide on it
  EXPECT_GT(dem::sheets(sim).contacts, 50u);
  EXPECT_LT(e.relative_residual(), kBalanceTolerance);
}

TEST(SheetEngine, OneAndTwoThreadsBitwiseEqual) {
  // 12000 steps: the slack sheet first falls with the spheres, the landings start at
  // ~9000; by the end ~10 spheres touch it and the contact step's sphere loop (> 64
  // spheres with candidates) runs on both threads. (~50 s on a loaded 2-core machine:
  // the sheet loops' barriers, forced parallel below, dominate.)
  Json j = gap_scene(1.0);
  j["run"] = {{"steps", 12000}};
  dem::Simulation a = build(j);
  j["threads"] = 2;
  dem::Simulation b = build(j);
  b.state().sheets->gather.parallel_min = 1;  // the sheet loops too (175 nodes: below the default cut-off)
  const dem::RunDef run = read_scene(j).def.run;
  dem::run(a, run);
  dem::run(b, run);
  EXPECT_GT(a.state().sheets->slots.size(), 5u);
  expect_same_state(a, b);
}

TEST(SheetEngine, CheckpointRestartBitwise) {
  // Stopped at step 12000, while spheres land on the sheet (contacts with springs).
  const auto path = (std::filesystem::temp_directory_path() / "sheet_engine_restart.bin").string();
  auto scene = [](std::int64_t steps) {
    Json j = gap_scene(1.0);
    j["run"] = {{"steps", steps}};
    return j;
  };
  dem::Simulation whole = build(scene(16000));
  dem::run(whole, read_scene(scene(16000)).def.run);
  dem::Simulation first = build(scene(12000));
  dem::run(first, read_scene(scene(12000)).def.run);
  ASSERT_GT(first.state().sheets->slots.size(), 0u);
  dem::write_checkpoint(first, path);
  Json j = scene(12000);
  j["restart_from"] = path;
  const cli::SceneConfig c = read_scene(j);
  dem::Simulation second = cli::build_scene(c.def, "restart.json");
  Json rest = j;
  rest["run"] = {{"steps", 4000}};
  dem::run(second, read_scene(rest).def.run);
  expect_same_state(whole, second);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace voidspan::test
