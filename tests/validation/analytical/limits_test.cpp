// analytical-methods.md §7: the limits every implementation must reproduce.
#include <gtest/gtest.h>

#include <numbers>

#include "analytical/briancon_villard.h"
#include "analytical/bs8006.h"
#include "analytical/fixed_ends.h"
#include "analytical/membrane_circular.h"
#include "analytical/terzaghi.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

// Identities that hold exactly in real arithmetic: only rounding separates the sides.
constexpr double kIdentityTol = 1e-14;
// physics.md: limits reproduced to ~1e-9 relative.
constexpr double kLimitTol = 1e-9;

BVInput worked_bv() {
  BVInput b;
  b.load_Pa = 6741.88311;
  b.edge_friction = std::tan(test::deg(25.0));
  b.left = {1.1e6, 8871.09238, 0.005, 3.0};
  b.right = {1.1e6, 8871.09238, 0.005, std::nullopt};
  return b;
}

// Rigid anchorage: U -> T_A^2/(2 J tau_max) + U0/2 -> 0, so f -> the fixed-end sag. The
// gap must shrink in proportion to the anchorage compliance (here by 100x per step) and
// end below 1e-9 relative.
TEST(Limits, RigidAnchorageGivesFixedEnds) {
  const FixedEndsResult fe = solve_fixed_ends({2.0, 6741.88311, 0.0, 1.1e6, CavityStrain::local, 64});
  double prev_gap = 1.0;
  for (double stiffen : {1e4, 1e6, 1e8, 1e10}) {
    BVInput b = worked_bv();
    for (AnchorageParams* a : {&b.left, &b.right}) {
      a->tau_max_Pa *= stiffen;
      a->mobilisation_m /= stiffen;
    }
    const BVResult r = solve_briancon_villard(b);
    ASSERT_EQ(r.status, Status::ok);
    const double gap = std::fabs(r.sag_m / fe.sag_m - 1.0);
    EXPECT_LT(gap, prev_gap * 0.05) << "stiffening x" << stiffen;
    prev_gap = gap;
  }
  EXPECT_LT(prev_gap, kLimitTol);
}

// BS 8006 with lambda = 1 is the parabolic T_max at the small-sag strain (8/3)(y/D)^2.
TEST(Limits, Bs8006LambdaOneIsParabolaTmax) {
  const double D = 2.0, w = 8500.0;
  for (double y : {0.01, 0.1, 0.2, 0.5}) {
    const double eps = 8.0 / 3.0 * (y / D) * (y / D);
    const double parabola_tmax = 0.5 * w * D * std::sqrt(1.0 + D * D / (16.0 * y * y));
    EXPECT_NEAR(bs8006_tension(1.0, w, D, eps) / parabola_tmax, 1.0, kIdentityTol) << "y = " << y;
  }
}

TEST(Limits, GiroudSemicircle) {
  EXPECT_NEAR(giroud_omega(0.5), 0.5, kIdentityTol);
  EXPECT_NEAR(giroud_strain(0.5), std::numbers::pi / 2.0 - 1.0, kIdentityTol);
  const RootResult inv = giroud_y_over_b_from_strain(std::numbers::pi / 2.0 - 1.0);
  EXPECT_TRUE(inv.converged);
  EXPECT_NEAR(inv.x, 0.5, kIdentityTol);
}

// Small sag: circular-arc strain -> (8/3)(y/b)^2 (Giroud 1995), with relative error
// O((y/b)^2); the series branch and the asin branch agree where they meet (z = 0.05).
TEST(Limits, GiroudSmallSagAndBranches) {
  for (double t : {1e-2, 1e-3, 1e-4}) {
    EXPECT_NEAR(giroud_strain(t) / (8.0 / 3.0 * t * t), 1.0, 10.0 * t * t) << "y/b = " << t;
    const RootResult inv = giroud_y_over_b_from_strain(giroud_strain(t));
    EXPECT_NEAR(inv.x / t, 1.0, test::kSolved);
  }
  // Just inside the series branch; the direct form loses ~eps/strain = 3e-13 to cancellation.
  const double omega = 1.0 / (2.0 * 0.0499999);
  const double z = 1.0 / (2.0 * omega);
  EXPECT_NEAR(giroud_strain_from_omega(omega) / (std::asin(z) / z - 1.0), 1.0, test::kSolved);
}

// K tan(phi) -> 0: Terzaghi tends to the full overburden gamma H + q_s with error
// ~ x/2 relative (x = 2 K tan(phi) H / B); expm1 keeps this exact down to x = 1e-300.
TEST(Limits, TerzaghiTendsToOverburden) {
  TerzaghiInput in;
  in.friction_angle_rad = test::deg(44.0);
  in.surcharge_Pa = 10e3;
  in.k_rule = KRule::value;
  for (double K : {1e-4, 1e-8, 1e-12, 1e-300}) {
    in.k_value = K;
    const TerzaghiResult r = terzaghi_load(in);
    EXPECT_NEAR(r.q_Pa / r.overburden_Pa, 1.0, r.exponent + kIdentityTol) << "K = " << K;
    EXPECT_LE(r.q_Pa, r.overburden_Pa);
  }
  // Both branches of (1 - e^-x)/x around the series switch at 1e-8.
  EXPECT_NEAR(one_minus_exp_over_x(0.99e-8) / one_minus_exp_over_x(1.01e-8), 1.0 + 0.01e-8, kIdentityTol);
  EXPECT_DOUBLE_EQ(one_minus_exp_over_x(0.0), 1.0);
}

// Sliding: the weaker finite side carries exactly its capacity, T_A = tau_max LG, and the
// missing length is its rigid slip.
TEST(Limits, SlidingCarriesCapacity) {
  BVInput b = worked_bv();
  b.left.length_m = 1.0;  // tau_max LG = 8.87 kN/m < 14.5 kN/m of the worked case
  const BVResult r = solve_briancon_villard(b);
  ASSERT_EQ(r.status, Status::ok_with_sliding);
  EXPECT_EQ(r.left.regime, Regime::sliding);
  EXPECT_EQ(r.right.regime, Regime::elasto_plastic);
  EXPECT_NEAR(r.T_A / (b.left.tau_max_Pa * 1.0), 1.0, kIdentityTol * 10);
  EXPECT_GT(r.sliding_left_m, 0.0);
  EXPECT_EQ(r.sliding_right_m, 0.0);
  EXPECT_NEAR(r.membrane.unstretched_length - 2.0 - r.left.U - r.right.U - r.sliding_left_m, 0.0, kIdentityTol);
  // The pinned sag is larger than with a long anchorage (less tension, more sag).
  EXPECT_GT(r.sag_m, solve_briancon_villard(worked_bv()).sag_m);
}

TEST(Limits, BothSidesEqualCapacitySlideEqually) {
  BVInput b = worked_bv();
  b.left.length_m = b.right.length_m = 1.0;
  const BVResult r = solve_briancon_villard(b);
  ASSERT_EQ(r.status, Status::ok_with_sliding);
  EXPECT_EQ(r.left.regime, Regime::sliding);
  EXPECT_EQ(r.right.regime, Regime::sliding);
  EXPECT_DOUBLE_EQ(r.sliding_left_m, r.sliding_right_m);
}

// No equilibrium when tau_max LG < (qL/2) exp(-mu_e pi/2), the infimum of T_A(f).
TEST(Limits, AnchorageFailureIsReportedNotThrown) {
  BVInput b = worked_bv();
  const double inf_TA = 0.5 * b.load_Pa * 2.0 * std::exp(-b.edge_friction * std::numbers::pi / 2.0);
  b.left.length_m = 0.99 * inf_TA / b.left.tau_max_Pa;
  BVResult r;
  EXPECT_NO_THROW(r = solve_briancon_villard(b));
  EXPECT_EQ(r.status, Status::anchorage_failure);
  EXPECT_NEAR(r.min_edge_tension / inf_TA, 1.0, kIdentityTol);
  // Just above the threshold T_A = T_cap is reached only at a huge sag, and the rigid
  // slip needed there exceeds the anchorage length: the sheet is pulled out.
  b.left.length_m = 1.01 * inf_TA / b.left.tau_max_Pa;
  const BVResult out = solve_briancon_villard(b);
  EXPECT_EQ(out.status, Status::anchorage_failure);
  EXPECT_GT(out.sliding_left_m, *b.left.length_m);
  EXPECT_NE(out.reason.find("pulled out"), std::string::npos);
  // A modest slip (shorter than the anchorage) stays a sliding equilibrium.
  b.left.length_m = 0.7;
  const BVResult mid = solve_briancon_villard(b);
  EXPECT_EQ(mid.status, Status::ok_with_sliding);
  EXPECT_LT(mid.sliding_left_m, 0.7);
}

TEST(Limits, ElasticRegimeReached) {
  BVInput b = worked_bv();
  b.left.mobilisation_m = b.right.mobilisation_m = 0.05;  // T_p = 22 kN/m > T_A
  const BVResult r = solve_briancon_villard(b);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.left.regime, Regime::elastic);
  EXPECT_EQ(r.right.regime, Regime::elastic);
  EXPECT_EQ(r.left.plastic_length, 0.0);
}

}  // namespace
}  // namespace voidspan::analytical
