// §6.3 items 5-6: the closed-form anchorage solutions against shooting on
// J u'' = tau(u) with GSL's rk8pd (numerical_routes.h), every regime and length.
#include <ostream>
#include <gtest/gtest.h>

#include <array>

#include "analytical/anchorage.h"
#include "numerical_routes.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

using numerical::kOdeTol;

struct Case {
  const char* name;
  double T_A;
  std::optional<double> length;
  Regime regime;
};
// Name the case in test listings instead of dumping its bytes.
inline void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }


// Worked-case interface: J = 1100 kN/m, tau_max = 8.871 kPa, U0 = 5 mm, T_p = 6.985 kN/m.
constexpr double kJ = 1.1e6, kTau = 8871.09238, kU0 = 0.005;

class AnchorageVsOde : public ::testing::TestWithParam<Case> {};

TEST_P(AnchorageVsOde, ClosedFormMatchesShooting) {
  const Case c = GetParam();
  const AnchorageParams p{kJ, kTau, kU0, c.length};
  const AnchorageResult r = anchorage_response(p, c.T_A);
  ASSERT_EQ(r.regime, c.regime);
  const numerical::FrictionLaw law{kJ, kTau, kU0};
  const numerical::ShotAnchorage shot = numerical::shoot(law, c.T_A, c.length);
  EXPECT_NEAR(r.U / shot.U, 1.0, kOdeTol) << "edge displacement U";
  if (c.length) {
    EXPECT_NEAR(r.u_end / shot.u_end, 1.0, kOdeTol) << "free-end displacement";
  }
  // Profile inside the plastic zone, at its end, in the elastic zone and at the 1 % point.
  const double extent = c.length ? *c.length : r.decay_length;
  for (double X : {0.25 * r.plastic_length, r.plastic_length, 0.5 * (r.plastic_length + extent),
                   r.decay_length}) {
    const AnchoragePoint a = anchorage_state_at(p, r, X);
    const std::array<double, 2> n = numerical::shot_state_at(law, shot, X);
    EXPECT_NEAR(a.T / n[0], 1.0, kOdeTol) << "T at X = " << X;
    EXPECT_NEAR(a.u / n[1], 1.0, kOdeTol) << "u at X = " << X;
  }
  // The 1 % distance: the numerical tension there is 1 % of T_A.
  EXPECT_NEAR(numerical::shot_state_at(law, shot, r.decay_length)[0] / (0.01 * c.T_A), 1.0, kOdeTol);
  if (r.regime == Regime::elasto_plastic) {
    // End of the plastic zone: u = U0 (u crosses the kink of tau exactly at s_p).
    EXPECT_NEAR(numerical::shot_state_at(law, shot, r.plastic_length)[1] / kU0, 1.0, kOdeTol);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllRegimes, AnchorageVsOde,
    ::testing::Values(Case{"finite_elastic", 3000.0, 3.0, Regime::elastic},
                      Case{"finite_short_elastic", 2000.0, 0.5, Regime::elastic},
                      Case{"finite_elasto_plastic_worked", 14496.9394, 3.0, Regime::elasto_plastic},
                      Case{"finite_near_capacity", 0.999 * kTau * 3.0, 3.0, Regime::elasto_plastic},
                      Case{"infinite_elastic", 3000.0, std::nullopt, Regime::elastic},
                      Case{"infinite_plastic_worked", 14496.9394, std::nullopt, Regime::elasto_plastic},
                      Case{"infinite_very_plastic", 200.0 * 6985.05606, std::nullopt, Regime::elasto_plastic}),
    [](const auto& info) { return std::string(info.param.name); });

// §6.3 item 6: at and beyond capacity the state is the fully mobilised one.
TEST(AnchorageCapacity, SlidingStateIsTheFullyPlasticState) {
  const double LG = 1.5;
  const AnchorageParams p{kJ, kTau, kU0, LG};
  const AnchorageResult r = anchorage_response(p, 2.0 * kTau * LG);
  EXPECT_EQ(r.regime, Regime::sliding);
  EXPECT_DOUBLE_EQ(r.T_A, kTau * LG);
  EXPECT_NEAR(r.U / (kU0 + kTau * LG * LG / (2.0 * kJ)), 1.0, test::kRoundoff);
  EXPECT_NEAR(r.u_end / kU0, 1.0, test::kRoundoff);
  EXPECT_DOUBLE_EQ(r.plastic_length, LG);
  // Continuity across the elasto-plastic / sliding boundary. Near capacity
  // T_cap - T_A ~ tau lambda^2 L_e^3 / 3 and U_cap - U ~ tau L_e^2 / (2J), so a relative
  // step of 1e-15 in T_A moves U by ~1e-10 relative (cube-root sensitivity, not error).
  const AnchorageResult below = anchorage_response(p, kTau * LG * (1.0 - 1e-15));
  EXPECT_EQ(below.regime, Regime::elasto_plastic);
  EXPECT_NEAR(below.U / r.U, 1.0, kOdeTol);
}

// Elastic / elasto-plastic boundary T_A = T_p tanh(lambda LG): U is continuous.
TEST(AnchorageCapacity, ContinuousAtTheElasticLimit) {
  const AnchorageParams p{kJ, kTau, kU0, 3.0};
  const AnchorageResult r0 = anchorage_response(p, 1.0);
  const double T_el = r0.T_p * std::tanh(r0.lambda * 3.0);
  const AnchorageResult a = anchorage_response(p, T_el * (1.0 - 1e-13));
  const AnchorageResult b = anchorage_response(p, T_el * (1.0 + 1e-13));
  EXPECT_EQ(a.regime, Regime::elastic);
  EXPECT_EQ(b.regime, Regime::elasto_plastic);
  EXPECT_NEAR(a.U / b.U, 1.0, test::kSolved);  // 2e-13 apart in T_A
}

}  // namespace
}  // namespace voidspan::analytical
