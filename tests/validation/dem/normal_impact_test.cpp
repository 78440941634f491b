// Normal impact of a sphere on a wall (fem-dem §3.4, §4.7): restitution under Cundall
// local damping, e = sqrt((1 - alpha)/(1 + alpha)), and under a viscous dashpot,
// e = exp(-pi zeta / sqrt(1 - zeta^2)); undamped contact duration pi sqrt(m/k).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;
// dt = safety 0.02 sqrt(m/k) gives ~150 steps per contact: the leapfrog error in e is
// O((omega dt)^2) ~ 1e-3; 1 % leaves room for the half-step velocity sampling.
constexpr double kRestitutionTol = 0.01;

/// Rebound speed / impact speed of a sphere dropped (no gravity) at 1 m/s on z = 0.
double restitution(double alpha, ViscousDampingDef visc) {
  MaterialDef m = material(1e5, 0.0, 0.0);
  m.viscous = visc;
  SceneDef d = scene(m, {list_source({item({0, 0, 0.0105}, 0.02, {0, 0, -1.0})})}, {plane({0, 0, 0}, {0, 0, 1})});
  d.damping.local_alpha = alpha;
  d.time_step.safety_factor = 0.02;
  Simulation sim = build_simulation(d);
  for (int k = 0; k < 20000; ++k) {
    step(sim);
    if (particles(sim).z[0] > 0.0105) break;
  }
  return particles(sim).vz[0] / 1.0;
}

TEST(NormalImpact, LocalDampingRestitution) {
  for (double alpha : {0.1, 0.2, 0.5, 0.7}) {
    const double expect = std::sqrt((1 - alpha) / (1 + alpha));
    EXPECT_NEAR(restitution(alpha, {}) / expect, 1.0, kRestitutionTol) << "alpha=" << alpha;
  }
}

TEST(NormalImpact, ViscousRestitution) {
  for (double e : {0.3, 0.6, 0.9}) {
    ViscousDampingDef v;
    v.mode = ViscousDampingDef::Mode::restitution;
    v.normal = e;
    EXPECT_NEAR(restitution(0.0, v) / e, 1.0, kRestitutionTol) << "e=" << e;
  }
}

TEST(NormalImpact, UndampedIsElasticWithHertzlessDuration) {
  MaterialDef m = material(1e5, 0.0, 0.0);
  SceneDef d = scene(m, {list_source({item({0, 0, 0.0100001}, 0.02, {0, 0, -1.0})})}, {plane({0, 0, 0}, {0, 0, 1})});
  d.time_step.safety_factor = 0.02;
  Simulation sim = build_simulation(d);
  int in_contact = 0;
  for (int k = 0; k < 20000 && !(particles(sim).vz[0] > 0 && particles(sim).z[0] > 0.0100001); ++k) {
    step(sim);
    in_contact += contacts(sim).size() > 0;
  }
  const double mass = 2650 * 4.0 / 3.0 * std::numbers::pi * 1e-6;
  const double tc = std::numbers::pi * std::sqrt(mass / 1e5);
  EXPECT_NEAR(particles(sim).vz[0], 1.0, kRestitutionTol);
  EXPECT_NEAR(in_contact * time_step_s(sim) / tc, 1.0, kRestitutionTol);
}

}  // namespace
}  // namespace voidspan::dem
