// Targets: the noise-normalised objective and input errors.
#include <gtest/gtest.h>

#include "calibration/errors.h"
#include "calibration/targets.h"
#include "thrown_error.h"

namespace voidspan::calib {
namespace {

TEST(Targets, ObjectiveNormalisesByTargetAndSeedVariance) {
  const TargetSet t({{"phi_peak", 0.8, 0.01, 2.0}, {"nu", 0.25, 0.02, 1.0}});
  const std::vector<double> sigma{0.02, 0.0};
  // J = 2 (0.83 - 0.8)^2 / (0.01^2 + 0.02^2 / 4) + (0.21 - 0.25)^2 / 0.02^2
  const double expected = 2.0 * 0.03 * 0.03 / (1e-4 + 4e-4 / 4) + 0.04 * 0.04 / 4e-4;
  EXPECT_NEAR(t.objective({0.83, 0.21}, sigma, 4), expected, 1e-12 * expected);
  EXPECT_DOUBLE_EQ(t.weight_sum(), 3.0);
  EXPECT_TRUE(t.uses("nu"));
  EXPECT_FALSE(t.uses("E50"));
}

TEST(Targets, ExtractNeedsEveryTarget) {
  const TargetSet t({{"phi_peak", 0.8, 0.01, 1.0}, {"phi_residual", 0.6, 0.01, 1.0}});
  EXPECT_FALSE(t.extract({{"phi_peak", 0.7}}).has_value());
  const auto y = t.extract({{"phi_residual", 0.5}, {"phi_peak", 0.7}, {"E50", 1e7}});
  ASSERT_TRUE(y.has_value());
  EXPECT_EQ(*y, (std::vector<double>{0.7, 0.5}));
}

std::string field_of(const std::vector<TargetDef>& defs) {
  return voidspan::test::thrown_field<CalibInputError>([&] { TargetSet t(defs); });
}

TEST(Targets, InvalidTargetsNameTheField) {
  EXPECT_EQ(field_of({{"phi_peak", 0.8, 0.0, 1.0}}), "targets.phi_peak.tolerance");
  EXPECT_EQ(field_of({{"phi_peak", 0.8, -1.0, 1.0}}), "targets.phi_peak.tolerance");
  EXPECT_EQ(field_of({{"nu", 0.2, 0.01, 0.0}}), "targets.nu.weight");
  EXPECT_EQ(field_of({{"phi_peek", 0.8, 0.01, 1.0}}), "targets.phi_peek");
  EXPECT_EQ(field_of({{"nu", 0.2, 0.01, 1.0}, {"nu", 0.3, 0.01, 1.0}}), "targets.nu");
  EXPECT_EQ(field_of({}), "targets");
}

}  // namespace
}  // namespace voidspan::calib
