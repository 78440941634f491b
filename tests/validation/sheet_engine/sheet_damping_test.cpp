// The sheet nodes' own local damping (`damping.sheet_local_alpha`, per scene or per
// stage): it acts on the nodes only, the coupled ledger still closes, and a stage that
// raises it above what the step in use allows is refused naming the field.
#include <cmath>

#include "thrown_error.h"
#include "validation/sheet_engine/strip_sheet.h"

namespace voidspan::test {
namespace {

TEST(SheetDamping, ActsOnTheSheetNodesOnly) {
  // 3000 steps of the gap example: the spheres still fall freely (the first landings
  // come at ~9000), the slack sheet sags under its own weight.
  // The sheet sets this example's step and its damping shrinks its limit: both runs
  // take the same given step, below either.
  Json j = gap_scene(1.0);
  j["run"] = {{"steps", 3000}};
  j["time_step"] = {{"dt_s", 0.8 * dem::time_step_s(build(j))}};
  dem::Simulation plain = build(j);
  j["damping"]["sheet_local_alpha"] = 0.8;
  dem::Simulation damped = build(j);
  const dem::RunDef run = read_scene(j).def.run;
  dem::run(plain, run);
  dem::run(damped, run);
  const dem::SimulationState &a = plain.state(), &b = damped.state();
  ASSERT_EQ(a.p.size(), b.p.size());
  for (std::size_t i = 0; i < a.p.size(); ++i) ASSERT_EQ(a.p.vz[i], b.p.vz[i]) << "sphere " << i;
  const dem::EnergyLedger ea = dem::energies(plain), eb = dem::energies(damped);
  EXPECT_EQ(ea.sheet_contact_elastic, 0.0);  // no contact yet: the sheets differ by their damping alone
  // A node falling freely accelerates at g (1 - alpha) under local damping: the damped
  // sheet sags less and moves slower (all-free nodes would give K in the ratio
  // ((1 - 0.8) / (1 - 0.3))^2 = 0.08; supports and tension keep it from that).
  EXPECT_GT(dem::lowest_sheet_node_z(damped), dem::lowest_sheet_node_z(plain));
  EXPECT_LT(eb.sheet_kinetic, 0.5 * ea.sheet_kinetic) << ea.sheet_kinetic << " J undamped";
}

TEST(SheetDamping, TheCoupledLedgerStillCloses) {
  // As SheetEngine.CoupledEnergyBalanceCloses (1 %), the nodes damped at 0.8.
  Json j = gap_scene(0.3);
  j["damping"]["sheet_local_alpha"] = 0.8;
  dem::Simulation sim = build(j);
  const dem::RunSummary r = dem::run(sim, read_scene(j).def.run);
  EXPECT_GT(r.energies.sheet_elastic, 0.0);
  EXPECT_GT(dem::sheets(sim).contacts, 50u);
  EXPECT_LT(r.energies.relative_residual(), 0.01);
}

/// The strip of sheet_alone_test, no damping, at `dt_s`, then a stage at `sheet_alpha`.
Json strip_stages(double dt_s, double sheet_alpha) {
  Json j = sheet_scene(strip_sheet(), {{"dt_s", dt_s}}, 0.0, 10);
  j.erase("run");
  j["stages"] = Json::array({{{"name", "loose"}, {"run", {{"steps", 10}}}},
                             {{"name", "damped"}, {"damping", {{"sheet_local_alpha", sheet_alpha}}}, {"run", {{"steps", 10}}}}});
  return j;
}

TEST(SheetDamping, AStageRaisingItAboveTheStepInUseIsRefusedWhenTheSceneIsBuilt) {
  // The undamped limit L; at dt = 0.8 L a damping of 0.9 lowers it to L / sqrt(1.9) = 0.73 L.
  dem::Simulation probe = build(strip_stages(1e-9, 0.0));
  const double limit = dem::sheets(probe).sheet_dt_limit_s;
  ASSERT_GT(limit, 0.0);
  const std::string msg = thrown_message<cli::InputError>([&] { (void)build(strip_stages(0.8 * limit, 0.9)); });
  EXPECT_TRUE(contains_all(msg, {"/stages/1/damping/sheet_local_alpha", "0.9", "stable limit"})) << msg;
  // 1 / sqrt(1.3) = 0.88 L: still above 0.8 L, and the stages run.
  const Json j = strip_stages(0.8 * limit, 0.3);
  dem::Simulation sim = build(j);
  struct Quiet final : dem::Observer {} quiet;
  EXPECT_EQ(dem::run_stages(sim, read_scene(j).def, quiet).size(), 2u);
}

}  // namespace
}  // namespace voidspan::test
