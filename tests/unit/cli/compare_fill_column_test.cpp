// The porosity search's column keeps the sheet when the fill could pass the subsoil
// bed's gaps (docs/compare.md "The fill's porosity"): the gaps in closed form, the
// "auto" decision on both sides of it, and a fill finer than the gaps that deposits on
// the sheet with it and falls through the bed without it.
#include <gtest/gtest.h>

#include <cmath>

#include "compare_config.h"
#include "compare_fill.h"
#include "dem_fem/scene/simulation.h"
#include "scene_config.h"

namespace voidspan::cli {
namespace {

const std::string kExamples = std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/";

CompareConfig small(long long clusters, const char* column_sheet = "auto") {
  Json doc = load_json_file(kExamples + "trapdoor_small_compare.json");
  doc["numerical"]["particles"]["count"] = clusters;
  if (std::string(column_sheet) == "true") doc["numerical"]["fill_porosity"]["column_sheet"] = true;
  else if (std::string(column_sheet) == "false") doc["numerical"]["fill_porosity"]["column_sheet"] = false;
  return read_compare_config(doc, kExamples + "test.json", /*validate_scene=*/false);
}

TEST(CompareFillColumn, BedGapIsTheLargerOfTheCellHoleAndTheWallHole) {
  const CompareConfig cfg = small(300);
  const Json* lattice = nullptr;
  for (const Json& s : cfg.scene_doc["sources"])
    if (s["kind"] == "lattice") lattice = &s;
  ASSERT_NE(lattice, nullptr);
  const double s = (*lattice)["spacing_m"].get<double>(), r = 0.5 * (*lattice)["diameter_m"].get<double>();
  const double cell = std::sqrt(2.0) * s - 2 * r;
  // Wall hole: a sphere of radius q touching the wall and the two first spheres,
  // solved here by bisection on the contact condition rather than the closed form.
  double wall = 0;
  for (int a = 0; a < 2; ++a) {
    const double w = (*lattice)["origin_m"][a].get<double>();
    double lo = 0, hi = w;
    for (int it = 0; it < 200; ++it) {
      const double q = 0.5 * (lo + hi);
      (std::hypot(0.5 * s, w - q) >= r + q ? lo : hi) = q;
    }
    wall = std::max(wall, 2 * lo);
  }
  EXPECT_NEAR(bed_gap_m(cfg), std::max(cell, wall), 1e-12);
  EXPECT_GT(bed_gap_m(cfg), 0.01);  // the 0.038 m lattice leaves centimetre gaps
}

TEST(CompareFillColumn, AutoKeepsTheSheetOnlyForAFillFinerThanTheGaps) {
  const CompareConfig coarse = small(300), fine = small(1200);
  EXPECT_GT(coarse.c.diameter_min_m, bed_gap_m(coarse));
  EXPECT_FALSE(column_needs_sheet(coarse));
  EXPECT_LT(fine.c.diameter_min_m, bed_gap_m(fine));
  EXPECT_TRUE(column_needs_sheet(fine));
  EXPECT_TRUE(column_needs_sheet(small(300, "true")));
  EXPECT_FALSE(column_needs_sheet(small(1200, "false")));
  Json doc = load_json_file(kExamples + "trapdoor_small_compare.json");
  doc["numerical"]["fill_porosity"]["column_sheet"] = "yes";
  try {
    read_compare_config(doc, kExamples + "test.json", false);
    ADD_FAILURE() << "column_sheet \"yes\" accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/numerical/fill_porosity/column_sheet"), std::string::npos) << e.what();
  }
}

/// A 0.3 m column of the 1200-cluster fill (D 0.017-0.022 m over gaps of 0.019 m), one
/// trial at the fill's own friction.
FillSearch column_of_fine_fill(const char* column_sheet) {
  CompareConfig cfg = small(1200, column_sheet);
  cfg.c.column_length_m = 0.3;
  cfg.c.porosity_max_trials = 2;
  cfg.c.porosity_tolerance = 0.25;  // the first trial ends the search (within 0.125)
  const SceneConfig scfg = read_scene_config(cfg.scene_doc, kExamples + "scene.json");
  const dem::Simulation sim = build_scene(scfg.def, kExamples + "scene.json");
  return search_deposition_friction(cfg, kExamples, dem::time_step_s(sim));
}

TEST(CompareFillColumn, AFillFinerThanTheGapsDepositsOnTheSheetAndFallsThroughWithout) {
  const FillSearch with = column_of_fine_fill("auto");
  EXPECT_TRUE(with.column_sheet);
  ASSERT_EQ(with.trials.size(), 1u);
  // Loose at the fill's friction (0.5), as the 300-cluster fill is (0.42-0.44).
  EXPECT_GT(with.trials[0].porosity, 0.38);
  EXPECT_LT(with.trials[0].porosity, 0.50);
  try {
    column_of_fine_fill("false");
    ADD_FAILURE() << "the fill deposited on the bed's gaps without the sheet";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("column_sheet"), std::string::npos) << e.what();
  }
}

TEST(CompareFillColumn, AColumnWithoutTheSheetDropsTheSheetsOwnDamping) {
  // The 300-cluster fill's column has no sheet; the preparation's sheet_local_alpha
  // would make its scene invalid ("needs a sheet").
  Json doc = load_json_file(kExamples + "trapdoor_small_compare.json");
  for (const char* st : {"deposition", "equilibrium"}) doc["numerical"][st]["sheet_local_alpha"] = 0.7;
  CompareConfig cfg = read_compare_config(doc, kExamples + "test.json", /*validate_scene=*/false);
  ASSERT_FALSE(column_needs_sheet(cfg));
  cfg.c.column_length_m = 0.3;
  cfg.c.porosity_max_trials = 2;
  cfg.c.porosity_tolerance = 0.25;
  const SceneConfig scfg = read_scene_config(cfg.scene_doc, kExamples + "scene.json");
  EXPECT_EQ(scfg.def.stages.at(0).sheet_local_alpha, 0.7);  // the scene keeps it
  const dem::Simulation sim = build_scene(scfg.def, kExamples + "scene.json");
  const FillSearch s = search_deposition_friction(cfg, kExamples, dem::time_step_s(sim));
  EXPECT_FALSE(s.column_sheet);
  ASSERT_EQ(s.trials.size(), 1u);
  EXPECT_GT(s.trials[0].porosity, 0.38);
}

}  // namespace
}  // namespace voidspan::cli
