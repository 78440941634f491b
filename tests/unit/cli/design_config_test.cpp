// The design config reader: unit conversion at the boundary, defaults, and that every
// error is collected with its JSON pointer, value, unit and rule.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "design_config.h"

namespace voidspan::cli {
namespace {

namespace an = voidspan::analytical;

// Conversions are exact products by 1e3 or pi/180; only the last bit may differ.
constexpr double kExact = 1e-15;

Json paper() {
  return load_json_file(std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/paper_sinkhole_design.json");
}

/// The message of the InputError thrown for `doc` (empty when it is accepted).
std::string errors_of(const Json& doc) {
  try {
    read_design_config(doc, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(DesignConfig, PaperCaseConvertsToSI) {
  const DesignConfig cfg = read_design_config(paper(), "paper");
  ASSERT_EQ(cfg.runs.size(), 1u);
  const an::DesignInput& in = cfg.runs[0];
  EXPECT_EQ(in.method, an::Method::briancon_villard);
  EXPECT_EQ(in.cavity.shape, an::CavityShape::strip);
  EXPECT_DOUBLE_EQ(in.cavity.width_m, 2.0);
  EXPECT_NEAR(in.fill.unit_weight_N_per_m3, 17e3, 17e3 * kExact);
  EXPECT_NEAR(in.fill.friction_angle_rad, 44.0 * std::numbers::pi / 180.0, kExact);
  EXPECT_NEAR(in.sheet.stiffness_N_per_m, 1.1e6, 1.1e6 * kExact);
  ASSERT_TRUE(in.sheet.tensile_strength_N_per_m.has_value());
  EXPECT_NEAR(*in.sheet.tensile_strength_N_per_m, 125e3, 125e3 * kExact);
  EXPECT_NEAR(in.interfaces.lower_friction_angle_rad, 25.0 * std::numbers::pi / 180.0, kExact);
  ASSERT_TRUE(in.anchorage.left_length_m.has_value());
  EXPECT_DOUBLE_EQ(*in.anchorage.left_length_m, 3.0);
  EXPECT_FALSE(in.anchorage.right_length_m.has_value()) << "null means an infinite anchorage";
}

TEST(DesignConfig, OptionalSectionsTakeTheirDefaults) {
  Json doc = paper();
  doc.erase("arching");
  doc.erase("options");
  doc["fill"].erase("cohesion_kPa");
  doc["sheet"].erase("strain_at_break");
  const DesignConfig cfg = read_design_config(doc, "t");
  const an::DesignInput& in = cfg.runs[0];
  const an::DesignInput defaults;
  EXPECT_EQ(in.arching.model, defaults.arching.model);
  EXPECT_EQ(in.arching.k_rule, an::KRule::one);
  EXPECT_EQ(in.options.edge_friction, an::EdgeFriction::lower);
  EXPECT_EQ(in.options.quadrature_points, defaults.options.quadrature_points);
  EXPECT_EQ(in.fill.cohesion_Pa, 0.0);
  EXPECT_FALSE(in.sheet.strain_at_break.has_value());
  // The resolved config states every value used, the defaults included.
  EXPECT_EQ(cfg.resolved["arching"]["K"], "one");
  EXPECT_EQ(cfg.resolved["options"]["settlement_rule"], "plane_parabolic");
  EXPECT_EQ(cfg.resolved["checks"]["load_factor_fill"], 1.0);
  EXPECT_TRUE(cfg.resolved["checks"]["strain_limit"].is_null());
  EXPECT_TRUE(cfg.resolved.contains("voidspan_version"));
}

TEST(DesignConfig, ResolvedConfigReadsBackToItself) {
  const DesignConfig first = read_design_config(paper(), "paper");
  const DesignConfig second = read_design_config(first.resolved, "resolved");
  EXPECT_EQ(first.resolved, second.resolved);
}

TEST(DesignConfig, NumbersForKAndEdgeFriction) {
  Json doc = paper();
  doc["arching"]["K"] = 0.5;
  doc["options"]["edge_friction"] = 0.3;
  const an::DesignInput in = read_design_config(doc, "t").runs[0];
  EXPECT_EQ(in.arching.k_rule, an::KRule::value);
  EXPECT_EQ(in.arching.k_value, 0.5);
  EXPECT_EQ(in.options.edge_friction, an::EdgeFriction::value);
  EXPECT_EQ(in.options.edge_friction_value, 0.3);
}

TEST(DesignConfig, ChecksKeysMapToChecksDef) {
  Json doc = paper();
  doc["checks"] = {{"strength_scheme", "ebgeo"}, {"ebgeo_a1_creep", 1.5}, {"ebgeo_a5_dynamic", 1.2},
                   {"material_factor", 1.1}, {"draw_angle_deg", 45.0}, {"strain_limit", 0.05},
                   {"allowed_settlement_m", 0.1}};
  const an::ChecksDef c = read_design_config(doc, "t").runs[0].checks;
  EXPECT_EQ(c.strength_scheme, an::StrengthScheme::ebgeo);
  EXPECT_EQ(c.a1, 1.5);
  EXPECT_EQ(c.a5, 1.2);
  EXPECT_EQ(c.material_factor, 1.1);
  EXPECT_NEAR(c.draw_angle_rad, std::numbers::pi / 4, kExact);
  EXPECT_EQ(c.strain_limit, 0.05);
  EXPECT_EQ(c.allowed_settlement_m, 0.1);
}

TEST(DesignConfig, MethodAllRunsEveryApplicableMethod) {
  Json doc = paper();
  doc["method"] = "all";
  DesignConfig cfg = read_design_config(doc, "t");
  EXPECT_EQ(cfg.runs.size(), 4u);
  ASSERT_EQ(cfg.skipped.size(), 1u) << "rafael_inverse needs an allowed settlement";
  doc["checks"] = {{"allowed_settlement_m", 0.05}};
  cfg = read_design_config(doc, "t");
  ASSERT_EQ(cfg.runs.size(), 5u);
  EXPECT_EQ(cfg.runs.back().method, an::Method::rafael_inverse);
  EXPECT_TRUE(cfg.skipped.empty());
}

TEST(DesignConfig, EveryErrorIsReportedTogether) {
  Json doc = paper();
  doc["fill"]["friction_angle_deg"] = 95;
  doc["sheet"]["stiffness_kN_per_m"] = -1;
  doc["cavity"]["width_m"] = "2";
  doc["fill"]["heigth_m"] = 0.5;
  doc["interfaces"].erase("upper_friction_angle_deg");
  const std::string e = errors_of(doc);
  EXPECT_NE(e.find("5 errors"), std::string::npos) << e;
  EXPECT_NE(e.find("/fill/friction_angle_deg: must be in (0, 90) deg, got 95"), std::string::npos) << e;
  EXPECT_NE(e.find("/sheet/stiffness_kN_per_m: must be in (0, 1e+07] kN/m, got -1"), std::string::npos) << e;
  EXPECT_NE(e.find("/cavity/width_m: must be a number in m, got a string \"2\""), std::string::npos) << e;
  EXPECT_NE(e.find("/fill/heigth_m: unknown key (did you mean \"height_m\"?)"), std::string::npos) << e;
  EXPECT_NE(e.find("/interfaces/upper_friction_angle_deg: is required"), std::string::npos) << e;
}

TEST(DesignConfig, InfiniteAnchorageMustBeSaidExplicitly) {
  Json doc = paper();
  doc["anchorage"].erase("right_length_m");
  EXPECT_NE(errors_of(doc).find("/anchorage/right_length_m: is required"), std::string::npos);
}

TEST(DesignConfig, CrossFieldRafaelNeedsAllowedSettlement) {
  Json doc = paper();
  doc["method"] = "rafael_inverse";
  EXPECT_NE(errors_of(doc).find("/checks/allowed_settlement_m: is required when /method is \"rafael_inverse\""),
            std::string::npos);
}

TEST(DesignConfig, OtherKindsGetOneClearMessage) {
  const std::string e = errors_of(Json{{"kind", "scene"}});
  EXPECT_NE(e.find("/kind: must be \"design\""), std::string::npos) << e;
  EXPECT_EQ(e.find("/cavity"), std::string::npos) << "no flood of missing-key errors: " << e;
}

TEST(DesignConfig, ParseErrorsNameTheField) {
  try {
    parse_json_text("{\"fill\": {\"height_m\": 1e999}}", "t.json");
    FAIL() << "accepted an infinite number";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/fill/height_m: number 1e999 is out of range"), std::string::npos)
        << e.what();
  }
  try {
    parse_json_text("{\"fill\": {\"height_m\": NaN}}", "t.json");
    FAIL() << "accepted NaN";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(in /fill/height_m)"), std::string::npos) << e.what();
  }
}


TEST(DesignConfig, SuspiciousCombinationsWarnButPass) {
  Json doc = paper();
  EXPECT_TRUE(read_design_config(doc, "t").warnings.empty());
  doc["cavity"]["shape"] = "circular";
  doc["checks"] = {{"strength_scheme", "ebgeo"}, {"rf_creep", 1.5}};
  const auto w = read_design_config(doc, "t").warnings;
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("/options/settlement_rule"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("rf_* factors are ignored"), std::string::npos) << w[1];
}

}  // namespace
}  // namespace voidspan::cli
