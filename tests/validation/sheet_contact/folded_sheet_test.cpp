// Folded sheets (fem-dem §5 item 8, §2.3, §2.6): a sphere in a V-shaped valley has two
// contacts whose forces balance its weight; a sphere rolling (or sliding) over a convex
// ridge keeps one contact and carries its tangential spring across face -> ridge edge ->
// face without a jump (the broken reset variant loses it there).
#include <gtest/gtest.h>

#include <cmath>

#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using test::kPi;
using scv::V3;

constexpr double kR = 0.01, kH = 0.01, kE = 0.002, kKn = 1e5, kKt = 5e4, kG = 9.81;
const double kMass = 2650.0 * 4.0 / 3.0 * kPi * kR * kR * kR;
const double kBeta = 20.0 * kPi / 180.0;  // valley / ridge slope
/// Kinematic rolling over the ridge arc turns n by dtheta = 1.8e-4 rad a step; the
/// imperfect rolling leaves a tangential displacement of O(dtheta^2 ds) a step and the
/// spring wanders by a few 1e-7 of itself over the crossing.
constexpr double kRollingSpread = 2e-6;

SheetProps props(double delta) { return test::sphere_props(kE, kKn, kKt, kR, delta); }

/// Sheet over x in [-5h, 5h] with the fold line x = 0 a mesh line; z = sign * |x| tan(beta).
test::Harness folded(double sign, double delta) {
  test::TestSheet s;
  s.props = {props(delta)};
  test::add_grid_sheet(s, 10, 6, kH, -5, -3, test::Diagonals::kSame,
                       [sign](double x, double) { return sign * std::fabs(x) * std::tan(kBeta); });
  return test::Harness(std::move(s));
}

TEST(SheetContactFoldedSheet, ValleyPlacedAtEquilibriumHasTwoBalancingContacts) {
  test::Harness H = folded(+1.0, kPi / 6);
  // Two contacts with normals (-+sin b, 0, cos b): 2 k_n U cos b = m g.
  const double U = kMass * kG / (2 * kKn * std::cos(kBeta));
  test::TestSpheres sp;
  sp.add(0.0, 0.37 * kH, (kR + 0.5 * kE - U) / std::cos(kBeta), kR);
  const SheetContactResult& r = H.step(sp, 1e-6);
  ASSERT_EQ(r.counts.contacts, 2u);
  EXPECT_EQ(r.counts.face, 2u);
  EXPECT_NEAR(r.fz[0], kMass * kG, 1e-9 * kMass * kG);
  EXPECT_NEAR(r.fx[0], 0.0, 1e-9 * kMass * kG);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(H.slots.un[k], U, 1e-9 * U);
  std::printf("[ valley ] placed: 2 face contacts, U_n = %.6e m each, sum F_z = %.12f N (m g = %.12f)\n",
              H.slots.un[0], r.fz[0], kMass * kG);
}

TEST(SheetContactFoldedSheet, ValleySettlesOnTwoContacts) {
  // Dropped off-centre with gravity and Cundall local damping (alpha = 0.5) until rest.
  test::Harness H = folded(+1.0, kPi / 6);
  test::TestSpheres sp;
  sp.add(0.002, 0.37 * kH, (kR + 0.5 * kE) / std::cos(kBeta) + 0.001, kR);
  const double I = 0.4 * kMass * kR * kR, dt = 2e-5, alpha = 0.5;
  auto damp = [alpha](double f, double v) { return f - alpha * std::fabs(f) * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0)); };
  SheetContactResult last;
  for (int k = 0; k < 50000; ++k) {
    const SheetContactResult& r = H.step(sp, dt);
    double F[3] = {0, 0, -kMass * kG}, T[3] = {0, 0, 0};
    if (!r.sphere.empty()) {
      F[0] += r.fx[0], F[1] += r.fy[0], F[2] += r.fz[0];
      T[0] = r.tx[0], T[1] = r.ty[0], T[2] = r.tz[0];
    }
    double* v[3] = {&sp.vx[0], &sp.vy[0], &sp.vz[0]};
    double* w[3] = {&sp.wx[0], &sp.wy[0], &sp.wz[0]};
    for (int a = 0; a < 3; ++a) {
      *v[a] += dt * damp(F[a], *v[a]) / kMass;
      *w[a] += dt * damp(T[a], *w[a]) / I;
    }
    sp.x[0] += dt * sp.vx[0];
    sp.y[0] += dt * sp.vy[0];
    sp.z[0] += dt * sp.vz[0];
    last = r;
  }
  ASSERT_EQ(last.counts.contacts, 2u);
  EXPECT_NEAR(last.fz[0], kMass * kG, 1e-3 * kMass * kG);
  EXPECT_NEAR(last.fx[0], 0.0, 1e-3 * kMass * kG);
  EXPECT_LT(std::fabs(sp.vz[0]) + std::fabs(sp.vx[0]), 1e-4);
  std::printf("[ valley ] settled at x = %.3e m: 2 contacts, sum F = (%.3e, %.3e, %.9f) N, m g = %.9f N\n", sp.x[0],
              last.fx[0], last.fy[0], last.fz[0], kMass * kG);
}

/// Centre path over the ridge z = -|x| tan(b) at distance D from the mid-surface: the
/// face offsets joined by an arc of radius D round the ridge line. sigma = arc length
/// from the ridge top (negative on the left face); n = outward normal there.
void ridge_path(double sigma, double D, V3& c, V3& n) {
  const double arc = kBeta * D;  // half of the arc length
  if (std::fabs(sigma) <= arc) {
    const double psi = sigma / D;
    n = {std::sin(psi), 0.0, std::cos(psi)};
    c = D * n;
    return;
  }
  const double sg = sigma > 0 ? 1.0 : -1.0, along = std::fabs(sigma) - arc;
  n = {sg * std::sin(kBeta), 0.0, std::cos(kBeta)};
  const V3 t{std::cos(kBeta), 0.0, -std::sin(kBeta)};  // down the right face; mirrored on the left
  const V3 tl{sg * t.x, 0.0, t.z};
  c = D * n + along * tl;
}

struct RidgeRun {
  std::uint32_t max_contacts = 0;
  double ft_min = 1e9, ft_max = 0;  // |F_t| over the crossing
  bool saw_face_left = false, saw_edge = false, saw_face_right = false;
  bool flipped = false;  // a pass-through reported (SheetContactFlip): must not be, round a ridge
};

/// Pre-load: slide by `preload` with w = 0 (spring k_t preload, opposite to the motion);
/// then cross the ridge from sigma = -0.02 to +0.02 rolling (w = n x v / (R - U/2)) or
/// sliding (w = 0).
RidgeRun cross_ridge(bool rolling, double preload, bool broken) {
  test::Harness H = folded(-1.0, kPi / 6);
  H.params.reset_tangential_on_feature_change = broken;
  const double U = 1e-4, D = kR + 0.5 * kE - U, dt = 1e-4, ds = 2e-6, y0 = 0.37 * kH;
  test::TestSpheres sp;
  V3 c, n;
  double sigma = -0.02 - preload;
  ridge_path(sigma - ds, D, c, n);
  sp.add(c.x, y0, c.z, kR);
  RidgeRun out;
  for (long k = 0; sigma <= 0.02; ++k, sigma += ds) {
    ridge_path(sigma, D, c, n);
    V3 nm;
    V3 cm;
    ridge_path(sigma - 0.5 * ds, D, cm, nm);
    const V3 v{(c.x - sp.x[0]) / dt, 0.0, (c.z - sp.z[0]) / dt};
    sp.vx[0] = v.x;
    sp.vz[0] = v.z;
    sp.x[0] = c.x;
    sp.z[0] = c.z;
    const bool crossing = sigma >= -0.02;
    const double wy = crossing && rolling ? (nm.z * v.x - nm.x * v.z) / (kR - 0.5 * U) : 0.0;
    sp.wy[0] = wy;
    const SheetContactResult& r = H.step(sp, dt);
    out.max_contacts = std::max(out.max_contacts, r.counts.contacts);
    out.flipped = out.flipped || !r.flips.empty();
    if (!crossing || H.slots.size() != 1) continue;
    const double ft = std::sqrt(H.slots.ftx[0] * H.slots.ftx[0] + H.slots.fty[0] * H.slots.fty[0] +
                                H.slots.ftz[0] * H.slots.ftz[0]);
    out.ft_min = std::min(out.ft_min, ft);
    out.ft_max = std::max(out.ft_max, ft);
    const SheetFeatureKind kind = H.topo.kind(H.slots.feature[0]);
    out.saw_edge = out.saw_edge || kind == SheetFeatureKind::kEdge;
    out.saw_face_left = out.saw_face_left || (kind == SheetFeatureKind::kFace && sp.x[0] < 0);
    out.saw_face_right = out.saw_face_right || (kind == SheetFeatureKind::kFace && sp.x[0] > 0);
  }
  return out;
}

TEST(SheetContactFoldedSheet, RollingOverRidgeCarriesTheSpring) {
  const double s_star = std::tan(kPi / 6) * kKn * 1e-4 / kKt;  // 0.115 mm
  const RidgeRun r = cross_ridge(true, 0.5 * s_star, false);
  EXPECT_EQ(r.max_contacts, 1u);
  EXPECT_TRUE(r.saw_face_left && r.saw_edge && r.saw_face_right);
  EXPECT_FALSE(r.flipped);
  // Rolling adds no tangential displacement but O(dtheta^2) per step: the spring keeps its
  // preload ~k_t s*/2 = 2.887 N (29 steps of 2 um: 2.9 N) through face -> ridge edge -> face.
  const double f0 = kKt * 0.5 * s_star;
  EXPECT_NEAR(r.ft_max, f0, 0.01 * f0);  // the preload, quantised by the step
  EXPECT_LT(r.ft_max - r.ft_min, kRollingSpread * r.ft_max);
  std::printf("[ ridge ] rolling: 1 contact, |F_t| in [%.9f, %.9f] N (preload %.9f)\n", r.ft_min, r.ft_max, f0);
  const RidgeRun b = cross_ridge(true, 0.5 * s_star, true);
  EXPECT_LT(b.ft_min, 1e-3 * f0);  // the guard: a reset at the first feature change
}

TEST(SheetContactFoldedSheet, SlidingOverRidgeStaysAtTheCap) {
  const double cap = std::tan(kPi / 6) * kKn * 1e-4;
  const double s_star = cap / kKt;
  const RidgeRun r = cross_ridge(false, 3.0 * s_star, false);
  EXPECT_EQ(r.max_contacts, 1u);
  EXPECT_TRUE(r.saw_face_left && r.saw_edge && r.saw_face_right);
  EXPECT_FALSE(r.flipped);
  // Slid 3 s* before the window: fully mobilised, |F_t| = tan(delta) F_n throughout.
  EXPECT_NEAR(r.ft_min, cap, 1e-12 * cap);
  EXPECT_NEAR(r.ft_max, cap, 1e-12 * cap);
  std::printf("[ ridge ] sliding: |F_t| / (tan(delta) F_n) in [%.15f, %.15f]\n", r.ft_min / cap, r.ft_max / cap);
}

}  // namespace
}  // namespace voidspan::dem
