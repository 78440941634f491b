// fem-dem §4.6: a sphere on a fixed sheet inclined at alpha (gravity turned instead of the
// sheet), friction mu = tan(delta). Rotation locked, tan(alpha) > mu:
// a = g (sin a - mu cos a) (30 deg, 0.3: 2.356 m/s^2); tan(alpha) < mu: static.
// Free sphere: rolls without slip when tan(alpha) <= 3.5 mu, a = (5/7) g sin a (30 deg:
// 3.504 m/s^2); else slides, a = g (sin a - mu cos a), R dw/dt = 5 mu g cos a / 2 (60 deg,
// 0.3: 7.024 and 3.679 m/s^2). The sphere is integrated here by a plain leapfrog, as the
// engine does, and crosses ~10-30 elements.
#include <gtest/gtest.h>

#include <cmath>

#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using test::kPi;

constexpr double kG = 9.81, kMu = 0.3, kR = 0.01, kRho = 2650.0, kKn = 1e5, kKt = 5e4;
constexpr double kDt = 2e-5;     // 0.06 sqrt(m/k_n)
constexpr double kT0 = 0.05, kT1 = 0.25;  // fit window [s], after the elastic start-up
/// Acceleration from a least-squares line through v(t): the tangential spring rings at
/// sqrt(3.5 k_t/m) ~ 4 kHz (rolling) around its mean, which averages out over the window
/// to ~1e-4; sliding is exact up to round-off.
constexpr double kAccelRel = 1e-3;
/// Rolling: the contact point only creeps elastically, by the ringing of the spring, whose
/// force swings around its mean (2/7) m g sin(a) = 0.016 N by as much again: at most
/// 2 x 0.031 N / k_t = 1.3 um. Gross slip over the window would be ~0.1 m.
constexpr double kCreep = 2e-6;

struct Fit {
  double a = 0, alpha_r = 0;  // dv/dt, R dw/dt
  double creep = 0;           // max |integral of (v - R w) dt| over the window [m] (rolling check)
  double min_ratio = 1e9;     // min over the window of |F_t| / (mu F_n)
  std::uint32_t max_contacts = 0;
};

Fit run(double alpha_deg, bool rotation_locked) {
  const SheetProps p = test::sphere_props(0.002, kKn, kKt, kR, std::atan(kMu));
  test::Harness H(test::flat_sheet(40, 6, 0.01, -5, -3, test::Diagonals::kSame, p));
  const double m = kRho * 4.0 / 3.0 * kPi * kR * kR * kR, I = 0.4 * m * kR * kR;
  const double a = alpha_deg * kPi / 180.0, gx = kG * std::sin(a), gz = -kG * std::cos(a);
  test::TestSpheres sp;
  sp.add(0.0, 0.001, kR + 0.5 * p.thickness - m * kG * std::cos(a) / kKn, kR);  // at rest, normal equilibrium
  double st = 0, sv = 0, stt = 0, stv = 0, sw = 0, stw = 0, slip = 0;
  long n = 0;
  Fit f;
  for (long k = 0; k * kDt < kT1; ++k) {
    const SheetContactResult& r = H.step(sp, kDt);
    f.max_contacts = std::max(f.max_contacts, r.counts.contacts);
    double F[3] = {0, 0, 0}, T[3] = {0, 0, 0};
    if (!r.sphere.empty()) {
      F[0] = r.fx[0], F[1] = r.fy[0], F[2] = r.fz[0];
      T[0] = r.tx[0], T[1] = r.ty[0], T[2] = r.tz[0];
    }
    sp.vx[0] += kDt * (F[0] / m + gx);
    sp.vy[0] += kDt * F[1] / m;
    sp.vz[0] += kDt * (F[2] / m + gz);
    if (!rotation_locked) {
      sp.wx[0] += kDt * T[0] / I;
      sp.wy[0] += kDt * T[1] / I;
      sp.wz[0] += kDt * T[2] / I;
    }
    sp.x[0] += kDt * sp.vx[0];
    sp.y[0] += kDt * sp.vy[0];
    sp.z[0] += kDt * sp.vz[0];
    const double t = (static_cast<double>(k) + 0.5) * kDt;  // time of v^{k+1/2}
    if (t >= kT0 && H.slots.size() == 1) {
      st += t;
      sv += sp.vx[0];
      stt += t * t;
      stv += t * sp.vx[0];
      sw += kR * sp.wy[0];
      stw += t * kR * sp.wy[0];
      ++n;
      // The contact point sits at R - U_n/2 from the centre (§2.5), so rolling is v = (R - U_n/2) w.
      slip += kDt * (sp.vx[0] - (kR - 0.5 * H.slots.un[0]) * sp.wy[0]);
      f.creep = std::max(f.creep, std::fabs(slip));
      const double ft = std::hypot(H.slots.ftx[0], H.slots.fty[0]);
      f.min_ratio = std::min(f.min_ratio, ft / (kMu * H.slots.kn[0] * H.slots.un[0]));
    }
  }
  const double dn = static_cast<double>(n), den = dn * stt - st * st;
  f.a = (dn * stv - st * sv) / den;
  f.alpha_r = (dn * stw - st * sw) / den;
  return f;
}

TEST(SheetContactIncline, RotationLockedSlides) {
  const Fit f = run(30.0, true);
  const double a = kG * (std::sin(kPi / 6) - kMu * std::cos(kPi / 6));  // 2.356
  EXPECT_NEAR(f.a, a, kAccelRel * a);
  EXPECT_NEAR(f.min_ratio, 1.0, 1e-12);  // sliding at the cap all along
  EXPECT_EQ(f.max_contacts, 1u);
  std::printf("[ incline ] locked 30 deg: a = %.5f m/s^2 (expected %.5f)\n", f.a, a);
}

TEST(SheetContactIncline, RotationLockedStaticBelowFrictionAngle) {
  const Fit f = run(10.0, true);
  // Static: after the elastic creep (<= F_t/k_t = 0.4 um) the velocity fit is ~0.
  EXPECT_LT(std::fabs(f.a), 1e-3);
  EXPECT_LT(f.min_ratio, 1.0);
}

TEST(SheetContactIncline, FreeSphereRolls) {
  const Fit f = run(30.0, false);
  const double a = 5.0 / 7.0 * kG * std::sin(kPi / 6);  // 3.504
  EXPECT_NEAR(f.a, a, kAccelRel * a);
  EXPECT_NEAR(f.alpha_r, a, kAccelRel * a);  // no slip: R dw/dt = a
  EXPECT_LT(f.creep, kCreep);
  EXPECT_EQ(f.max_contacts, 1u);
  std::printf("[ incline ] free 30 deg: a = %.5f, R dw/dt = %.5f m/s^2 (expected %.5f), contact creep <= %.2e m\n",
              f.a, f.alpha_r, a, f.creep);
}

TEST(SheetContactIncline, FreeSphereSlidesAtSixtyDegrees) {
  const Fit f = run(60.0, false);
  const double a = kG * (std::sin(kPi / 3) - kMu * std::cos(kPi / 3));  // 7.024
  const double ar = 2.5 * kMu * kG * std::cos(kPi / 3);                 // 3.679
  EXPECT_NEAR(f.a, a, kAccelRel * a);
  EXPECT_NEAR(f.alpha_r, ar, kAccelRel * ar);
  EXPECT_NEAR(f.min_ratio, 1.0, 1e-12);
  std::printf("[ incline ] free 60 deg: a = %.5f (expected %.5f), R dw/dt = %.5f (expected %.5f) m/s^2\n", f.a, a,
              f.alpha_r, ar);
}

}  // namespace
}  // namespace voidspan::dem
