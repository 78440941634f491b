// Small pure functions: Terzaghi with cohesion, settlement rules and their inverse,
// Giroud circular void, BS 8006 circular settlement, anchorage decay in the plastic zone.
#include <gtest/gtest.h>

#include "analytical/anchorage.h"
#include "analytical/design.h"
#include "analytical/giroud.h"
#include "analytical/membrane_circular.h"
#include "analytical/settlement.h"
#include "analytical/terzaghi.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

using test::kRoundoff;
using test::kSolved;

// Algebraic identities: only rounding separates the two sides.
constexpr double kIdentityTol = 1e-14;

TEST(Terzaghi, CohesionReducesTheLoadAndIsClamped) {
  TerzaghiInput in;
  in.friction_angle_rad = test::deg(44.0);
  const double q0 = terzaghi_load(in).q_Pa;
  in.cohesion_Pa = 1e3;  // gamma_eff = 17 - 2*1/2 = 16 kN/m3 over the lever B = 2 m
  EXPECT_NEAR(terzaghi_load(in).q_Pa / q0, 16.0 / 17.0, kIdentityTol);
  in.cohesion_Pa = 20e3;  // gamma_eff < 0: the column hangs, q = 0 reported as clamped
  const TerzaghiResult r = terzaghi_load(in);
  EXPECT_EQ(r.q_Pa, 0.0);
  EXPECT_TRUE(r.clamped);
  // Axisymmetric lever is r = D/2: the same load as a strip of width D/2.
  TerzaghiInput c;
  c.friction_angle_rad = test::deg(44.0);
  c.shape = CavityShape::circular;
  c.width_m = 4.0;
  TerzaghiInput s = c;
  s.shape = CavityShape::strip;
  s.width_m = 2.0;
  EXPECT_DOUBLE_EQ(terzaghi_load(c).q_Pa, terzaghi_load(s).q_Pa);
}

TEST(Settlement, RulesAndInverses) {
  const double f = 0.3, H = 1.2, Ce = 1.04;
  for (SettlementRule rule : {SettlementRule::plane_parabolic, SettlementRule::axisym_parabolic,
                              SettlementRule::plane_uniform}) {
    const double ds = surface_settlement(rule, f, H, Ce).selected;
    EXPECT_NEAR(sag_for_settlement(rule, ds, H, Ce), f, kIdentityTol);
  }
  const SettlementResult s = surface_settlement(SettlementRule::plane_parabolic, f, H, 1.0);
  EXPECT_DOUBLE_EQ(s.plane_parabolic, f);  // no bulking: the surface follows the sheet
  EXPECT_DOUBLE_EQ(s.axisym_parabolic, f);
  EXPECT_NEAR(s.plane_uniform, 2.0 * f / 3.0, kIdentityTol);
}

TEST(Giroud, SelfConsistentStripAndCircle) {
  for (CavityShape shape : {CavityShape::strip, CavityShape::circular}) {
    const GiroudInput in{shape, 2.0, 6741.88, 1.1e6};
    const GiroudResult r = giroud_design(in);
    ASSERT_TRUE(r.solved);
    EXPECT_NEAR(r.tension_N_per_m / (in.stiffness_N_per_m * r.strain), 1.0, kSolved);  // T = J eps
    EXPECT_NEAR(r.strain, giroud_strain(r.sag_m / 2.0), kIdentityTol);
    EXPECT_DOUBLE_EQ(r.lever_m, shape == CavityShape::strip ? 2.0 : 1.0);
  }
  // Half the lever (circle) carries the pressure with less sag.
  EXPECT_LT(giroud_design({CavityShape::circular, 2.0, 6741.88, 1.1e6}).sag_m,
            giroud_design({CavityShape::strip, 2.0, 6741.88, 1.1e6}).sag_m);
}

TEST(Bs8006, CircularSettlementUsesSquaredWidthRatio) {
  DesignInput in = test::worked_case(Method::bs8006);
  in.cavity.shape = CavityShape::circular;
  in.checks.draw_angle_rad = test::deg(20.0);
  const DesignResult r = run_design(in);
  const double ratio = 2.0 / (2.0 + 2.0 * 0.5 * std::tan(test::deg(20.0)));
  EXPECT_NEAR(r.surface_settlement_m, r.sag_m * ratio * ratio, kIdentityTol);
  EXPECT_DOUBLE_EQ(r.q_Pa, 8500.0);  // BS 8006 ignores arching
}

// When T_A > 100 T_p the 1 % point lies inside the plastic zone: X = 0.99 T_A / tau_max.
TEST(Anchorage, DecayInsideThePlasticZone) {
  const AnchorageParams p{1.1e6, 8871.09238, 0.005, std::nullopt};
  const AnchorageResult r = anchorage_response(p, 200.0 * 6985.05606);
  EXPECT_NEAR(r.decay_length / (0.99 * r.T_A / p.tau_max_Pa), 1.0, kRoundoff);
  EXPECT_NEAR(anchorage_state_at(p, r, r.decay_length).T / (0.01 * r.T_A), 1.0, kSolved);
}

}  // namespace
}  // namespace voidspan::analytical

namespace voidspan::analytical {
namespace {

// Cohesion can carry the whole column (q = 0): every method returns a flat sheet.
TEST(ZeroLoad, FlatSheetNotAFailure) {
  for (Method m : {Method::briancon_villard, Method::fixed_ends, Method::giroud}) {
    DesignInput in = test::worked_case(m);
    in.fill.cohesion_Pa = 20e3;
    const DesignResult r = run_design(in);
    EXPECT_EQ(r.q_Pa, 0.0);
    EXPECT_EQ(r.status, Status::ok) << to_string(m);
    EXPECT_TRUE(r.converged) << to_string(m);
    EXPECT_EQ(r.sag_m, 0.0) << to_string(m);
    EXPECT_EQ(r.T_max_N_per_m, 0.0) << to_string(m);
  }
}

}  // namespace
}  // namespace voidspan::analytical
