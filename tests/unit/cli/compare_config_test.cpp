// The compare config: the derived design input against the design example of the same
// case, the particle model of decision 1, the derived scene's geometry, and bad input
// naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "compare_config.h"
#include "design_config.h"

namespace voidspan::cli {
namespace {

Json example(const std::string& name) { return load_json_file(std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/" + name); }

/// The scene reader is run on the derived scene only where the engine has stages.
/// As if the config sat beside the examples: their relative paths (the paper calibration
/// summary) resolve.
CompareConfig derive(const Json& doc) {
  return read_compare_config(doc, std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/test.json", /*validate_scene=*/false);
}

std::string errors_of(const Json& doc) {
  try {
    derive(doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(CompareConfig, DesignInputIsThePaperDesignExampleWhereTheyDescribeTheSameCase) {
  Json doc = example("paper_sinkhole_compare.json");
  doc["subsoil"]["layout"] = "per_segment";  // the cavity's edges exact (the uniform lattice: below)
  const CompareConfig cfg = derive(doc);
  Json derived = read_design_config(cfg.design_doc, "derived").resolved;
  Json paper = read_design_config(example("paper_sinkhole_design.json"), "paper").resolved;
  // The paper's analytical case anchors 3 m on the left; the model has 2 m (free end).
  EXPECT_DOUBLE_EQ(derived["anchorage"]["left_length_m"].get<double>(), 2.0);
  EXPECT_TRUE(derived["anchorage"]["right_length_m"].is_null());  // the fixed end: infinite
  for (Json* j : {&derived, &paper}) {
    j->erase("title");
    (*j)["anchorage"].erase("left_length_m");
  }
  // gamma goes through rho_s = gamma / ((1 - n) g) and back: equal to round-off.
  EXPECT_NEAR(derived["fill"]["unit_weight_kN_per_m3"].get<double>(), 17.0, 1e-12);
  derived["fill"]["unit_weight_kN_per_m3"] = 17.0;
  EXPECT_EQ(derived.dump(2), paper.dump(2));
}

TEST(CompareConfig, ScaledClustersFillTheLayerAtThePorosity) {
  const CompareConfig cfg = derive(example("paper_sinkhole_compare.json"));
  const CompareCase& c = cfg.c;
  EXPECT_EQ(c.cluster_count, 10000);
  EXPECT_NEAR(c.diameter_max_m / c.diameter_min_m, 1.333, 1e-12);
  // N mean V = (1 - n) L W H, the union volume 2.25 pi R^3 (decision 2).
  const double solid = 10000 * mean_cluster_volume_m3(c.diameter_min_m, c.diameter_max_m);
  EXPECT_NEAR(solid, (1 - 0.342) * 10.0 * 0.5 * 0.5, 1e-12);
  EXPECT_GT(c.diameter_min_m, 0.048);  // decision 1: D about 0.05-0.067 m (0.0486-0.0648 here)
  EXPECT_LT(c.diameter_max_m, 0.068);
  EXPECT_NEAR(cluster_volume_m3(2.0), 2.25 * std::numbers::pi, 1e-12);
  // J of the design: the yarns only; the sheet along x: 25 + 1100 kN/m (decision 3).
  EXPECT_NEAR(c.design_stiffness_N_per_m, 1.1e6, 1e-6);
  EXPECT_NEAR(c.sheet_plane_strain_stiffness_N_per_m, 1.125e6, 1e-6);
  ASSERT_EQ(c.fibre_orientations_deg.size(), 9u);
  EXPECT_DOUBLE_EQ(c.fibre_orientations_deg[8], 0.0);
}

TEST(CompareConfig, GradationGivesTheCount) {
  Json doc = example("paper_sinkhole_compare.json");
  doc["numerical"]["particles"] = {{"diameter_min_m", 0.02}, {"diameter_max_m", 0.04}};
  const CompareCase c = derive(doc).c;
  const double expected = (1 - 0.342) * 2.5 / mean_cluster_volume_m3(0.02, 0.04);
  EXPECT_EQ(c.cluster_count, std::llround(expected));
  EXPECT_GT(c.cluster_count, 55000);  // physics.md decision 1: about 60,000
  EXPECT_FALSE(c.scaled_particles);
}

TEST(CompareConfig, PerSegmentSubsoilEndsOnTheCavityEdges) {
  Json doc = example("paper_sinkhole_compare.json");
  doc["subsoil"]["layout"] = "per_segment";
  const CompareConfig cfg = derive(doc);
  const Json& s = cfg.scene_doc;
  // Three lattices of 0.04 m spheres (left anchorage, cavity, right anchorage) and the fill.
  ASSERT_EQ(s["sources"].size(), 4u);
  EXPECT_EQ(s["sources"][3]["shape"], "cluster");
  const double edges[4] = {0.0, 2.0, 4.0, 10.0};
  const double gap = 0.05 * 0.04;
  for (int k = 0; k < 3; ++k) {
    const Json& sub = s["sources"][k];
    EXPECT_EQ(sub["mobility"], "vertical_only");
    EXPECT_DOUBLE_EQ(sub["elastic_support"]["modulus_Pa"].get<double>(), 2.5e8);
    const long long nx = sub["counts"][0].get<long long>();
    const double sp = sub["spacing_m"].get<double>(), x0 = sub["origin_m"][0].get<double>();
    EXPECT_GE(sp, 0.04);
    EXPECT_LT(sp, 0.04 * (1 + 1.0 / static_cast<double>(nx)));
    // The segment is filled: to the walls less the gap, to the cavity edges exactly.
    EXPECT_NEAR(x0 - 0.5 * sp, edges[k] + (k == 0 ? gap : 0.0), 1e-12) << k;
    EXPECT_NEAR(x0 + (static_cast<double>(nx) - 0.5) * sp, edges[k + 1] - (k == 2 ? gap : 0.0), 1e-12) << k;
    EXPECT_EQ(sub["counts"][1], 12);
    EXPECT_NEAR(sub["origin_m"][2].get<double>() + 0.02, -0.0025, 1e-8);  // tops on the sheet's lower face
  }
  EXPECT_EQ(s["sources"][1]["counts"][0], 50);  // the cavity: 2 m / 0.04 m
  // The removal box spans the cavity only.
  const Json& region = s["stages"][2]["actions"][0]["region"];
  EXPECT_DOUBLE_EQ(region["min_m"][0].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(region["max_m"][0].get<double>(), 4.0);
  EXPECT_EQ(s["stages"][2]["reference_positions"], true);
  EXPECT_EQ(s["sheets"][0]["supports"].size(), 2u);  // plane strain, right end fixed
  EXPECT_EQ(s["sheets"][0]["supports"][1]["edge"], "xmax");
  EXPECT_DOUBLE_EQ(s["sheets"][0]["fibres"][1]["strain_at_break"].get<double>(), 0.12);
}

TEST(CompareConfig, UniformSubsoilIsIndependentOfTheCavityWhoseEdgesGoToTheNearestCellBoundary) {
  const Json base = example("paper_sinkhole_compare.json");
  const CompareConfig cfg = derive(base);
  const CompareCase& c = cfg.c;
  const Json& s = cfg.scene_doc;
  ASSERT_EQ(s["sources"].size(), 2u);  // one lattice over the box, and the fill
  const Json& sub = s["sources"][0];
  const double D = 0.04, gap = 0.05 * D, sp = sub["spacing_m"].get<double>();
  const long long nx = sub["counts"][0].get<long long>();
  EXPECT_EQ(nx, 249);  // floor((10 - 2 gap) / D)
  EXPECT_NEAR(sp * static_cast<double>(nx), 10.0 - 2 * gap, 1e-12);  // the cells tile the box less the gaps
  EXPECT_NEAR(sub["origin_m"][0].get<double>(), gap + 0.5 * sp, 1e-12);
  EXPECT_DOUBLE_EQ(c.subsoil_spacing_m, sp);
  // Each edge on the cell boundary nearest to it: at most half a spacing off.
  for (const auto& [model, given] : {std::pair{c.cavity_left_m, 2.0}, std::pair{c.cavity_right_m(), 4.0}}) {
    EXPECT_LE(std::abs(model - given), 0.5 * sp + 1e-12) << given;
    const double cells = (model - gap) / sp;
    EXPECT_NEAR(cells, std::round(cells), 1e-9) << given;
  }
  EXPECT_NEAR(c.cavity_left_m, gap + 50 * sp, 1e-12);   // 2.0092 m: (2 - gap) / sp = 49.77
  EXPECT_NEAR(c.cavity_right_m(), gap + 100 * sp, 1e-12);  // 4.0165 m: 99.59
  EXPECT_DOUBLE_EQ(c.given_cavity_left_m, 2.0);
  EXPECT_DOUBLE_EQ(c.given_cavity_width_m, 2.0);
  // The collapse removes the spheres of those cells; the design computes that cavity.
  const Json& region = s["stages"][2]["actions"][0]["region"];
  EXPECT_DOUBLE_EQ(region["min_m"][0].get<double>(), c.cavity_left_m);
  EXPECT_DOUBLE_EQ(region["max_m"][0].get<double>(), c.cavity_right_m());
  EXPECT_DOUBLE_EQ(cfg.design_doc["cavity"]["width_m"].get<double>(), c.cavity_width_m);
  EXPECT_DOUBLE_EQ(cfg.design_doc["anchorage"]["left_length_m"].get<double>(), c.cavity_left_m);
  // Another cavity: the same particles, walls and mesh (what a prepared embankment holds).
  Json other = base;
  other["geometry"]["cavity"]["left_edge_m"] = 5.3;
  other["geometry"]["cavity"]["width_m"] = 1.5;
  const Json& t = derive(other).scene_doc;
  EXPECT_EQ(t["sources"], s["sources"]);
  EXPECT_EQ(t["walls"], s["walls"]);
  EXPECT_EQ(t["sheets"][0]["mesh"], s["sheets"][0]["mesh"]);
  EXPECT_NE(t["stages"][2]["actions"], s["stages"][2]["actions"]);
  // A cavity narrower than half a cell holds no sphere centre.
  other["geometry"]["cavity"]["width_m"] = 0.01;
  EXPECT_NE(errors_of(other).find("/geometry/cavity/width_m: the cavity [5.3, 5.31] m holds no centre of the subsoil lattice"),
            std::string::npos)
      << errors_of(other);
}

TEST(CompareConfig, BadInputNamesTheField) {
  const Json base = example("paper_sinkhole_compare.json");
  Json doc = base;
  doc["geometry"]["cavity"]["left_edge_m"] = 9.0;  // 9..11 m in a 10 m box
  EXPECT_NE(errors_of(doc).find("/geometry/cavity/left_edge_m: the cavity [9, 11] m must lie inside the box [0, 10] m"),
            std::string::npos)
      << errors_of(doc);
  doc = base;
  doc["geometry"]["sheet_start_m"] = 3.0;  // the sheet 3..13 m: outside the box, the cavity off the sheet
  doc["geometry"]["sheet_length_m"] = 7.0;
  EXPECT_NE(errors_of(doc).find("/geometry/cavity/left_edge_m: the cavity [2, 4] m must lie on the sheet [3, 10] m"),
            std::string::npos)
      << errors_of(doc);
  doc = base;
  doc["geometry"]["sheet_length_m"] = 1.5;
  EXPECT_NE(errors_of(doc).find("/geometry/sheet_length_m: the sheet (1.5 m) must be longer than the cavity (2 m)"),
            std::string::npos)
      << errors_of(doc);
  doc = base;
  doc["geometry"]["sheet_length_m"] = 12.0;
  EXPECT_NE(errors_of(doc).find("/geometry/sheet_length_m: the sheet [0, 12] m must lie inside the box [0, 10] m"),
            std::string::npos)
      << errors_of(doc);
  doc = base;
  doc["numerical"]["deposition"]["frictoin_coefficient"] = 0.1;
  EXPECT_NE(errors_of(doc).find("/numerical/deposition/frictoin_coefficient: unknown key (did you mean \"friction_coefficient\"?)"),
            std::string::npos)
      << errors_of(doc);
  doc = base;
  doc["fill"]["grain_density_kg_per_m3"] = 2650;  // with unit_weight_kN_per_m3 too
  EXPECT_NE(errors_of(doc).find("/fill: must give exactly one of unit_weight_kN_per_m3"), std::string::npos) << errors_of(doc);
  doc = base;
  doc["analytical"]["options"]["edge_friction"] = "lowr";  // the design reader's message, at the compare field
  EXPECT_NE(errors_of(doc).find("/analytical/options/edge_friction (design_input.json/options/edge_friction)"),
            std::string::npos)
      << errors_of(doc);
  doc = base;
  // Given values must say where they come from (the example reads a calibration file).
  doc["numerical"]["micro_parameters"] = {
      {"normal_stiffness_N_per_m", 1e6}, {"tangential_stiffness_N_per_m", 5e5}, {"friction_coefficient", 0.5}};
  EXPECT_NE(errors_of(doc).find("/numerical/micro_parameters/source: is required"), std::string::npos) << errors_of(doc);
}

/// A compare run's output directory as a prepared embankment: its resolved config and
/// derived scene, and a stand-in for its checkpoint (the reader checks only that it exists).
std::string prepared_dir(const Json& doc, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("voidspan_prepared_" + name);
  std::filesystem::create_directories(dir / "simulation");
  const CompareConfig cfg = derive(doc);
  std::ofstream(dir / "resolved_config.json") << cfg.resolved.dump(2);
  std::ofstream(dir / "scene.json") << cfg.scene_doc.dump(2);
  std::ofstream(dir / "simulation" / "stage_equilibrium.checkpoint") << "stand-in";
  return (dir / "simulation" / "stage_equilibrium.checkpoint").string();
}

TEST(CompareConfig, PreparedEmbankmentRestartsTheSceneAtTheCollapse) {
  Json doc = example("trapdoor_small_compare.json");
  EXPECT_FALSE(derive(doc).scene_doc.contains("restart_from"));
  doc["numerical"]["prepared_from"] = prepared_dir(doc, "same");
  const CompareConfig cfg = derive(doc);
  EXPECT_EQ(cfg.scene_doc["restart_from"], cfg.c.prepared_from);
  EXPECT_EQ(cfg.scene_doc["start_stage"], "collapse");
  doc["numerical"]["prepared_from"] = "no_such_prepared.checkpoint";
  EXPECT_NE(errors_of(doc).find("/numerical/prepared_from: file not found: \"no_such_prepared.checkpoint\""), std::string::npos)
      << errors_of(doc);
  // A file that is not in a compare run's output directory cannot be checked.
  doc["numerical"]["prepared_from"] = std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/trapdoor_small_compare.json";
  EXPECT_NE(errors_of(doc).find("/numerical/prepared_from: cannot check the prepared embankment"), std::string::npos)
      << errors_of(doc);
}

TEST(CompareConfig, PreparedEmbankmentServesOtherCavitiesAndSheetsButNotAnotherFillOrMesh) {
  const Json base = example("trapdoor_small_compare.json");
  Json doc = base;
  doc["numerical"]["prepared_from"] = prepared_dir(base, "uniform");
  // What may change: the cavity (position, width, shape), the sheet's stiffness and
  // interface, the micro-parameters, the anchorage, the collapse.
  doc["geometry"]["cavity"] = {{"shape", "circular"}, {"width_m", 0.08}, {"centre_m", {0.6, 0.05}}};
  doc["sheet"]["fibres"][1]["stiffness_kN_per_m"] = 200.0;
  doc["interfaces"]["upper_friction_angle_deg"] = 20.0;
  doc["numerical"]["micro_parameters"]["friction_coefficient"] = 0.6;
  doc["anchorage"]["right_end"] = "free";
  doc["numerical"]["collapse"]["local_alpha"] = 0.1;
  doc["numerical"]["collapse"]["sheet_local_alpha"] = 0.7;
  EXPECT_EQ(errors_of(doc), "");
  // What may not: each differing field is named with both values.
  doc = base;
  doc["numerical"]["prepared_from"] = prepared_dir(base, "uniform");
  doc["fill"]["porosity"] = 0.36;
  doc["numerical"]["sheet_element_size_m"] = 0.05;
  doc["subsoil"]["sphere_diameter_m"] = 0.04;
  doc["numerical"]["deposition"]["friction_coefficient"] = 0.2;
  const std::string e = errors_of(doc);
  for (const char* f : {"/fill/porosity: differs from the prepared embankment's (0.342 in ", "0.36 here)",
                        "/numerical/sheet_element_size_m: differs", "/subsoil: differs", "/numerical/deposition: differs"})
    EXPECT_NE(e.find(f), std::string::npos) << f << "\n" << e;
  // Per segment, the lattice follows the cavity: another cavity is another particle set.
  Json seg = base;
  seg["subsoil"]["layout"] = "per_segment";
  doc = seg;
  doc["numerical"]["prepared_from"] = prepared_dir(seg, "per_segment");
  EXPECT_EQ(errors_of(doc), "");
  doc["geometry"]["cavity"]["left_edge_m"] = 0.4;
  EXPECT_NE(errors_of(doc).find("/geometry/cavity: differs from the prepared embankment's"), std::string::npos)
      << errors_of(doc);
}

TEST(CompareConfig, PreparedEmbankmentOfAnEarlierVersionWithoutAnOptionalKeyStillServes) {
  // An earlier version's resolved config has no "sheet_local_alpha" in its preparation
  // stages; this one resolves the unset key to null, which counts as absent.
  const Json base = example("trapdoor_small_compare.json");
  Json doc = base;
  const std::string checkpoint = prepared_dir(base, "older");
  const auto resolved = std::filesystem::path(checkpoint).parent_path().parent_path() / "resolved_config.json";
  Json older = load_json_file(resolved.string());
  ASSERT_TRUE(older["numerical"]["deposition"].contains("sheet_local_alpha"));
  for (const char* stage : {"deposition", "equilibrium"}) older["numerical"][stage].erase("sheet_local_alpha");
  std::ofstream(resolved) << older.dump(2);
  doc["numerical"]["prepared_from"] = checkpoint;
  EXPECT_EQ(errors_of(doc), "");
  // Given a value now, the preparation differs.
  doc["numerical"]["deposition"]["sheet_local_alpha"] = 0.5;
  EXPECT_NE(errors_of(doc).find("/numerical/deposition: differs from the prepared embankment's"), std::string::npos)
      << errors_of(doc);
}

TEST(CompareConfig, TheSheetsOwnDampingOfOneStageDoesNotCarryIntoTheNext) {
  Json doc = example("trapdoor_small_compare.json");
  EXPECT_FALSE(derive(doc).scene_doc["stages"][2]["damping"].contains("sheet_local_alpha"));
  for (const char* st : {"deposition", "equilibrium"}) doc["numerical"][st]["sheet_local_alpha"] = 0.7;
  const Json stages = derive(doc).scene_doc["stages"];
  EXPECT_EQ(stages[0]["damping"]["sheet_local_alpha"], 0.7);
  EXPECT_EQ(stages[1]["damping"]["sheet_local_alpha"], 0.7);
  // The collapse gives none: its sheet nodes take its own local_alpha, not the 0.7 before.
  EXPECT_EQ(stages[2]["damping"]["sheet_local_alpha"], stages[2]["damping"]["local_alpha"]);
}

TEST(CompareConfig, ALoweredSupportAddsALoweringStageBeforeTheRemoval) {
  Json doc = example("trapdoor_small_compare.json");
  const CompareConfig at_once = derive(doc);
  EXPECT_EQ(at_once.c.collapse_stage, "collapse");
  EXPECT_TRUE(at_once.resolved["numerical"]["collapse"]["support_lowering"].is_null());
  doc["numerical"]["collapse"]["support_lowering"] = Json{{"speed_m_per_s", 0.05}, {"depth_m", 0.02}};
  const CompareConfig cfg = derive(doc);
  const Json stages = cfg.scene_doc["stages"];
  ASSERT_EQ(stages.size(), 4u);
  EXPECT_EQ(cfg.c.collapse_stage, "lowering") << "the references are taken where the support starts to move";
  EXPECT_EQ(cfg.c.stage_names, (std::vector<std::string>{"deposition", "equilibrium", "lowering", "collapse"}));
  const Json& lowering = stages[2];
  EXPECT_EQ(lowering["name"], "lowering");
  EXPECT_EQ(lowering["reference_positions"], true);
  EXPECT_DOUBLE_EQ(lowering["run"]["time_s"].get<double>(), 0.02 / 0.05);
  EXPECT_EQ(lowering["actions"][0]["kind"], "lower_support");
  EXPECT_EQ(lowering["damping"], stages[3]["damping"]) << "the collapse's damping";
  // The removal reaches the lowered spheres: its box goes the depth further down.
  const Json& removal = stages[3]["actions"][0]["region"];
  EXPECT_NEAR(removal["min_m"][2].get<double>(), lowering["actions"][0]["region"]["min_m"][2].get<double>() - 0.02, 1e-12);
  EXPECT_EQ(removal["max_m"], lowering["actions"][0]["region"]["max_m"]);
  EXPECT_FALSE(stages[3].contains("reference_positions"));
  EXPECT_TRUE(stages[3]["run"].contains("rest"));
  // A prepared embankment of the support removed at once serves, and restarts at the lowering.
  doc["numerical"]["prepared_from"] = prepared_dir(example("trapdoor_small_compare.json"), "before_lowering");
  EXPECT_EQ(derive(doc).scene_doc["start_stage"], "lowering");
}

TEST(CompareConfig, ALoweringWithoutSpeedOrWithANegativeDepthIsNamed) {
  Json doc = example("trapdoor_small_compare.json");
  doc["numerical"]["collapse"]["support_lowering"] = Json{{"depth_m", -0.02}};
  const std::string e = errors_of(doc);
  EXPECT_NE(e.find("/numerical/collapse/support_lowering/speed_m_per_s"), std::string::npos) << e;
  EXPECT_NE(e.find("/numerical/collapse/support_lowering/depth_m"), std::string::npos) << e;
}

TEST(CompareConfig, NullSheetSpeedLeavesTheSheetOutOfTheRestCriterion) {
  Json doc = example("trapdoor_small_compare.json");
  EXPECT_DOUBLE_EQ(derive(doc).scene_doc["stages"][2]["run"]["rest"]["max_sheet_speed_m_per_s"].get<double>(), 0.001);
  doc["numerical"]["collapse"]["rest"]["max_sheet_speed_m_per_s"] = nullptr;
  const CompareConfig cfg = derive(doc);
  EXPECT_FALSE(cfg.scene_doc["stages"][2]["run"]["rest"].contains("max_sheet_speed_m_per_s"));
  EXPECT_TRUE(cfg.resolved["numerical"]["collapse"]["rest"]["max_sheet_speed_m_per_s"].is_null());
}

TEST(CompareConfig, DepositionFrictionIsSearchedUnlessGiven) {
  Json doc = example("paper_sinkhole_compare.json");
  doc["numerical"]["deposition"].erase("friction_coefficient");  // default: "auto"
  CompareConfig cfg = derive(doc);
  EXPECT_TRUE(cfg.c.deposition_friction_auto);
  EXPECT_EQ(cfg.resolved["numerical"]["deposition"]["friction_coefficient"], "auto");
  EXPECT_DOUBLE_EQ(cfg.c.fill_inset_D, 1.0);
  EXPECT_DOUBLE_EQ(cfg.c.porosity_tolerance, 0.005);
  EXPECT_DOUBLE_EQ(cfg.c.column_length_m, 1.0);  // 2 max(width 0.5, height 0.5), within the 10 m box
  EXPECT_EQ(cfg.scene_doc["sources"][cfg.fill_source]["material"], "fill");
  doc["numerical"]["deposition"]["friction_coefficient"] = 0.07;
  cfg = derive(doc);
  EXPECT_FALSE(cfg.c.deposition_friction_auto);
  EXPECT_DOUBLE_EQ(cfg.scene_doc["stages"][0]["actions"][0]["friction_coefficient"].get<double>(), 0.07);
  doc["numerical"]["fill_porosity"] = {{"column_length_m", 12.0}, {"tolerance", 0.2}, {"inset_d", 1}};
  const std::string e = errors_of(doc);
  EXPECT_NE(e.find("/numerical/fill_porosity/tolerance"), std::string::npos) << e;
  EXPECT_NE(e.find("/numerical/fill_porosity/inset_d: unknown key"), std::string::npos) << e;
  doc["numerical"]["fill_porosity"] = {{"column_length_m", 12.0}};
  EXPECT_NE(errors_of(doc).find("/numerical/fill_porosity/column_length_m: the column (12 m) must not be longer than the box (10 m)"),
            std::string::npos)
      << errors_of(doc);
}

}  // namespace
}  // namespace voidspan::cli
