// Stiffness mapping and validation of fibre groups (physics.md decision 3, fem-dem §1.6).
#include "dem_fem/sheet/fibre_families.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "unit/sheet/sheet_error_message.h"
#include "validation/sheet/sheet_test_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

constexpr double kRoundOff = 1e-12;  // relative, a few flops on O(1) numbers

TEST(FibreFamilies, PlaneStrainMappingIsIsotropicForThreeOrMoreOrientations) {
  for (int n = 3; n <= 12; ++n) {
    const auto f = resolve_fibre_families({group(n, 25e3)});
    ASSERT_EQ(f.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(f[0].stiffness_N_per_m, 25e3 / (3.0 * n / 8.0)) << n;  // J_f = J / (3N/8)
    for (double phi : {0.0, 10.0, 33.3, 90.0, 137.0})
      EXPECT_NEAR(plane_strain_stiffness(f, phi), 25e3, kRoundOff * 25e3) << n << " " << phi;
  }
  EXPECT_NEAR(resolve_fibre_families({group(8, 25e3)})[0].stiffness_N_per_m, 8333.333333333, 1e-6);
}

TEST(FibreFamilies, OneAndTwoOrientationsAndPerOrientation) {
  EXPECT_EQ(resolve_fibre_families({group(1, 1.1e6)})[0].stiffness_N_per_m, 1.1e6);
  const auto two = resolve_fibre_families({group(2, 50e3)});  // 0 / 90 deg grid
  EXPECT_EQ(two[0].stiffness_N_per_m, 50e3);
  EXPECT_EQ(two[1].orientation_deg, 90.0);
  EXPECT_EQ(resolve_fibre_families({group(8, 25e3, StiffnessMeaning::per_orientation)})[3].stiffness_N_per_m, 25e3);
  // Interpretation 3 of fem-dem §1.6: 25 kN/m per orientation -> 75 kN/m plane strain.
  EXPECT_NEAR(plane_strain_stiffness(resolve_fibre_families({group(8, 25e3, StiffnessMeaning::per_orientation)}), 90),
              75e3, kRoundOff * 75e3);
}

TEST(FibreFamilies, OrientationsAreTakenModulo180) {
  FibreGroupDef g = group(0, 25e3);
  g.orientations_deg = {190.0, -80.0, 45.0};
  const auto f = resolve_fibre_families({g});
  EXPECT_NEAR(f[0].orientation_deg, 10.0, 1e-12);
  EXPECT_NEAR(f[1].orientation_deg, 100.0, 1e-12);
  // An explicit equally spaced list maps like the count (up to the cos^4 sum's round-off).
  FibreGroupDef e = group(0, 25e3);
  for (int k = 0; k < 8; ++k) e.orientations_deg.push_back(22.5 * k);
  EXPECT_NEAR(resolve_fibre_families({e})[0].stiffness_N_per_m, 25e3 / 3, kRoundOff * 25e3);
  // start_deg rotates the set.
  FibreGroupDef s = group(4, 25e3);
  s.start_deg = 170.0;
  EXPECT_NEAR(resolve_fibre_families({s})[1].orientation_deg, 35.0, 1e-12);
}

TEST(FibreFamilies, DirectionsSpreadOver360AreAnInputError) {
  FibreGroupDef g = group(0, 25e3);
  for (int k = 0; k < 8; ++k) g.orientations_deg.push_back(45.0 * k);  // 0..315: 4 orientations twice
  const std::string msg = sheet_error([&] { resolve_fibre_families({group(1, 1e6), g}); });
  EXPECT_NE(msg.find("fibres[1].orientations_deg[4]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("modulo 180"), std::string::npos) << msg;
  // Across groups a shared orientation is fine (yarns along the 0 deg family).
  EXPECT_EQ(resolve_fibre_families({group(8, 25e3), group(1, 1.1e6)}).size(), 9u);
}

TEST(FibreFamilies, FieldErrorsNameTheField) {
  EXPECT_NE(sheet_error([] { resolve_fibre_families({}); }).find("fibres"), std::string::npos);
  EXPECT_NE(sheet_error([] { resolve_fibre_families({group(0, 1e3)}); }).find("fibres[0].count"), std::string::npos);
  EXPECT_NE(sheet_error([] {
              resolve_fibre_families({group(8, 1e3), group(1, -5)});
            }).find("fibres[1].stiffness_N_per_m"),
            std::string::npos);
  FibreGroupDef c = group(8, 1e3);
  c.compression_ratio = 2;
  EXPECT_NE(sheet_error([&] { resolve_fibre_families({c}); }).find("fibres[0].compression_ratio"), std::string::npos);
  FibreGroupDef b = group(8, 1e3);
  b.strength_N_per_m = 0.0;
  EXPECT_NE(sheet_error([&] { resolve_fibre_families({b}); }).find("fibres[0].strength_N_per_m"), std::string::npos);
  b.strength_N_per_m.reset();
  b.strain_at_break = -0.1;
  EXPECT_NE(sheet_error([&] { resolve_fibre_families({b}); }).find("fibres[0].strain_at_break"), std::string::npos);
}

TEST(FibreFamilies, LawParametersAreCarried) {
  FibreGroupDef g = group(8, 24e3);
  g.compression_ratio = 1e-3;
  g.strength_N_per_m = 125e3;
  g.strain_at_break = 0.12;
  const auto f = resolve_fibre_families({g});
  EXPECT_EQ(f[2].compression_stiffness_N_per_m, 1e-3 * 8e3);
  EXPECT_EQ(f[2].strength_N_per_m, 125e3);
  EXPECT_EQ(f[2].strain_at_break, 0.12);
  EXPECT_TRUE(std::isinf(resolve_fibre_families({group(1, 1e3)})[0].strain_at_break));
}

}  // namespace
}  // namespace voidspan::dem
