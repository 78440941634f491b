// run_design: dispatch, regimes reported through the public API, factored loads,
// assumption strings and input validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "analytical/design.h"
#include "analytical/terzaghi.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

using test::kRoundoff;

bool mentions(const DesignResult& r, const std::string& word) {
  return std::any_of(r.assumptions.begin(), r.assumptions.end(),
                     [&](const std::string& a) { return a.find(word) != std::string::npos; });
}

TEST(RunDesign, EveryRegimeThroughThePublicApi) {
  DesignInput in = test::worked_case();
  in.interfaces.mobilisation_displacement_m = 0.05;
  EXPECT_EQ(run_design(in).left.regime, Regime::elastic);
  in = test::worked_case();
  EXPECT_EQ(run_design(in).left.regime, Regime::elasto_plastic);
  in.anchorage.left_length_m = 1.0;
  const DesignResult s = run_design(in);
  EXPECT_EQ(s.status, Status::ok_with_sliding);
  EXPECT_EQ(s.left.regime, Regime::sliding);
  EXPECT_GT(s.left.sliding_m, 0.0);
  EXPECT_NEAR(s.left.edge_displacement_m - s.left.sliding_m,
              0.005 + s.tau_max_Pa * 1.0 / (2.0 * 1.1e6), kRoundoff);  // U at capacity + slip
  EXPECT_FALSE(s.status_reason.empty());
  in.anchorage.left_length_m = 0.2;
  DesignResult f;
  ASSERT_NO_THROW(f = run_design(in));
  EXPECT_EQ(f.status, Status::anchorage_failure);
  EXPECT_FALSE(f.status_reason.empty());
  const auto pull = std::find_if(f.checks.begin(), f.checks.end(), [](const CheckResult& c) { return c.name == "pullout_left"; });
  ASSERT_NE(pull, f.checks.end());
  EXPECT_FALSE(pull->passed);
  EXPECT_EQ(f.checks.size(), 1u);  // no rupture / settlement check without equilibrium
  // Demand = T_A of the same design with unlimited anchorages (right side already infinite).
  DesignInput unlimited = in;
  unlimited.anchorage.left_length_m.reset();
  EXPECT_DOUBLE_EQ(pull->value, run_design(unlimited).T_anchor_N_per_m);
  EXPECT_LT(f.left.pullout_safety_factor, 1.0);
  // Capacity reachable, but only with a rigid slip longer than the anchorage: pulled out.
  in.anchorage.left_length_m = 0.4;
  const DesignResult p = run_design(in);
  EXPECT_EQ(p.status, Status::anchorage_failure);
  EXPECT_NE(p.status_reason.find("pulled out"), std::string::npos);
  ASSERT_EQ(p.checks.size(), 1u);
  EXPECT_FALSE(p.checks[0].passed);
}

TEST(RunDesign, LoadFactorsApplyToGammaAndSurcharge) {
  DesignInput in = test::worked_case();
  in.fill.surcharge_Pa = 10e3;
  in.checks.load_factor_fill = 1.3;
  in.checks.load_factor_surcharge = 1.5;
  const DesignResult r = run_design(in);
  EXPECT_NEAR(r.q0_Pa / (1.3 * 8500.0 + 1.5 * 10e3), 1.0, kRoundoff);
  TerzaghiInput t;
  t.friction_angle_rad = in.fill.friction_angle_rad;
  t.unit_weight_N_per_m3 = 1.3 * 17e3;
  t.surcharge_Pa = 15e3;
  EXPECT_DOUBLE_EQ(r.q_Pa, terzaghi_load(t).q_Pa);
  EXPECT_TRUE(mentions(r, "f_fs = 1.3"));
}

TEST(RunDesign, CircularCavityUsesAxisymmetricLoadAndStripMembrane) {
  DesignInput in = test::worked_case();
  in.cavity.shape = CavityShape::circular;
  const DesignResult r = run_design(in);
  EXPECT_NEAR(r.q_Pa / 1e3, 5.4509, 0.5e-4);  // §1 table (axisymmetric, K = 1): half a unit of the last digit
  EXPECT_TRUE(mentions(r, "plane-strain strip"));
  EXPECT_TRUE(mentions(r, "axisymmetric"));
}

TEST(RunDesign, AssumptionsStateTheSwitches) {
  DesignInput in = test::worked_case();
  in.options.edge_friction = EdgeFriction::both;
  in.options.cavity_strain = CavityStrain::uniform_TH;
  in.options.settlement_rule = SettlementRule::plane_uniform;
  in.arching.k_rule = KRule::jaky;
  const DesignResult r = run_design(in);
  for (const char* w : {"both", "uniform_TH", "plane_uniform", "jaky", "Gauss-Legendre", "U0"})
    EXPECT_TRUE(mentions(r, w)) << w;
  EXPECT_NEAR(r.edge_friction_coefficient, std::tan(in.interfaces.upper_friction_angle_rad) +
                                               std::tan(in.interfaces.lower_friction_angle_rad), kRoundoff);
  EXPECT_EQ(r.surface_settlement_m, r.settlement_plane_uniform_m);
}

TEST(RunDesign, EdgeFrictionLowersAnchorTension) {
  DesignInput in = test::worked_case();
  in.options.edge_friction = EdgeFriction::none;
  const DesignResult none = run_design(in);
  EXPECT_DOUBLE_EQ(none.T_anchor_N_per_m, none.T_max_N_per_m);
  in.options.edge_friction = EdgeFriction::value;
  in.options.edge_friction_value = 0.3;
  const DesignResult v = run_design(in);
  EXPECT_NEAR(v.T_anchor_N_per_m / v.T_max_N_per_m, std::exp(-0.3 * v.edge_angle_rad), kRoundoff);
}

TEST(RunDesign, MethodsBracketBrianconVillard) {
  // §12: fixed ends give a higher T_max and a smaller sag than BV.
  DesignInput in = test::worked_case();
  const DesignResult bv = run_design(in);
  in.method = Method::fixed_ends;
  const DesignResult fe = run_design(in);
  EXPECT_GT(fe.T_max_N_per_m, bv.T_max_N_per_m);
  EXPECT_LT(fe.sag_m, bv.sag_m);
  EXPECT_EQ(fe.method, Method::fixed_ends);
}

TEST(RunDesign, InvalidInputThrows) {
  auto bad = [](void (*edit)(DesignInput&)) {
    DesignInput in = test::worked_case();
    edit(in);
    return in;
  };
  EXPECT_THROW(run_design(bad([](DesignInput& i) { i.cavity.width_m = 0.0; })), std::invalid_argument);
  EXPECT_THROW(run_design(bad([](DesignInput& i) { i.fill.friction_angle_rad = 2.0; })), std::invalid_argument);
  EXPECT_THROW(run_design(bad([](DesignInput& i) { i.fill.expansion_coefficient = 0.9; })), std::invalid_argument);
  EXPECT_THROW(run_design(bad([](DesignInput& i) { i.interfaces.mobilisation_displacement_m = 0.0; })),
               std::invalid_argument);
  EXPECT_THROW(run_design(bad([](DesignInput& i) { i.anchorage.left_length_m = -1.0; })), std::invalid_argument);
  EXPECT_THROW(run_design(bad([](DesignInput& i) { i.options.quadrature_points = 0; })), std::invalid_argument);
  EXPECT_THROW(run_design(bad([](DesignInput& i) { i.method = Method::rafael_inverse; })), std::invalid_argument);
}

TEST(RunDesign, GiroudTooSoftIsReportedNotThrown) {
  DesignInput in = test::worked_case(Method::giroud);
  in.sheet.stiffness_N_per_m = 1e3;  // J (pi/2 - 1) < p b / 2: not even a semicircle holds
  const DesignResult r = run_design(in);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, Status::no_solution);
  EXPECT_FALSE(r.status_reason.empty());
}

}  // namespace
}  // namespace voidspan::analytical
