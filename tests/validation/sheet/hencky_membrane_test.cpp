// Clamped circular membrane under a uniform dead load (fem-dem §4.3; Hencky 1915,
// corrected by Chien 1948): a = 0.5 m, 8 families J_f = 8.333 kN/m (Y = N J_f / 3 =
// 22.22 kN/m, nu = 1/3), q = 200 Pa: w0 = 53.2 mm, N_r(0) = 263.5 N/m, N_r(a) = 205.5 N/m.
// The oracle is the Föppl-Hencky ODE solved by shooting (hencky_case.h); the element is
// fully non-linear, the ODE moderate-rotation, which the note puts at ~1-2 % at w0/a = 0.1.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/sheet/hencky_case.h"

namespace voidspan::dem {
namespace {

using namespace test;

// fem-dem §4.3: "expect ~1-2 % agreement" (Föppl's approximation is good to about that).
constexpr double kTolerance = 0.02;
// The shooting solution against the note's table (4 digits given).
constexpr double kTableDigits = 1e-3;
// Unbalanced-force ratio at rest: well below the tolerance.
constexpr double kResidual = 1e-7;
constexpr int kRings = 16;  // 1536 triangles, h = a / 16 (docs/sheet.md: convergence table)

double young() { return kHenckyFamilies * (kHenckyStiffness / 3.0) / 3.0; }

TEST(SheetHencky, ShootingMatchesTheNote) {
  const HenckySolution s = hencky_solution(kHenckyRadius, kHenckyLoad, young(), 1.0 / 3.0);
  EXPECT_NEAR(s.w0_m / 0.0532, 1.0, kTableDigits);
  EXPECT_NEAR(s.nr_centre_N_per_m / 263.5, 1.0, kTableDigits);
  EXPECT_NEAR(s.nr_edge_N_per_m / 205.5, 1.0, kTableDigits);
  // The dimensionless table row nu = 0.3 (a second check of the solver).
  const HenckySolution c = hencky_solution(1.0, 1.0, 1.0, 0.3);
  EXPECT_NEAR(c.w0_m, 0.6534, 1e-4);
  EXPECT_NEAR(c.nr_centre_N_per_m, 0.4311, 1e-4);
  EXPECT_NEAR(c.nr_edge_N_per_m, 0.3330, 1e-4);
}

TEST(SheetHencky, DiscWithinTwoPercent) {
  const HenckyRun run = run_hencky(kRings, kResidual);
  ASSERT_TRUE(run.relax.converged) << "ratio " << run.relax.ratio << " after " << run.relax.steps << " steps";
  const HenckySolution exact = hencky_solution(kHenckyRadius, kHenckyLoad, young(), 1.0 / 3.0);
  const double e_w = run.fe.w0_m / exact.w0_m - 1, e_c = run.fe.nr_centre_N_per_m / exact.nr_centre_N_per_m - 1,
               e_a = run.fe.nr_edge_N_per_m / exact.nr_edge_N_per_m - 1;
  RecordProperty("w0_rel_error", sci(e_w));
  RecordProperty("nr_centre_rel_error", sci(e_c));
  RecordProperty("nr_edge_rel_error", sci(e_a));
  RecordProperty("steps", std::to_string(run.relax.steps));
  EXPECT_LT(std::fabs(e_w), kTolerance) << run.fe.w0_m;
  EXPECT_LT(std::fabs(e_c), kTolerance) << run.fe.nr_centre_N_per_m;
  EXPECT_LT(std::fabs(e_a), kTolerance) << run.fe.nr_edge_N_per_m;
}

}  // namespace
}  // namespace voidspan::dem
