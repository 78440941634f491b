// fem-dem §4.12 for the particle-sheet contact: with the engine's second-order ledger
// conventions (diagnostics/energy.h) the terms this contact books close the balance
//   W_gravity = dK + dE_elastic + friction + centring (law, normal by parts, integrators)
//               + pending normal lag,
// to round-off for a steady slide or roll, and to second order in dt through an impact.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_fem/sheet/sheet_contact_energy.h"
#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using test::kPi;

struct Ledger {
  double work_gravity = 0, friction = 0, residual = 0;
};

/// One sphere on a pinned flat sheet, gravity tilted by alpha, leapfrog as the engine:
/// gravity work Phi - Phi_0 with Phi = m g.(x - dt/2 v), K at the half step, the
/// integrators' centring -F.(v+ - v-) dt/2 - T.(w+ - w-) dt/2.
Ledger run(double alpha_deg, double dt, double drop_height) {
  const double R = 0.01, kn = 1e5, kt = 5e4, mu = 0.3, g = 9.81, T = 0.2;
  const SheetProps p = test::sphere_props(0.002, kn, kt, R, std::atan(mu));
  test::Harness H(test::flat_sheet(60, 6, 0.01, -5, -3, test::Diagonals::kSame, p));
  const double m = 2650.0 * 4.0 / 3.0 * kPi * R * R * R, I = 0.4 * m * R * R, a = alpha_deg * kPi / 180.0;
  const double G[3] = {g * std::sin(a), 0.0, -g * std::cos(a)};
  test::TestSpheres sp;
  sp.add(0.0, 0.001, R + 0.001 + (drop_height > 0 ? drop_height : -m * g * std::cos(a) / kn), R);
  auto phi = [&] {
    return m * (G[0] * (sp.x[0] - 0.5 * dt * sp.vx[0]) + G[2] * (sp.z[0] - 0.5 * dt * sp.vz[0]));
  };
  auto kinetic = [&] {
    return 0.5 * m * (sp.vx[0] * sp.vx[0] + sp.vy[0] * sp.vy[0] + sp.vz[0] * sp.vz[0]) +
           0.5 * I * (sp.wx[0] * sp.wx[0] + sp.wy[0] * sp.wy[0] + sp.wz[0] * sp.wz[0]);
  };
  const double phi0 = phi(), k0 = kinetic();
  double e0 = -1.0, centring = 0.0;
  Ledger L;
  for (long k = 0; k * dt < T; ++k) {
    const SheetContactResult& r = H.step(sp, dt);
    if (e0 < 0) e0 = 0.5 * kn * std::pow(std::max(0.0, R + 0.001 - sp.z[0]), 2);  // initial overlap
    L.friction += r.energy.friction;
    centring += r.energy.centring_tangential + r.energy.centring_normal;
    double F[3] = {0, 0, 0}, Tq[3] = {0, 0, 0};
    if (!r.sphere.empty()) {
      F[0] = r.fx[0], F[1] = r.fy[0], F[2] = r.fz[0];
      Tq[0] = r.tx[0], Tq[1] = r.ty[0], Tq[2] = r.tz[0];
    }
    double* v[3] = {&sp.vx[0], &sp.vy[0], &sp.vz[0]};
    double* w[3] = {&sp.wx[0], &sp.wy[0], &sp.wz[0]};
    for (int i = 0; i < 3; ++i) {
      const double vo = *v[i], wo = *w[i];
      *v[i] += dt * (F[i] / m + G[i]);
      *w[i] += dt * Tq[i] / I;
      centring -= 0.5 * dt * (F[i] * (*v[i] - vo) + Tq[i] * (*w[i] - wo));
    }
    sp.x[0] += dt * sp.vx[0];
    sp.y[0] += dt * sp.vy[0];
    sp.z[0] += dt * sp.vz[0];
  }
  const double lag = sheet_contact_spring_lag(H.slots, H.topo, H.sheet.view(), sp.view(), dt);
  L.work_gravity = phi() - phi0;
  L.residual = L.work_gravity -
               (kinetic() - k0 + sheet_contact_elastic_energy(H.slots) - e0 + L.friction + centring + lag);
  return L;
}

TEST(SheetContactEnergyLedger, SteadySlideAndRollCloseToRoundOff) {
  for (double alpha : {60.0, 30.0}) {  // 60 deg slides (friction ~8 % of W_g), 30 deg rolls
    const Ledger L = run(alpha, 2e-5, 0.0);
    EXPECT_NEAR(L.residual, 0.0, 1e-9 * L.work_gravity) << alpha;
    std::printf("[ ledger ] %g deg: W_g = %.6e J, friction = %.6e J, residual / W_g = %.2e\n", alpha,
                L.work_gravity, L.friction, L.residual / L.work_gravity);
  }
}

TEST(SheetContactEnergyLedger, ImpactIsSecondOrderInDt) {
  // Dropped from 2 mm on a 30 deg incline: impact, bounces, then rolling with slip phases.
  const Ledger a = run(30.0, 2e-5, 0.002), b = run(30.0, 1e-5, 0.002);
  EXPECT_LT(std::fabs(a.residual), 1e-3 * a.work_gravity);
  EXPECT_GT(std::fabs(a.residual), 3.0 * std::fabs(b.residual));  // ~4 when dt halves
  EXPECT_GT(a.friction, 0.0);
  std::printf("[ ledger ] impact: residual / W_g = %.2e (dt 2e-5), %.2e (dt 1e-5)\n", a.residual / a.work_gravity,
              b.residual / b.work_gravity);
}

}  // namespace
}  // namespace voidspan::dem
