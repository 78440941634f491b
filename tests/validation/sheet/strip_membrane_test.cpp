// Plane-strain strip over a gap under follower pressure (fem-dem §4.2; Giroud et al.
// 1990 "tensioned membrane"): an initially flat, tension-free strip of span b anchored
// at both ends deflects into a circular arc of radius R with
//   T = p R,  eps = (R/a) asin(a/R) - 1,  T = J eps,  a = b/2,  sag y = R (1 - cos(asin(a/R))).
// b = 2 m, p = 20 kPa, J = 1000 kN/m: y = 0.2528 m, T = 42.08 kN/m, eps = 4.208 %.
// Solved by the damped explicit integrator (Cundall local damping) to a stated residual.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/sheet/sheet_test_helpers.h"
#include "validation/sheet/strip_case.h"

namespace voidspan::dem {
namespace {

using namespace test;

// fem-dem §4.2: "with >= 40 elements across the span expect < 1 % error".
constexpr double kTolerance = 0.01;
// Unbalanced-force ratio (sum |f - f_int| / sum |f_int|) at which the strip counts as at
// rest: far below the 1 % tolerance, so the error measured is the discretisation's.
constexpr double kResidual = 1e-9;

TEST(SheetStrip, ClosedFormMatchesTheNote) {
  const StripSolution s = strip_closed_form(kStripSpan, kStripPressure, kStripStiffness);
  EXPECT_NEAR(s.sag_m, 0.2528, 5e-5);
  EXPECT_NEAR(s.tension_N_per_m, 42.08e3, 5);
  EXPECT_NEAR(s.strain, 0.04208, 5e-6);
  EXPECT_NEAR(s.radius_m, 2.104, 5e-4);
}

TEST(SheetStrip, FortyElementsAcrossWithinOnePercent) {
  StripRun run = run_strip(40, kResidual);
  ASSERT_TRUE(run.relax.converged) << "ratio " << run.relax.ratio << " after " << run.relax.steps << " steps";
  const StripSolution exact = strip_closed_form(kStripSpan, kStripPressure, kStripStiffness);
  const double e_sag = run.sag_m / exact.sag_m - 1, e_t = run.tension_N_per_m / exact.tension_N_per_m - 1,
               e_eps = run.strain / exact.strain - 1;
  RecordProperty("sag_rel_error", sci(e_sag));
  RecordProperty("tension_rel_error", sci(e_t));
  RecordProperty("strain_rel_error", sci(e_eps));
  RecordProperty("steps", std::to_string(run.relax.steps));
  EXPECT_LT(std::fabs(e_sag), kTolerance) << run.sag_m;
  EXPECT_LT(std::fabs(e_t), kTolerance) << run.tension_N_per_m;
  EXPECT_LT(std::fabs(e_eps), kTolerance) << run.strain;
  // The arc carries one tension: every element within the tolerance too.
  EXPECT_LT(run.tension_spread, kTolerance);
}

}  // namespace
}  // namespace voidspan::dem
