// analytical-methods.md §9: the worked case of Villard et al. (2009) with the
// Briançon-Villard method and its default switches, plus §2.2 (Giroud vs fixed ends)
// and the §12 remark that fixed ends give T_max = 21.1 kN/m.
//
// Tolerance: a tabulated value must be what the computed value rounds to, i.e. within
// half a unit of its last digit (kRoundingSlack absorbs the representation error of
// the decimal literal). For the 6-7 digit entries this is below 1e-6 relative.
#include <gtest/gtest.h>

#include "analytical/design.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

using test::half_ulp_rel;
using test::rel;

constexpr double kRoundingSlack = 1.0 + 1e-9;

void expect_digits(double computed, double tabulated, int digits, const char* what) {
  EXPECT_LE(rel(computed, tabulated), half_ulp_rel(tabulated, digits) * kRoundingSlack)
      << what << ": computed " << computed << ", tabulated " << tabulated << " (" << digits << " digits)";
}

class WorkedCase : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { r_ = run_design(test::worked_case()); }
  static DesignResult r_;
};
DesignResult WorkedCase::r_;

TEST_F(WorkedCase, StatusAndRegimes) {
  EXPECT_EQ(r_.status, Status::ok);
  EXPECT_TRUE(r_.converged);
  EXPECT_EQ(r_.left.regime, Regime::elasto_plastic);
  EXPECT_EQ(r_.right.regime, Regime::elasto_plastic);
}

TEST_F(WorkedCase, LoadAndAnchorageConstants) {
  expect_digits(r_.q_Pa, 6741.883, 7, "q");
  expect_digits(r_.tau_max_Pa, 8871.092, 7, "tau_max");
  expect_digits(r_.T_p_N_per_m, 6985.0, 4, "T_p");
  EXPECT_DOUBLE_EQ(r_.q0_Pa, 8500.0);  // q0 = gamma H
}

TEST_F(WorkedCase, Membrane) {
  expect_digits(r_.sag_m, 0.209529, 6, "f");
  expect_digits(r_.T_H_N_per_m, 16088.2, 6, "T_H");
  expect_digits(r_.edge_angle_rad * 180.0 / std::numbers::pi, 22.736, 5, "theta");
  expect_digits(r_.T_max_N_per_m, 17443.7, 6, "T_max");
  expect_digits(r_.T_anchor_N_per_m, 14496.9, 6, "T_A");
  expect_digits(r_.strain_max, 0.015858, 5, "eps_max");
  expect_digits(r_.strain_centre, 0.014626, 5, "eps_centre");
  expect_digits(r_.strain_anchor, 0.013179, 5, "eps_anchor");
  EXPECT_NEAR(r_.compatibility_residual_m, 0.0, test::kRoundoff);
}

TEST_F(WorkedCase, Anchorages) {
  expect_digits(r_.left.edge_displacement_m, 0.013311, 5, "U_left");
  expect_digits(r_.right.edge_displacement_m, 0.013268, 5, "U_right");
  expect_digits(r_.left.mobilised_length_m, 0.8535, 4, "s_p left");
  expect_digits(r_.right.mobilised_length_m, 0.8468, 4, "s_p right");
  expect_digits(r_.left.decay_length_m, 2.875, 4, "1 % distance left");
  expect_digits(r_.right.decay_length_m, 3.898, 4, "1 % distance right");
  expect_digits(r_.left.free_end_displacement_m, 0.652e-3, 3, "u_end left");
  expect_digits(r_.left.pullout_safety_factor, 1.836, 4, "pull-out FS left");
  EXPECT_TRUE(std::isinf(r_.right.pullout_safety_factor));
}

TEST_F(WorkedCase, Settlements) {
  expect_digits(r_.settlement_plane_parabolic_m, 0.1720, 4, "d_s plane parabolic");
  expect_digits(r_.settlement_axisym_parabolic_m, 0.1595, 4, "d_s axisym parabolic");
  expect_digits(r_.settlement_plane_uniform_m, 0.1147, 4, "d_s plane uniform");
  EXPECT_EQ(r_.surface_settlement_m, r_.settlement_plane_parabolic_m);  // default rule
}

// §2.2: the self-consistent circular arc gives y = 0.16814 m, the fixed-end parabola
// f = 0.16823 m; §12: fixed-end T_max = 21.1 kN/m.
TEST(WorkedCaseOtherMethods, GiroudAndFixedEnds) {
  DesignInput in = test::worked_case(Method::giroud);
  const DesignResult g = run_design(in);
  expect_digits(g.sag_m, 0.16814, 5, "Giroud y");
  in.method = Method::fixed_ends;
  const DesignResult fe = run_design(in);
  expect_digits(fe.sag_m, 0.16823, 5, "fixed-end f");
  expect_digits(fe.T_max_N_per_m, 21.1e3, 3, "fixed-end T_max");
  EXPECT_NEAR(fe.unstretched_length_m, 2.0, test::kRoundoff);  // S0(f) = L at the root
  // §12: BV's sag about 25 % larger than the fixed-end sag.
  EXPECT_NEAR(run_design(test::worked_case()).sag_m / fe.sag_m, 1.25, 0.005);  // "about 25 %": 1.245
}

}  // namespace
}  // namespace voidspan::analytical
