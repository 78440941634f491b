// Issue 15 through the public API, where the config's upper bounds do not apply:
// extreme lengths stay bounded in time and memory (finding 1), a sag more than filled
// by the bulked soil settles 0 (finding 2), a method without a solution never reads as
// a passing design (finding 6), and outputs that do not apply are NaN (finding 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "analytical/design.h"
#include "analytical/profile.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

using test::kRoundoff;

constexpr Method kMethods[] = {Method::briancon_villard, Method::fixed_ends, Method::giroud, Method::bs8006,
                               Method::rafael_inverse};

bool mentions(const DesignResult& r, const std::string& words) {
  return std::any_of(r.assumptions.begin(), r.assumptions.end(),
                     [&](const std::string& a) { return a.find(words) != std::string::npos; });
}

/// The worked case as run by `method` (RAFAEL needs an allowed settlement).
DesignInput case_for(Method method) {
  DesignInput in = test::worked_case(method);
  in.checks.allowed_settlement_m = 0.05;
  return in;
}

double seconds_of(const DesignInput& in, DesignResult& out) {
  const auto t0 = std::chrono::steady_clock::now();
  out = run_design(in);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Finding 1: the profiles had one point per step over every anchorage and the cavity,
// so a 1e7 m anchorage took 37 s and 4.7 GB. Each case below now designs in well under
// a millisecond to a few tens of ms (the cavity of 9.2e18 m is drawn with 10001
// points); 0.5 s leaves room for a loaded machine and still catches any length-
// proportional cost, which would take minutes.
TEST(Bounded, ExtremeLengthsDesignQuicklyWithABoundedProfile) {
  struct Edit {
    const char* what;
    void (*apply)(DesignInput&);
  };
  const Edit edits[] = {
      {"right 1e7", [](DesignInput& i) { i.anchorage.right_length_m = 1e7; }},
      {"right 1e8", [](DesignInput& i) { i.anchorage.right_length_m = 1e8; }},
      {"right 1e12", [](DesignInput& i) { i.anchorage.right_length_m = 1e12; }},
      {"left 1e9", [](DesignInput& i) { i.anchorage.left_length_m = 1e9; }},
      {"cavity 9.2e18", [](DesignInput& i) { i.cavity.width_m = 9.2e18; }},
      {"step 1e-300", [](DesignInput& i) { i.options.profile_step_m = 1e-300; }},
  };
  const std::size_t max_points = 3 * (kMaxProfileIntervals + 1) + 2;  // three segments, two free ends
  for (Method m : kMethods) {
    for (const Edit& e : edits) {
      DesignInput in = case_for(m);
      in.anchorage.left_length_m = 0.6;  // short_anchorage_sliding_design.json
      in.anchorage.right_length_m = 1.0;
      e.apply(in);
      DesignResult r;
      EXPECT_LT(seconds_of(in, r), 0.5) << to_string(m) << ", " << e.what;
      EXPECT_LE(r.profile.x_m.size(), max_points) << to_string(m) << ", " << e.what;
      if (has_equilibrium(r.status)) {
        EXPECT_TRUE(std::isfinite(r.sag_m)) << to_string(m) << ", " << e.what;
      }
    }
  }
}

// A finite side too long to draw at every step is drawn where its tension has not
// decayed and then at its free end: the tension there is below 1 % of T_A, and the
// profile still ends on the free end.
TEST(Bounded, LongAnchorageDrawnToItsDecayAndFreeEnd) {
  DesignInput in = test::worked_case();
  in.anchorage.right_length_m = 1e7;
  const DesignResult r = run_design(in);
  ASSERT_EQ(r.status, Status::ok);
  const Profile& p = r.profile;
  ASSERT_GE(p.x_m.size(), 3u);
  EXPECT_DOUBLE_EQ(p.x_m.back(), 1.0 + 1e7);
  EXPECT_EQ(p.tension_N_per_m.back(), 0.0);  // free end
  const std::size_t last_drawn = p.x_m.size() - 2;
  EXPECT_NEAR(p.x_m[last_drawn], 1.0 + std::ceil(r.right.decay_length_m / 0.1) * 0.1, kRoundoff);
  EXPECT_LE(p.tension_N_per_m[last_drawn], 0.01 * r.T_anchor_N_per_m);
  EXPECT_TRUE(std::is_sorted(p.x_m.begin(), p.x_m.end()));
  EXPECT_TRUE(mentions(r, "the right anchorage, longer than 10000 steps"));
  // Within the bound a finite side is drawn at every step, as before.
  EXPECT_DOUBLE_EQ(p.x_m.front(), -4.0);
  EXPECT_FALSE(anchorage_drawn_to_decay(1000.0, 0.1));
  EXPECT_TRUE(anchorage_drawn_to_decay(1000.1, 0.1));
}

TEST(Bounded, GridPointsStayWithinTheBound) {
  std::vector<double> x;
  grid_points(2.0, 0.1, x);
  ASSERT_EQ(x.size(), 21u);
  EXPECT_DOUBLE_EQ(x[7], 7 * 0.1);  // unchanged spacing within the bound
  grid_points(9.2e18, 0.1, x);
  ASSERT_EQ(x.size(), kMaxProfileIntervals + 1);
  EXPECT_DOUBLE_EQ(x.back(), 9.2e18);
  EXPECT_DOUBLE_EQ(profile_spacing(9.2e18, 0.1), 9.2e14);
  for (double bad : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 0.0}) {
    grid_points(bad, 0.1, x);
    EXPECT_EQ(x.size(), 1u) << bad;
  }
  DesignInput in = case_for(Method::fixed_ends);
  in.cavity.width_m = 2000.0;
  EXPECT_TRUE(mentions(run_design(in), "cavity profile every 0.2 m instead of 0.1 m"));
}

// Finding 2: H = 2.6 m, Ce = 1.087 over L = 1.04 m: the bulked column more than fills the
// sag, and the balance f - 1.5 H (Ce - 1) is negative. d_s is 0, the raw balance is kept,
// and the settlement checks compare the clamped value.
TEST(Settlement, ExpansionFillingTheSagSettlesZero) {
  for (Method m : {Method::briancon_villard, Method::fixed_ends, Method::giroud}) {
    DesignInput in = case_for(m);
    in.fill.height_m = 2.6;
    in.fill.expansion_coefficient = 1.087;
    in.cavity.width_m = 1.04;
    in.checks.settlement_limit_m = 0.01;
    in.checks.settlement_ratio_limit = 0.01;
    const DesignResult r = run_design(in);
    ASSERT_TRUE(has_equilibrium(r.status)) << to_string(m);
    EXPECT_NEAR(r.surface_settlement_raw_m, r.sag_m - 1.5 * 2.6 * 0.087, kRoundoff) << to_string(m);
    EXPECT_LT(r.surface_settlement_raw_m, -0.2) << to_string(m);
    EXPECT_EQ(r.surface_settlement_m, 0.0) << to_string(m);
    for (double d : {r.settlement_plane_parabolic_m, r.settlement_axisym_parabolic_m, r.settlement_plane_uniform_m})
      EXPECT_EQ(d, 0.0) << to_string(m);
    EXPECT_NE(r.surface_settlement_note.find("fills the sag"), std::string::npos) << to_string(m);
    EXPECT_TRUE(mentions(r, "the expansion of the collapsed soil fills the sag")) << to_string(m);
    for (const CheckResult& c : r.checks) {
      if (c.name.rfind("settlement", 0) != 0) continue;
      EXPECT_EQ(c.value, 0.0) << c.name;
      EXPECT_TRUE(c.passed) << c.name;
      EXPECT_EQ(c.margin, 1.0) << c.name;
    }
  }
  // A sag larger than the bulking settles as before, with no note.
  const DesignResult paper = run_design(test::worked_case());
  EXPECT_EQ(paper.surface_settlement_m, paper.surface_settlement_raw_m);
  EXPECT_GT(paper.surface_settlement_m, 0.0);
  EXPECT_TRUE(paper.surface_settlement_note.empty());
}

/// Finding 6: a design without a solution has status no_solution, keeps every check,
/// and none passes.
void expect_no_solution(const DesignResult& r, const std::string& what) {
  EXPECT_EQ(r.status, Status::no_solution) << what;
  EXPECT_FALSE(has_equilibrium(r.status)) << what;
  EXPECT_FALSE(r.status_reason.empty()) << what;
  EXPECT_TRUE(mentions(r, "no solution (")) << what;
  EXPECT_TRUE(r.profile.x_m.empty()) << what;
  ASSERT_FALSE(r.checks.empty()) << what;
  for (const CheckResult& c : r.checks) {
    EXPECT_FALSE(c.passed) << what << ": " << c.name;
    EXPECT_TRUE(std::isnan(c.value)) << what << ": " << c.name;
  }
}

DesignInput checked(DesignInput in) {
  in.sheet.tensile_strength_N_per_m = 125e3;
  in.checks.strain_limit = 0.05;
  in.checks.settlement_limit_m = 0.5;
  return in;
}

// The case: J = 200 kN/m, L = 6 m, H = 3 m under the full overburden (q = 51 kPa
// with gamma = 17 kN/m3; the 88 kPa fails the same way). A semicircle carries at
// most p = 2 J (pi/2 - 1)/b = 38 kPa, so no arc exists; the sheet would fail.
TEST(NoSolution, GiroudWithoutAnArcUpToASemicircle) {
  DesignInput in = checked(case_for(Method::giroud));
  in.sheet.stiffness_N_per_m = 200e3;
  in.cavity.width_m = 6.0;
  in.fill.height_m = 3.0;
  in.arching.model = ArchingModel::none;
  const DesignResult r = run_design(in);
  EXPECT_NEAR(r.q_Pa, 51e3, 51e3 * kRoundoff);
  EXPECT_FALSE(r.converged);
  expect_no_solution(r, "giroud");
  EXPECT_NE(r.status_reason.find("semicircle"), std::string::npos);
  in.fill.surcharge_Pa = 37e3;  // 88 kPa
  expect_no_solution(run_design(in), "giroud, 88 kPa");
}

// fixed_ends, BS 8006 and Briançon-Villard always have a root in exact arithmetic; a
// sheet of J = 1e-300 N/m takes the bracket past the range of doubles, the one way left
// to reach their no-bracket paths. Briançon-Villard's used to say anchorage_failure.
TEST(NoSolution, EveryMethodsBracketFailure) {
  for (Method m : {Method::fixed_ends, Method::bs8006, Method::briancon_villard}) {
    DesignInput in = checked(case_for(m));
    in.sheet.stiffness_N_per_m = 1e-300;
    expect_no_solution(run_design(in), to_string(m));
  }
  // Briançon-Villard's pull-out checks fail too (finite left side).
  DesignInput in = checked(case_for(Method::briancon_villard));
  in.sheet.stiffness_N_per_m = 1e-300;
  const DesignResult r = run_design(in);
  EXPECT_TRUE(std::any_of(r.checks.begin(), r.checks.end(), [](const CheckResult& c) { return c.name == "pullout_left"; }));
}

// RAFAEL is closed-form: its only failure is a result that is not finite, here from an
// allowed settlement of 1e300 m (the config refuses more than 1000 m).
TEST(NoSolution, RafaelWithANonFiniteResult) {
  DesignInput in = checked(case_for(Method::rafael_inverse));
  EXPECT_EQ(run_design(in).status, Status::ok);
  in.checks.allowed_settlement_m = 1e300;
  const DesignResult r = run_design(in);
  expect_no_solution(r, "rafael_inverse");
  EXPECT_NE(r.status_reason.find("not finite"), std::string::npos);
}

// Without interface friction an infinite anchorage holds nothing: that is an anchorage
// failure, stated as such (it used to be reported as a missing bracket).
TEST(NoSolution, FrictionlessInfiniteAnchorageIsAnAnchorageFailure) {
  DesignInput in = case_for(Method::briancon_villard);
  in.interfaces.upper_friction_angle_rad = in.interfaces.lower_friction_angle_rad = 0.0;
  in.anchorage.left_length_m.reset();
  const DesignResult r = run_design(in);
  EXPECT_EQ(r.status, Status::anchorage_failure);
  EXPECT_NE(r.status_reason.find("no interface friction"), std::string::npos);
}

// Finding 7: what a method does not compute is NaN (null in the outputs), never 0.
TEST(NotApplicable, OutputsAMethodDoesNotComputeAreNaN) {
  const DesignResult bs = run_design(case_for(Method::bs8006));
  for (double v : {bs.T_H_N_per_m, bs.arc_length_m, bs.unstretched_length_m, bs.settlement_plane_parabolic_m,
                   bs.settlement_axisym_parabolic_m, bs.settlement_plane_uniform_m, bs.K, bs.T_p_N_per_m,
                   bs.edge_friction_coefficient})
    EXPECT_TRUE(std::isnan(v));
  EXPECT_GT(bs.surface_settlement_m, 0.0);
  EXPECT_NEAR(bs.edge_angle_rad, std::atan(4.0 * bs.sag_m / 2.0), kRoundoff);
  const DesignResult ra = run_design(case_for(Method::rafael_inverse));
  for (double v : {ra.T_H_N_per_m, ra.arc_length_m, ra.unstretched_length_m, ra.K}) EXPECT_TRUE(std::isnan(v));
  DesignInput none = case_for(Method::fixed_ends);
  none.arching.model = ArchingModel::none;
  EXPECT_TRUE(std::isnan(run_design(none).K));
  const DesignResult fe = run_design(case_for(Method::fixed_ends));
  EXPECT_DOUBLE_EQ(fe.K, 1.0);
  EXPECT_TRUE(std::isnan(fe.T_p_N_per_m));
  const DesignResult bv = run_design(case_for(Method::briancon_villard));
  EXPECT_GT(bv.T_p_N_per_m, 0.0);
  EXPECT_GT(bv.edge_friction_coefficient, 0.0);
}

TEST(NotApplicable, CircularFixedEndsStatesTheStripConvention) {
  DesignInput in = case_for(Method::fixed_ends);
  EXPECT_FALSE(mentions(run_design(in), "circular cavity"));
  in.cavity.shape = CavityShape::circular;
  const DesignResult r = run_design(in);
  EXPECT_TRUE(mentions(r, "circular cavity: axisymmetric Terzaghi load, membrane solved with the plane-strain "
                          "strip parabola over the diameter D"));
}

}  // namespace
}  // namespace voidspan::analytical
