// Which part sets the step (physics.md decision 6; dem::time_step_limits, the run
// summaries' "time_step"): on a small scene of the paper's kind (subsoil spheres on
// their elastic support under a sheet, a fill cluster above), each part's limit against
// its closed form and the part named as the limit.
#include <cmath>
#include <numbers>

#include "validation/sheet_engine/sheet_engine_helpers.h"

namespace voidspan::test {
namespace {

constexpr double kKn = 1e6, kRho = 2650, kD = 0.04, kE = 2.5e8, kH = 0.5, kSafety = 0.2;

/// Two subsoil spheres (lattice spacing D: k_s = E D^2 / H = 8e5 N/m) under a 0.2 m
/// sheet of 2 x 1 elements per 0.1 m, a cluster of the fill above.
Json scene(const Json& mass_scaling) {
  Json mat = {{"density_kg_per_m3", kRho}, {"normal_stiffness_N_per_m", kKn}, {"tangential_stiffness_N_per_m", 5e5},
              {"friction_coefficient", 0.5}};
  Json fill = mat, sub = mat;
  fill["name"] = "fill";
  sub["name"] = "subsoil";
  const double z_sub = -(0.5 * kD + 0.0025 + 1e-6);
  return Json{
      {"kind", "scene"},
      {"materials", Json::array({fill, sub})},
      {"sources",
       Json::array({{{"kind", "lattice"}, {"material", "subsoil"}, {"mobility", "vertical_only"},
                     {"origin_m", {0.05, 0.05, z_sub}}, {"counts", {2, 1, 1}}, {"spacing_m", kD}, {"diameter_m", kD},
                     {"elastic_support", {{"modulus_Pa", kE}, {"thickness_m", kH}}}},
                    {{"kind", "list"}, {"material", "fill"}, {"shape", "cluster"},
                     {"items", Json::array({{{"position_m", {0.1, 0.05, 0.1}}, {"diameter_m", 0.05}}})}}})},
      {"sheets", Json::array({{{"name", "geosynthetic"},
                               {"mesh", {{"kind", "rectangle"}, {"size_m", {0.2, 0.1}}, {"element_size_m", 0.05}}},
                               {"fibres", Json::array({{{"count", 1}, {"stiffness_N_per_m", 1.1e6}}})},
                               {"areal_mass_kg_per_m2", 0.5},
                               {"thickness_m", 0.005},
                               {"mass_scaling", mass_scaling},
                               {"supports", Json::array({{{"nodes", "all"}, {"dofs", {"y"}}}})},
                               {"interface", {{"E_ni_N_per_m3", 1e7}, {"E_ti_N_per_m3", 1e7}}}}})},
      {"time_step", {{"safety_factor", kSafety}}},
      {"damping", {{"local_alpha", 0.3}}},
      {"run", {{"steps", 1}}}};
}

TEST(TimeStepLimits, SupportedSubsoilSphereSetsTheStepAndTheAutoScaledSheetFollows) {
  dem::Simulation sim = build(scene("auto"));
  const dem::TimeStepLimits L = dem::time_step_limits(sim);
  // A supported sphere: one contact of the stiffest pair plus its support spring.
  const double m = kRho * std::numbers::pi / 6 * kD * kD * kD;
  const double k_s = kE * kD * kD / kH;
  EXPECT_NEAR(L.particles_s / (kSafety * std::sqrt(m / (kKn + k_s))), 1.0, 1e-12);
  EXPECT_EQ(L.limited_by, "particles");
  EXPECT_EQ(L.particle_material, "subsoil");
  EXPECT_EQ(L.particle_term, "translation + elastic support");
  EXPECT_FALSE(L.particle_is_cluster);
  EXPECT_DOUBLE_EQ(dem::time_step_s(sim), L.particles_s);
  // "auto" scales the sheet to the particles' step: its limit is that step (1e-9).
  EXPECT_NEAR(L.sheet_s / L.particles_s, 1.0, 1e-9);
  EXPECT_GT(dem::sheets(sim).mass_scaling.front(), 1.0);
  // One sphere on a node through E_ni pi r^2 is far softer here.
  EXPECT_GT(L.sheet_contact_s, L.particles_s);
}

TEST(TimeStepLimits, UnscaledSheetSetsTheStepAndIsNamed) {
  dem::Simulation sim = build(scene(1.0));
  const dem::TimeStepLimits L = dem::time_step_limits(sim);
  EXPECT_EQ(L.limited_by, "sheet");
  EXPECT_LT(L.sheet_s, L.particles_s);
  EXPECT_DOUBLE_EQ(dem::time_step_s(sim), L.sheet_s);
  // The sheet's limit is safety x its damped bound (the summary's sheets.dt_limit_s).
  EXPECT_DOUBLE_EQ(L.sheet_s, kSafety * dem::sheets(sim).sheet_dt_limit_s);
}

TEST(TimeStepLimits, GivenStepIsNamedAsGiven) {
  Json j = scene("auto");
  j["time_step"]["dt_s"] = 1e-6;
  dem::Simulation sim = build(j);
  EXPECT_EQ(dem::time_step_limits(sim).limited_by, "dt_s");
  EXPECT_DOUBLE_EQ(dem::time_step_s(sim), 1e-6);
}

}  // namespace
}  // namespace voidspan::test
