// Building blocks of the calibrator: Latin hypercube, quadratic response surface,
// phase-A noise statistics and the Laplace covariance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "calibration/doe.h"
#include "calibration/noise_check.h"
#include "calibration/response_surface.h"
#include "calibration/seed_plan.h"
#include "calibration/uncertainty.h"

namespace voidspan::calib {
namespace {

constexpr double kRoundoff = 1e-10;

TEST(LatinHypercube, OnePointPerStratumOnEveryAxisAndDeterministic) {
  const auto a = latin_hypercube(12, 3, 99);
  ASSERT_EQ(a.size(), 12u);
  for (std::size_t k = 0; k < 3; ++k) {
    std::set<int> strata;
    for (const auto& p : a) {
      EXPECT_GE(p[k], 0.0);
      EXPECT_LT(p[k], 1.0);
      strata.insert(static_cast<int>(p[k] * 12));
    }
    EXPECT_EQ(strata.size(), 12u);
  }
  EXPECT_EQ(a, latin_hypercube(12, 3, 99));
  EXPECT_NE(a, latin_hypercube(12, 3, 100));
}

TEST(SeedPlan, SetsAreDistinctAndGrowingOneLeavesTheOthers) {
  const SeedPlan a = make_seed_plan(7, 4, 3, 8), b = make_seed_plan(7, 6, 3, 8);
  std::set<std::uint64_t> all(a.crn.begin(), a.crn.end());
  all.insert(a.reserve.begin(), a.reserve.end());
  all.insert(a.fresh.begin(), a.fresh.end());
  EXPECT_EQ(all.size(), 15u);
  EXPECT_EQ(a.fresh, b.fresh);
  EXPECT_EQ(a.reserve, b.reserve);
  EXPECT_TRUE(std::equal(a.crn.begin(), a.crn.end(), b.crn.begin()));
  for (const auto s : all) EXPECT_LT(s, 1ULL << 32);
}

TEST(QuadraticSurface, ReproducesAQuadraticExactly) {
  auto f = [](const std::vector<double>& u) {
    return 1.5 - 2.0 * u[0] + 0.5 * u[1] + 3.0 * u[2] + u[0] * u[0] - 4.0 * u[0] * u[2] + 0.25 * u[1] * u[1];
  };
  const auto pts = latin_hypercube(15, 3, 5);
  std::vector<double> y;
  for (const auto& p : pts) y.push_back(f(p));
  const auto s = QuadraticSurface::fit(pts, y);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->r_squared(), 1.0, kRoundoff);
  for (const auto& p : latin_hypercube(5, 3, 6)) EXPECT_NEAR((*s)(p), f(p), kRoundoff);
  EXPECT_FALSE(QuadraticSurface::fit(latin_hypercube(9, 3, 5), std::vector<double>(9, 1.0)).has_value());
}

TEST(NoiseCheck, PooledSigmaCorrelationAndChange) {
  using Runs = std::vector<std::optional<std::vector<double>>>;
  const Runs centre{{{1.0}}, {{2.0}}, {{3.0}}, {{4.0}}};
  const Runs offset{{{11.0}}, {{12.0}}, std::nullopt, {{14.0}}};
  const NoiseEstimate e = estimate_noise(centre, offset, 1);
  // ss = 5 (centre) + 14/3 (offset 11, 12, 14), dof = 3 + 2.
  EXPECT_NEAR(e.sigma[0], std::sqrt((5.0 + 14.0 / 3.0) / 5.0), kRoundoff);
  EXPECT_NEAR(e.rho[0], 1.0, kRoundoff);  // paired seeds move together exactly
  EXPECT_NEAR(e.diagonal_change[0], 37.0 / 3.0 - 2.5, kRoundoff);
  EXPECT_EQ(e.pairs, 3);
  EXPECT_THROW(estimate_noise(centre, Runs{{{1.0}}, std::nullopt}, 1), std::runtime_error);
  EXPECT_NEAR(crn_difference_sd(2.0, 0.75, 2), 1.0, kRoundoff);
  EXPECT_NEAR(crn_difference_sd(2.0, -0.5, 2), 2.0, kRoundoff);
}

TEST(Laplace, DiagonalJacobianGivesTheTextbookVariance) {
  // Two targets, each seeing one parameter: sd_j = sqrt(v_j) / |J_jj|.
  const LaplaceResult r = laplace_covariance({{4.0, 0.0}, {0.0, -0.5}}, {0.01, 0.04});
  EXPECT_NEAR(r.unit_sd[0], 0.1 / 4.0, kRoundoff);
  EXPECT_NEAR(r.unit_sd[1], 0.2 / 0.5, kRoundoff);
  EXPECT_NEAR(r.correlation[0][1], 0.0, kRoundoff);
  EXPECT_NEAR(r.condition, (4.0 / 0.1) / (0.5 / 0.2), kRoundoff);
}

TEST(Laplace, DegenerateDirectionsAreNotDetermined) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // One target for two parameters: only their sum is seen.
  const LaplaceResult one = laplace_covariance({{1.0, 1.0}}, {0.01});
  EXPECT_EQ(one.unit_sd[0], kInf);
  EXPECT_EQ(one.unit_sd[1], kInf);
  EXPECT_EQ(one.condition, kInf);
  // Each alone, the other held: sd = sqrt(v) / |J_0j| = 0.1 (the target fixes either one).
  EXPECT_NEAR(one.unit_sd_conditional[0], 0.1, kRoundoff);
  EXPECT_NEAR(one.unit_sd_conditional[1], 0.1, kRoundoff);
  // Two targets, three parameters, the third unseen: 1 / ||W^1/2 J_j|| per column.
  const LaplaceResult three = laplace_covariance({{3.0, 4.0, 0.0}, {0.0, 1.0, 0.0}}, {1.0, 0.25});
  EXPECT_NEAR(three.unit_sd_conditional[0], 1.0 / 3.0, kRoundoff);
  EXPECT_NEAR(three.unit_sd_conditional[1], 1.0 / std::sqrt(16.0 + 4.0), kRoundoff);
  EXPECT_EQ(three.unit_sd_conditional[2], kInf);
  EXPECT_EQ(three.unit_sd[2], kInf);
  // A column that could not be measured leaves the others intact.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const LaplaceResult col = laplace_covariance({{2.0, nan}, {0.0, nan}}, {0.04, 0.01});
  EXPECT_NEAR(col.unit_sd[0], 0.1, kRoundoff);
  EXPECT_EQ(col.unit_sd[1], kInf);
}

}  // namespace
}  // namespace voidspan::calib
