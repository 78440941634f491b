// Output writers on a hand-made DesignResult: units in keys, infinity as null + note,
// CSV header, sweep specification parsing.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "design_config.h"
#include "design_output.h"
#include "profile_writer.h"
#include "sweep.h"

namespace voidspan::cli {
namespace {

namespace an = voidspan::analytical;

an::DesignResult sample() {
  an::DesignResult r;
  r.q_Pa = 6741.9;
  r.sag_m = 0.2095;
  r.T_max_N_per_m = 17443.7;
  r.edge_angle_rad = 0.5;
  r.root_iterations = 7;
  r.left.regime = an::Regime::elasto_plastic;
  r.left.length_m = 3.0;
  r.left.pullout_safety_factor = 1.84;
  r.right.regime = an::Regime::elastic;
  r.right.pullout_safety_factor = std::numeric_limits<double>::infinity();
  r.right.capacity_N_per_m = std::numeric_limits<double>::infinity();
  r.profile.x_m = {-1.0, 0.0};
  r.profile.strain = {0.01, 0.02};
  r.profile.tension_N_per_m = {11000.0, 22000.0};
  r.profile.horizontal_displacement_m = {0.001, 0.0};
  r.profile.sag_m = {0.0, 0.2};
  return r;
}

TEST(DesignOutput, EngineeringUnitsInKeys) {
  const Json j = design_result_json(sample());
  EXPECT_DOUBLE_EQ(j["q_kPa"].get<double>(), 6.7419);
  EXPECT_DOUBLE_EQ(j["T_max_kN_per_m"].get<double>(), 17.4437);
  EXPECT_NEAR(j["edge_angle_deg"].get<double>(), 28.64788975654116, 1e-12);
  EXPECT_TRUE(j["root_iterations"].is_number_integer());
  EXPECT_EQ(j["left"]["regime"], "elasto-plastic");
  EXPECT_EQ(j["status"], "ok");
}

TEST(DesignOutput, InfinityBecomesNullWithANote) {
  const Json j = design_result_json(sample());
  EXPECT_TRUE(j["right"]["pullout_safety_factor"].is_null());
  EXPECT_EQ(j["right"]["pullout_safety_factor_note"], "infinite");
  EXPECT_TRUE(j["right"]["length_m"].is_null()) << "infinite anchorage";
  EXPECT_EQ(j.dump().find("inf,"), std::string::npos);
}

TEST(DesignOutput, MethodsWithoutAnchorageReportNotApplicable) {
  an::DesignResult r = sample();
  r.left.regime = an::Regime::none;
  const Json j = design_result_json(r);
  EXPECT_TRUE(j["left"]["pullout_safety_factor"].is_null());
  EXPECT_EQ(j["left"]["pullout_safety_factor_note"], "not applicable");
}

TEST(DesignOutput, ProfileCsvHasUnitsInTheHeader) {
  const std::string csv = profile_csv(sample().profile);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "x_m,strain,tension_kN_per_m,horizontal_displacement_m,sag_m");
  EXPECT_NE(csv.find("\n-1,0.01,11,0.001,0\n"), std::string::npos) << csv;
}

TEST(SweepSpec, EvenlySpacedWithExactEnds) {
  const SweepAxis a = parse_sweep_axis("cavity.width_m=1:2:3");
  EXPECT_EQ(a.param, "cavity.width_m");
  EXPECT_EQ(a.pointer, "/cavity/width_m");
  ASSERT_EQ(a.values.size(), 3u);
  EXPECT_EQ(a.values[0], 1.0);
  EXPECT_EQ(a.values[1], 1.5);
  EXPECT_EQ(a.values[2], 2.0);
  EXPECT_EQ(parse_sweep_axis("fill.height_m=0.5:0.5:1").values.size(), 1u);
}

TEST(SweepSpec, MalformedSpecsAreInputErrors) {
  for (const char* bad : {"cavity.width_m", "=1:2:3", "cavity.width_m=1:2", "cavity.width_m=a:2:3",
                          "cavity.width_m=1:2:0", "cavity.width_m=1:2:2.5", "cavity.width_m=1:inf:3"}) {
    EXPECT_THROW(parse_sweep_axis(bad), InputError) << bad;
  }
}

TEST(SweepSpec, ChartKeysAreOutputColumns) {
  EXPECT_NO_THROW(check_chart_keys(default_chart_keys()));
  EXPECT_NO_THROW(check_chart_keys({"left_pullout_safety_factor", "min_check_margin"}));
  try {
    check_chart_keys({"sag"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean sag_m"), std::string::npos) << e.what();
  }
}


TEST(Sweep, GridPointsGoThroughTheSingleDesignPath) {
  const Json base = load_json_file(std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/paper_sinkhole_design.json");
  const DesignConfig cfg = read_design_config(base, "paper");
  const an::DesignResult single = an::run_design(cfg.runs[0]);
  const SweepResult s = run_sweep(cfg.resolved, {parse_sweep_axis("cavity.width_m=1:2:3"),
                                                 parse_sweep_axis("fill.height_m=0.5:0.5:1")});
  ASSERT_EQ(s.rows.size(), 3u);
  const auto& cols = sweep_numeric_columns();
  const auto sag = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "sag_m") - cols.begin());
  EXPECT_EQ(s.rows[2].values[sag], single.sag_m) << "same inputs, same code path, same bits";
  EXPECT_LT(s.rows[0].values[sag], s.rows[2].values[sag]);
}

TEST(Sweep, UnknownParameterSuggestsTheField) {
  const Json base = load_json_file(std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/paper_sinkhole_design.json");
  const Json resolved = read_design_config(base, "paper").resolved;
  try {
    run_sweep(resolved, {parse_sweep_axis("sheet.stifness_kN_per_m=100:200:2")});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean sheet.stiffness_kN_per_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run_sweep(resolved, {parse_sweep_axis("cavity=1:2:2")}), InputError) << "not a number field";
}

}  // namespace
}  // namespace voidspan::cli
