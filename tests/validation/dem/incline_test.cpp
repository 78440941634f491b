// Sphere on an incline (fem-dem §4.6): gravity tilted by alpha over the plane z = 0.
//  locked rotation, tan a > mu: a = g (sin a - mu cos a)      (30 deg, 0.3: 2.356 m/s2)
//  free sphere, tan a <= 3.5 mu: rolls, a = 5/7 g sin a        (30 deg: 3.504 m/s2)
//  free sphere, tan a > 3.5 mu: slides, a = g (sin a - mu cos a), R w' = 5 mu g cos a / 2
//                                                            (60 deg, 0.3: 7.024, 3.679)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;
// Acceleration from a 0.1 s velocity difference; the stick-phase tangential spring
// oscillation and the settling of the normal overlap bias it by < 0.5 %.
constexpr double kAccelTol = 0.01;
constexpr double kG = 9.81;

struct Motion {
  double a, r_wdot;
};

Motion slide(double alpha_deg, double mu, Mobility mob) {
  const double a = alpha_deg * std::numbers::pi / 180.0;
  MaterialDef m = material(1e6, 8e5, mu);
  m.viscous.mode = ViscousDampingDef::Mode::ratio;
  m.viscous.normal = 0.7;  // kills the normal bounce of the start
  m.viscous.tangential = 0.0;  // no tangential dashpot
  const double R = 0.01, mass = 2650 * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  const double z0 = R - mass * kG * std::cos(a) / 1e6;  // static overlap
  SceneDef d = scene(m, {list_source({item({0, 0, z0}, 2 * R)}, false, mob)}, {plane({0, 0, 0}, {0, 0, 1})});
  d.gravity_m_per_s2 = {kG * std::sin(a), 0, -kG * std::cos(a)};
  d.time_step.safety_factor = 0.05;
  Simulation sim = build_simulation(d);
  const double dt = time_step_s(sim);
  const int n1 = static_cast<int>(0.02 / dt), n2 = static_cast<int>(0.12 / dt);
  double v1 = 0, w1 = 0, t1 = 0;
  for (int k = 0; k < n2; ++k) {
    step(sim);
    if (k + 1 == n1) {
      v1 = particles(sim).vx[0];
      w1 = particles(sim).wy[0];
      t1 = time_s(sim);
    }
  }
  const double T = time_s(sim) - t1;
  return {(particles(sim).vx[0] - v1) / T, R * (particles(sim).wy[0] - w1) / T};
}

TEST(Incline, LockedRotationSlides) {
  const double a = 30 * std::numbers::pi / 180;
  const Motion m = slide(30, 0.3, Mobility::no_rotation);
  EXPECT_NEAR(m.a / (kG * (std::sin(a) - 0.3 * std::cos(a))), 1.0, kAccelTol);
  EXPECT_NEAR(m.a, 2.356, 2.356 * kAccelTol);
}

TEST(Incline, FreeSphereRollsWithoutSlip) {
  const double a = 30 * std::numbers::pi / 180;
  const Motion m = slide(30, 0.3, Mobility::free);
  EXPECT_NEAR(m.a / (5.0 / 7.0 * kG * std::sin(a)), 1.0, kAccelTol);
  EXPECT_NEAR(m.r_wdot / m.a, 1.0, kAccelTol);  // no slip: R w' = a
}

TEST(Incline, FreeSphereSlidesOnSteepSlope) {
  const Motion m = slide(60, 0.3, Mobility::free);
  EXPECT_NEAR(m.a / 7.024, 1.0, kAccelTol);
  EXPECT_NEAR(m.r_wdot / 3.679, 1.0, kAccelTol);
}

TEST(Incline, StaticFrictionHoldsBelowTheAngleOfFriction) {
  // tan 10 deg < 0.3 with rotation locked: the block sticks; creep <= F_t / k_t.
  const Motion m = slide(10, 0.3, Mobility::no_rotation);
  EXPECT_NEAR(m.a, 0.0, 0.01);
}

}  // namespace
}  // namespace voidspan::dem

namespace voidspan::dem {
namespace {

TEST(Incline, VerticalOnlySphereKeepsItsPlaceAndSpin) {
  // Blocked DOFs live outside the integrated ranges: an inclined gravity cannot move a
  // vertical-only sphere sideways nor spin it.
  MaterialDef m = material(1e6, 8e5, 0.3);
  SceneDef d = scene(m, {list_source({item({0.1, 0.2, 0.0101}, 0.02, {1, 1, 0}, {5, 5, 5})}, false, Mobility::vertical_only)},
                     {plane({0, 0, 0}, {0, 0, 1})});
  d.gravity_m_per_s2 = {5, 5, -9.81};
  Simulation sim = build_simulation(d);
  for (int k = 0; k < 2000; ++k) step(sim);
  const ParticleView p = particles(sim);
  EXPECT_EQ(p.x[0], 0.1);
  EXPECT_EQ(p.y[0], 0.2);
  EXPECT_EQ(p.wx[0], 0.0);
  EXPECT_LT(p.z[0], 0.0101);
  EXPECT_GT(p.z[0], 0.0095) << "rests on the plane";
}

}  // namespace
}  // namespace voidspan::dem
