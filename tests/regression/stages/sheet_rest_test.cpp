// The rest criterion on the sheet's sag (RestDef::max_sheet_sag_rate_m_per_s): the
// lowest node's height change per second between checks. On the bundled sheet-over-gap
// example (300 spheres dropped on a clamped strip): the criterion stops the run once
// the sag has settled, and the sag then stays within what the rate promises; a limit
// that cannot be met fails the stage with the rate reached in its message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dem_fem/scene/simulation.h"
#include "scene_config.h"
#include "thrown_error.h"

namespace voidspan::dem {
namespace {

using cli::Json;

const std::string kExample = std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/sheet_over_gap_scene.json";

/// The sag rate alone stopped the full example at a pause of a settling still under way
/// (0.377 s at 0.9 mm/s, then the sag grew 2.7 mm in 0.2 s); with the particles' force
/// balance, as compare's collapse has it, the stop is at rest (1.06 s here).
SceneDef staged(double sag_rate, double max_time_s) {
  Json j = cli::load_json_file(kExample);
  j.erase("run");
  j.erase("output");
  j["sources"][0]["count"] = 100;  // a third of the example's spheres: settles sooner
  j["stages"] = Json::array({Json{{"name", "settle"},
                                  {"run", {{"rest", {{"unbalanced_force_ratio", 0.01}, {"max_sheet_sag_rate_m_per_s", sag_rate}, {"check_every_steps", 200}, {"hold_checks", 3}}},
                                           {"max_time_s", max_time_s}}}}});
  return cli::read_scene_config(j, kExample).def;
}

TEST(SheetRest, SagRateStopsWhenTheSagHasSettledAndItStaysThere) {
  const double limit = 1e-3;  // m/s
  const SceneDef d = staged(limit, 2.0);
  Simulation sim = build_simulation(d);
  const double z0 = lowest_sheet_node_z(sim);
  Observer none;
  const std::vector<StageSummary> sums = run_stages(sim, d, none);
  ASSERT_EQ(sums.size(), 1u);
  EXPECT_EQ(sums[0].reason, StopReason::rest);
  EXPECT_LT(sums[0].sheet_sag_rate_m_per_s, limit);
  const double z_stop = lowest_sheet_node_z(sim);
  EXPECT_LT(z_stop, z0 - 0.005) << "the spheres' weight has deflected the strip";  // not stopped before the drop
  // At least three checks of 200 steps held: the run went on past the first impacts.
  EXPECT_GE(sums[0].steps, 600);
  // Settled: 0.1 s more moves the sag by less than the limit's rate would in that time.
  RunDef more;
  more.time_s = 0.1;
  run(sim, more);
  EXPECT_LT(std::abs(lowest_sheet_node_z(sim) - z_stop), limit * 0.1);  // measured 1e-5 m
}

TEST(SheetRest, AnUnreachableSagRateFailsNamingTheRateReached) {
  const SceneDef d = staged(1e-12, 0.05);
  Simulation sim = build_simulation(d);
  const std::string msg = test::thrown_message<StageFailure>([&] {
    Observer none;
    run_stages(sim, d, none);
  });
  EXPECT_NE(msg.find("within max_time_s = 0.05 s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sheet sag rate "), std::string::npos) << msg;
  EXPECT_NE(msg.find("(limit 1e-12)"), std::string::npos) << msg;
}

}  // namespace
}  // namespace voidspan::dem
