// Output profiles (§6.3 item 9) and the design checks (§10).
#include <gtest/gtest.h>

#include <algorithm>

#include "analytical/checks.h"
#include "analytical/design.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

using test::kRoundoff;
using test::kSolved;

TEST(Profile, EdgePointsTwiceAndContinuity) {
  const DesignResult r = run_design(test::worked_case());
  const Profile& p = r.profile;
  ASSERT_EQ(p.x_m.size(), p.tension_N_per_m.size());
  ASSERT_EQ(p.x_m.size(), p.sag_m.size());
  EXPECT_TRUE(std::is_sorted(p.x_m.begin(), p.x_m.end()));
  for (double edge : {-1.0, 1.0}) {
    const auto it = std::find(p.x_m.begin(), p.x_m.end(), edge);
    ASSERT_NE(it, p.x_m.end());
    const std::size_t i = static_cast<std::size_t>(it - p.x_m.begin());
    ASSERT_EQ(p.x_m[i + 1], edge) << "edge listed twice";
    // Left edge: anchorage side first; right edge: cavity side first.
    const std::size_t anchor = edge < 0 ? i : i + 1, cavity = edge < 0 ? i + 1 : i;
    EXPECT_NEAR(p.tension_N_per_m[anchor] / r.T_anchor_N_per_m, 1.0, kRoundoff);
    EXPECT_NEAR(p.tension_N_per_m[cavity] / r.T_max_N_per_m, 1.0, kRoundoff);
    EXPECT_NEAR(p.horizontal_displacement_m[i], p.horizontal_displacement_m[i + 1], kRoundoff);
  }
  // The cumulative material coordinate closes on -U_right at the right edge: an
  // independent check of S0 = L + U_l + U_r through the partial integrals.
  const auto right = std::find(p.x_m.begin(), p.x_m.end(), 1.0) - p.x_m.begin();
  EXPECT_NEAR(p.horizontal_displacement_m[static_cast<std::size_t>(right)], -r.right.edge_displacement_m, kRoundoff);
  EXPECT_NEAR(p.horizontal_displacement_m.front(), r.left.free_end_displacement_m, kRoundoff);
  EXPECT_DOUBLE_EQ(p.x_m.front(), -4.0);  // 3 m finite side
  EXPECT_NEAR(p.x_m.back(), 1.0 + std::ceil(r.right.decay_length_m / 0.1) * 0.1, kRoundoff);
  EXPECT_NEAR(*std::max_element(p.sag_m.begin(), p.sag_m.end()), r.sag_m, kRoundoff);
  EXPECT_DOUBLE_EQ(p.tension_N_per_m.front(), 0.0);  // free end
}

// Giroud's strain is the exact arc strain of the circle, so the fixed-end material
// coordinate closes on the right edge: u(b/2) = b - S/(1 + eps) = 0.
TEST(Profile, GiroudArcClosesAndBs8006Parabola) {
  DesignInput in = test::worked_case(Method::giroud);
  const DesignResult g = run_design(in);
  ASSERT_FALSE(g.profile.x_m.empty());
  EXPECT_NEAR(g.profile.horizontal_displacement_m.back(), 0.0, kSolved);  // through eps(Omega) of the root
  EXPECT_NEAR(g.profile.horizontal_displacement_m.front(), 0.0, kRoundoff);
  EXPECT_NEAR(*std::max_element(g.profile.sag_m.begin(), g.profile.sag_m.end()), g.sag_m, kRoundoff);
  EXPECT_NEAR(g.profile.sag_m.front(), 0.0, kRoundoff);
  in.method = Method::bs8006;
  const DesignResult b = run_design(in);
  ASSERT_FALSE(b.profile.x_m.empty());
  EXPECT_NEAR(*std::max_element(b.profile.sag_m.begin(), b.profile.sag_m.end()), b.sag_m, kRoundoff);
  // BS 8006's eps = (8/3)(y/D)^2 is the small-sag strain, while the parabola's arc is
  // S/D = 1 + (8/3) t^2 - (32/5) t^4 + O(t^6), t = y/D: the edge does not close by
  // u = (32/5) t^4 D / (1 + eps) to O(t^6) (5 % covers t^2 = 0.008 and the next term).
  const double t = b.sag_m / 2.0;
  EXPECT_NEAR(b.profile.horizontal_displacement_m.back() / (32.0 / 5.0 * std::pow(t, 4) * 2.0 / (1.0 + b.strain_max)),
              1.0, 0.05);
}

TEST(Checks, IsoAndEbgeoStrengthAndMargins) {
  ChecksDef c;
  c.rf_creep = 1.6;
  c.rf_installation = 1.1;
  c.rf_weathering = 1.05;
  c.rf_chemical = 1.1;
  c.material_factor = 1.2;
  EXPECT_NEAR(design_strength(c, 125e3) / (125e3 / (1.6 * 1.1 * 1.05 * 1.1 * 1.2)), 1.0, kRoundoff);
  c.strength_scheme = StrengthScheme::ebgeo;
  c.a1 = 2.0;
  c.a2 = 1.1;
  EXPECT_NEAR(design_strength(c, 125e3) / (125e3 / (2.0 * 1.1 * 1.2)), 1.0, kRoundoff);
  const CheckResult pass = make_check("x", "a <= b", "", 3.0, 4.0);
  EXPECT_TRUE(pass.passed);
  EXPECT_DOUBLE_EQ(pass.margin, 0.25);
  const CheckResult fail = make_check("x", "a <= b", "", 5.0, 4.0);
  EXPECT_FALSE(fail.passed);
  EXPECT_DOUBLE_EQ(fail.margin, -0.25);
}

TEST(Checks, AllChecksOfTheWorkedCase) {
  DesignInput in = test::worked_case();
  in.sheet.tensile_strength_N_per_m = 125e3;
  in.sheet.strain_at_break = 0.12;
  in.checks.rf_creep = 2.0;
  in.checks.strain_limit = 0.01;              // fails: eps_max = 1.59 %
  in.checks.settlement_limit_m = 0.2;         // passes: d_s = 0.172 m
  in.checks.settlement_ratio_limit = 0.05;    // fails: d_s/D_s = 0.172/2.577 = 0.067
  in.checks.draw_angle_rad = test::deg(30.0);
  in.checks.pullout_factor_required = 1.5;    // passes: FS = 1.836
  const DesignResult r = run_design(in);
  auto get = [&](const char* n) {
    const auto it = std::find_if(r.checks.begin(), r.checks.end(), [&](const CheckResult& c) { return c.name == n; });
    EXPECT_NE(it, r.checks.end()) << n;
    return *it;
  };
  EXPECT_NEAR(r.design_strength_N_per_m / 62.5e3, 1.0, kRoundoff);
  EXPECT_TRUE(get("rupture_uls").passed);
  EXPECT_TRUE(get("strain_at_break").passed);
  EXPECT_FALSE(get("strain_sls").passed);
  EXPECT_TRUE(get("settlement_sls").passed);
  const double Ds = 2.0 + 2.0 * 0.5 * std::tan(test::deg(30.0));
  EXPECT_NEAR(r.surface_trough_width_m, Ds, kRoundoff);
  EXPECT_NEAR(get("settlement_ratio_sls").value, r.surface_settlement_m / Ds, kRoundoff);
  EXPECT_FALSE(get("settlement_ratio_sls").passed);
  EXPECT_TRUE(get("pullout_left").passed);
  EXPECT_NEAR(get("pullout_left").margin, 1.0 - 1.5 / r.left.pullout_safety_factor, kRoundoff);
  EXPECT_EQ(std::count_if(r.checks.begin(), r.checks.end(), [](const CheckResult& c) { return c.name == "pullout_right"; }),
            0);  // infinite side: nothing to pull out
}

}  // namespace
}  // namespace voidspan::analytical
