// The tables of analytical-methods.md: §1 (Terzaghi q), §3 (BS 8006), §5 (RAFAEL).
// Tolerance: half a unit of the last tabulated digit (see worked_case_test.cpp).
#include <gtest/gtest.h>

#include "analytical/bs8006.h"
#include "analytical/design.h"
#include "analytical/terzaghi.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

using test::deg;
using test::half_ulp_rel;
using test::rel;

constexpr double kRoundingSlack = 1.0 + 1e-9;

#define EXPECT_DIGITS(computed, tabulated, digits) \
  EXPECT_LE(rel((computed), (tabulated)), half_ulp_rel((tabulated), (digits)) * kRoundingSlack) \
      << #computed << " = " << (computed) << " vs " << (tabulated)

struct QRow {
  KRule rule;
  double K;       // tabulated K (5 significant digits)
  double strip;   // kPa, B = 2 m
  double circle;  // kPa, D = 2 m
};

class TerzaghiTable : public ::testing::TestWithParam<QRow> {};

TEST_P(TerzaghiTable, QMatchesSection1) {
  const QRow row = GetParam();
  TerzaghiInput in;
  in.width_m = 2.0;
  in.height_m = 0.5;
  in.unit_weight_N_per_m3 = 17e3;
  in.friction_angle_rad = deg(44.0);
  in.k_rule = row.rule;
  const TerzaghiResult s = terzaghi_load(in);
  if (row.rule != KRule::one) {
    EXPECT_DIGITS(s.K, row.K, 5);
  }
  EXPECT_DIGITS(s.q_Pa / 1e3, row.strip, 5);
  in.shape = CavityShape::circular;
  EXPECT_DIGITS(terzaghi_load(in).q_Pa / 1e3, row.circle, 5);
}

INSTANTIATE_TEST_SUITE_P(Section1, TerzaghiTable,
                         ::testing::Values(QRow{KRule::one, 1.0, 6.7419, 5.4509},
                                           QRow{KRule::rankine_active, 0.18018, 8.1408, 7.8016},
                                           QRow{KRule::jaky, 0.30534, 7.9031, 7.3614},
                                           QRow{KRule::krynine, 0.34903, 7.8224, 7.2158}));

TEST(TerzaghiTable, NoArchingAndSurcharge) {
  TerzaghiInput in;
  in.friction_angle_rad = deg(44.0);
  in.model = ArchingModel::none;
  EXPECT_DOUBLE_EQ(terzaghi_load(in).q_Pa, 8500.0);
  in.model = ArchingModel::terzaghi;
  in.surcharge_Pa = 10e3;
  EXPECT_DIGITS(terzaghi_load(in).q_Pa / 1e3, 12.912, 5);
}

struct BsRow {
  double factor, w_T_kPa, strain, T_kN, y, T3_kN, T5_kN;
};

class Bs8006Table : public ::testing::TestWithParam<BsRow> {};

// §3 table: D = 2, H = 0.5, gamma = 17, lambda = 1, J = 1100 kN/m, through run_design so
// that the load factor is applied to gamma as ChecksDef prescribes.
TEST_P(Bs8006Table, MatchesSection3) {
  const BsRow row = GetParam();
  DesignInput in = test::worked_case(Method::bs8006);
  in.checks.load_factor_fill = row.factor;
  const DesignResult r = run_design(in);
  EXPECT_DIGITS(r.q_Pa / 1e3, row.w_T_kPa, 4);
  EXPECT_DIGITS(r.strain_max, row.strain, 5);
  EXPECT_DIGITS(r.T_max_N_per_m / 1e3, row.T_kN, 5);
  EXPECT_DIGITS(r.sag_m, row.y, 5);
  EXPECT_DIGITS(bs8006_tension(1.0, r.q_Pa, 2.0, 0.03) / 1e3, row.T3_kN, 5);
  EXPECT_DIGITS(bs8006_tension(1.0, r.q_Pa, 2.0, 0.05) / 1e3, row.T5_kN, 5);
  ASSERT_TRUE(r.bond_length_m.has_value());
  // With unit factors L_b = T / tau_max: the rigid-plastic length that carries T.
  EXPECT_NEAR(*r.bond_length_m * r.tau_max_Pa / r.T_max_N_per_m, 1.0, test::kRoundoff);
}

INSTANTIATE_TEST_SUITE_P(Section3, Bs8006Table,
                         ::testing::Values(BsRow{1.0, 8.5, 0.022434, 24.678, 0.18344, 21.763, 17.694},
                                           BsRow{1.3, 11.05, 0.026933, 29.626, 0.20100, 28.292, 23.002}));

struct RafaelRow {
  CavityShape shape;
  double f, strain, T_kN, J_kN;
  int strain_digits;
};

class RafaelTable : public ::testing::TestWithParam<RafaelRow> {};

// §5 table: D = 2, H = 0.5, gamma = 17, Ce = 1.05, d_s = 0.05 m, q = gamma H.
TEST_P(RafaelTable, MatchesSection5) {
  const RafaelRow row = GetParam();
  DesignInput in = test::worked_case(Method::rafael_inverse);
  in.cavity.shape = row.shape;
  in.checks.allowed_settlement_m = 0.05;
  const DesignResult r = run_design(in);
  EXPECT_DOUBLE_EQ(r.q_Pa, 8500.0);
  EXPECT_NEAR(r.sag_m, row.f, test::kRoundoff);  // exact decimal: f = d_s + c H (Ce - 1)
  EXPECT_DIGITS(r.strain_max, row.strain, row.strain_digits);
  EXPECT_DIGITS(r.T_max_N_per_m / 1e3, row.T_kN, 4);
  ASSERT_TRUE(r.required_stiffness_N_per_m.has_value());
  EXPECT_DIGITS(*r.required_stiffness_N_per_m / 1e3, row.J_kN, 4);
  EXPECT_NEAR(r.surface_settlement_m, 0.05, test::kRoundoff);  // the inverse returns its input
}

INSTANTIATE_TEST_SUITE_P(Section5, RafaelTable,
                         ::testing::Values(RafaelRow{CavityShape::circular, 0.100, 0.00667, 43.34, 6501, 3},
                                           RafaelRow{CavityShape::strip, 0.0875, 0.00510, 49.31, 9661, 3}));

}  // namespace
}  // namespace voidspan::analytical
