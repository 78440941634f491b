// Parameter space: transforms, the unit box, default bounds and input errors.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/errors.h"
#include "calibration/param_space.h"
#include "thrown_error.h"
#include "unit/calibration/synthetic_triaxial.h"

namespace voidspan::calib {
namespace {

using test::deg;

constexpr double kRoundoff = 1e-12;

TEST(ParamSpace, DefaultBoundsFollowCalibrationNote51) {
  const double D = 0.01, p = 10e3;
  const ParamSpace s(default_dem_params(D, p));
  ASSERT_EQ(s.fitted_count(), 3u);
  const auto& kn = s.params()[s.index(kNormalStiffness)];
  EXPECT_NEAR(kn.lower / (D * p), 1e3, 1e3 * kRoundoff);
  EXPECT_NEAR(kn.upper / (D * p), 1e5, 1e5 * kRoundoff);
  const auto& mu = s.params()[s.index(kFriction)];
  EXPECT_NEAR(std::atan(mu.lower), deg(5.0), kRoundoff);
  EXPECT_NEAR(std::atan(mu.upper), deg(45.0), kRoundoff);
  EXPECT_EQ(s.params()[s.index(kStiffnessRatio)].transform, Transform::log);
}

TEST(ParamSpace, UnitBoxIsLinearInTheTransformedCoordinate) {
  const ParamSpace s(default_dem_params(0.01, 10e3));
  const std::vector<double> centre = s.to_physical({0.5, 0.5, 0.5});
  // log: the centre is the geometric mean; atan: the mean friction angle (25 deg).
  EXPECT_NEAR(centre[0] / (0.01 * 10e3), 1e4, 1e4 * kRoundoff);
  EXPECT_NEAR(centre[1], std::sqrt(0.05), kRoundoff);
  EXPECT_NEAR(std::atan(centre[2]), deg(25.0), kRoundoff);
  const std::vector<double> u{0.1, 0.7, 0.93};
  const std::vector<double> back = s.to_unit(s.to_physical(u));
  for (std::size_t j = 0; j < u.size(); ++j) EXPECT_NEAR(back[j], u[j], kRoundoff);
}

TEST(ParamSpace, FixedParametersLeaveTheUnitBox) {
  auto defs = default_dem_params(0.01, 10e3);
  defs[1].fixed = 0.3;
  const ParamSpace s(defs);
  ASSERT_EQ(s.fitted_count(), 2u);
  const std::vector<double> x = s.to_physical({0.0, 1.0});
  EXPECT_EQ(x[1], 0.3);
  EXPECT_NEAR(x[2], 1.0, kRoundoff);  // tan 45 deg
  EXPECT_NE(s.describe(), ParamSpace(default_dem_params(0.01, 10e3)).describe());
}

TEST(ParamSpace, KappaBoundsScaleWithDiameterAndPressure) {
  const auto [lo, hi] = k_n_bounds_from_kappa(2e3, 5e4, 0.004, 50e3);
  EXPECT_DOUBLE_EQ(lo, 2e3 * 0.004 * 50e3);
  EXPECT_DOUBLE_EQ(hi, 5e4 * 0.004 * 50e3);
}

std::string field_of(const std::vector<ParamDef>& defs) {
  return voidspan::test::thrown_field<CalibInputError>([&] { ParamSpace s(defs); });
}

TEST(ParamSpace, InvalidDefinitionsNameTheField) {
  auto inverted = default_dem_params(0.01, 10e3);
  std::swap(inverted[0].lower, inverted[0].upper);
  EXPECT_EQ(field_of(inverted), "parameters.k_n.bounds");
  auto negative = default_dem_params(0.01, 10e3);
  negative[1].lower = -0.1;
  EXPECT_EQ(field_of(negative), "parameters.kt_over_kn.bounds");
  auto all_fixed = default_dem_params(0.01, 10e3);
  for (auto& d : all_fixed) d.fixed = 1.0;
  EXPECT_EQ(field_of(all_fixed), "parameters");
  auto twice = default_dem_params(0.01, 10e3);
  twice[2].name = "k_n";
  EXPECT_EQ(field_of(twice), "parameters.k_n");
  EXPECT_THROW(k_n_bounds_from_kappa(1e3, 1e5, 0.0, 1e4), CalibInputError);
}

}  // namespace
}  // namespace voidspan::calib
