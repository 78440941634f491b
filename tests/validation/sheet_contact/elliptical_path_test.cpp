// fem-dem §4.5 (Villard's validation): a sphere pushed with F_v on a fixed flat sheet and
// driven along x = A cos(wt), y = B sin(wt). Expected: F_n = F_v always (one contact);
// tau/tau_max = k_t s / tau_max up to s* = tau_max/k_t = 0.115 mm, then exactly 1, with no
// dip at the element crossings; in steady sliding the force lags the path tangent by
// asin(s*/rho) (rho = B^2/A = 18 mm at the ends of the major axis: 0.37 deg). The broken
// variant (spring reset on a change of feature) must show the dips (regression guard).
#include <gtest/gtest.h>

#include <cmath>

#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using test::kPi;

constexpr double kR = 0.01, kFv = 10.0, kKn = 1e5, kKt = 5e4, kDelta = kPi / 6;
constexpr double kH = 0.01;  // element size (path: 10 x 6 elements across)
constexpr double kA = 5 * kH, kB = 3 * kH;
const double kTauMax = kFv * std::tan(kDelta);  // 5.774 N
const double kSStar = kTauMax / kKt;            // 0.1155 mm

/// F_n = k_n (reach - z): z carries ~1e-18 m of round-off against U_n = 1e-4 m.
constexpr double kNormalRel = 1e-11;
/// While sticking the spring is k_t times the chord of the path, the test compares with
/// the arc: they differ by s^2/(24 rho^2) < 2e-6 over s* at rho = 18 mm.
constexpr double kRampTol = 1e-5;
/// Sliding: |F_t| is scaled to the cap, exact to a few ulps.
constexpr double kCapTol = 1e-12;
/// Lag angle: the continuum value asin(s*/rho) holds up to O(ds/s*) = 2 % of discrete
/// stepping (ds = 3.8 um a step at the ends of the major axis).
constexpr double kLagRel = 0.05;

SheetProps interface_props() { return test::sphere_props(0.002, kKn, kKt, kR, kDelta); }

struct PathStats {
  long steps = 0, single_contact = 0, face_changes = 0, node_steps = 0, edge_steps = 0;
  double max_normal_err = 0, max_ramp_err = 0, min_ratio_sliding = 1e9, max_ratio_sliding = 0;
  long dips = 0;  // sliding phase: ratio falls below 0.5 after having been at the cap
  double lag_deg = 0;
};

/// Drives the sphere kinematically through positions p(n), n = 0 .. steps (x^n), with
/// v^{n-1/2} = (x^n - x^{n-1})/dt, and checks each step.
template <class Path>
PathStats drive(test::Harness& H, Path&& p, long steps, double lag_step) {
  const double dt = 1e-4, z = kR + 0.5 * H.sheet.props[0].thickness - kFv / kKn;
  test::TestSpheres sp;
  double x0, y0;
  p(-1, x0, y0);
  sp.add(x0, y0, z, kR);
  PathStats st;
  double s = 0.0;
  bool was_capped = false;
  std::uint32_t feature = 0xffffffffu;
  for (long n = 0; n <= steps; ++n) {
    double x, y;
    p(n, x, y);
    sp.vx[0] = (x - sp.x[0]) / dt;
    sp.vy[0] = (y - sp.y[0]) / dt;
    s += std::hypot(x - sp.x[0], y - sp.y[0]);
    sp.x[0] = x;
    sp.y[0] = y;
    const SheetContactResult& r = H.step(sp, dt);
    ++st.steps;
    if (r.counts.contacts != 1 || H.slots.size() != 1) continue;
    ++st.single_contact;
    const auto& sl = H.slots;
    const double fn = r.fx[0] * sl.nx[0] + r.fy[0] * sl.ny[0] + r.fz[0] * sl.nz[0];
    st.max_normal_err = std::max(st.max_normal_err, std::fabs(fn - kFv) / kFv);
    const double tau = std::sqrt(sl.ftx[0] * sl.ftx[0] + sl.fty[0] * sl.fty[0] + sl.ftz[0] * sl.ftz[0]);
    const SheetFeatureKind kind = H.topo.kind(sl.feature[0]);
    st.node_steps += kind == SheetFeatureKind::kNode;
    st.edge_steps += kind == SheetFeatureKind::kEdge;
    if (n > 0 && kind == SheetFeatureKind::kFace && sl.feature[0] != feature) ++st.face_changes;
    if (kind == SheetFeatureKind::kFace) feature = sl.feature[0];
    const double ratio = tau / kTauMax;
    if (s < 0.95 * kSStar) {
      st.max_ramp_err = std::max(st.max_ramp_err, std::fabs(ratio - kKt * s / kTauMax));
    } else if (s > 1.05 * kSStar) {
      st.min_ratio_sliding = std::min(st.min_ratio_sliding, ratio);
      st.max_ratio_sliding = std::max(st.max_ratio_sliding, ratio);
      if (was_capped && ratio < 0.5) ++st.dips;
      was_capped = ratio > 0.999;
    }
    if (n == static_cast<long>(lag_step)) {
      // Angle between the friction force and the opposite of the velocity.
      const double c = -(sl.ftx[0] * sp.vx[0] + sl.fty[0] * sp.vy[0]) / (tau * std::hypot(sp.vx[0], sp.vy[0]));
      st.lag_deg = std::acos(std::min(1.0, c)) * 180.0 / kPi;
    }
  }
  return st;
}

test::TestSheet path_sheet(test::Diagonals d) { return test::flat_sheet(16, 12, kH, -8, -6, d, interface_props()); }

constexpr long kStepsPerTurn = 50000;  // ds <= 6.3 um a step, ~20 steps over s*

auto ellipse = [](long n, double& x, double& y) {
  const double th = 2 * kPi * static_cast<double>(n) / kStepsPerTurn;
  x = kA * std::cos(th);
  y = kB * std::sin(th);
};

TEST(SheetContactEllipticalPath, FrictionMobilisedOnceAndNeverDips) {
  for (test::Diagonals d : {test::Diagonals::kSame, test::Diagonals::kUnionJack}) {
    test::Harness H(path_sheet(d));
    const PathStats st = drive(H, ellipse, kStepsPerTurn + kStepsPerTurn / 4, kStepsPerTurn / 2);
    EXPECT_EQ(st.single_contact, st.steps);
    EXPECT_LT(st.max_normal_err, kNormalRel);
    EXPECT_LT(st.max_ramp_err, kRampTol);
    EXPECT_NEAR(st.min_ratio_sliding, 1.0, kCapTol);
    EXPECT_NEAR(st.max_ratio_sliding, 1.0, kCapTol);
    EXPECT_EQ(st.dips, 0);
    EXPECT_GT(st.face_changes, 40);  // many element boundaries crossed
    EXPECT_GT(st.node_steps, 0);     // x^0 = (A, 0) is a node
    const double lag = std::asin(kSStar / (kB * kB / kA)) * 180.0 / kPi;
    EXPECT_NEAR(st.lag_deg, lag, kLagRel * lag);
    std::printf("[ elliptical ] %s: %ld steps, %ld face changes, %ld node / %ld edge steps, |F_n-F_v|/F_v <= %.1e,"
                " ramp err %.1e, sliding tau/tau_max in [%.15f, %.15f], lag %.4f deg (continuum %.4f)\n",
                d == test::Diagonals::kSame ? "valence 6" : "valence 8/4", st.steps, st.face_changes, st.node_steps,
                st.edge_steps, st.max_normal_err, st.max_ramp_err, st.min_ratio_sliding, st.max_ratio_sliding,
                st.lag_deg, lag);
  }
}

TEST(SheetContactEllipticalPath, AlongAMeshLineOverEdgesAndNodes) {
  // y = 0 exactly is a line of grid edges; x = (n/64 - 5) h hits a node every 64 steps.
  test::Harness H(path_sheet(test::Diagonals::kUnionJack));
  auto line = [](long n, double& x, double& y) {
    x = (static_cast<double>(n) / 64.0 - 5.0) * kH;
    y = 0.0;
  };
  const PathStats st = drive(H, line, 64 * 10, -1);
  EXPECT_EQ(st.single_contact, st.steps);
  EXPECT_LT(st.max_normal_err, kNormalRel);
  EXPECT_NEAR(st.min_ratio_sliding, 1.0, kCapTol);
  EXPECT_EQ(st.dips, 0);
  EXPECT_GE(st.node_steps, 10);
  EXPECT_GT(st.edge_steps, 500);
  std::printf("[ mesh line ] %ld steps: %ld on edges, %ld on nodes, sliding tau/tau_max >= %.15f\n", st.steps,
              st.edge_steps, st.node_steps, st.min_ratio_sliding);
}

TEST(SheetContactEllipticalPath, BrokenVariantShowsTheDips) {
  test::Harness H(path_sheet(test::Diagonals::kSame));
  H.params.reset_tangential_on_feature_change = true;
  const PathStats st = drive(H, ellipse, kStepsPerTurn, -1);
  EXPECT_EQ(st.single_contact, st.steps);  // the normal force is not affected
  EXPECT_LT(st.min_ratio_sliding, 0.05);  // drops to ~0 at a crossing
  EXPECT_GT(st.dips, 30);                  // at (nearly) every crossing
  std::printf("[ broken variant ] %ld dips, min tau/tau_max %.3f\n", st.dips, st.min_ratio_sliding);
}

}  // namespace
}  // namespace voidspan::dem
