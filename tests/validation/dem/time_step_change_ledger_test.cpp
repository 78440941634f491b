// A change of dt under contact forces (set_time_step, a restart at another dt): the
// step after the change kicks by (dt_old + dt_new) / 2 while the ledger books every
// force's work over dt_new. diagnostics/energy.cpp's bank_kick_change books the
// difference for all forces, not only gravity. Without it the residual jumped by
// (kick - dt) F_contact . vbar at the change: here a sphere bouncing on a plane,
// changed in mid-contact, where that is a large share of the energy moved.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

constexpr double kD = 0.02;

SceneDef bounce() {
  // Elastic, frictionless: the residual is the leapfrog's own O(dt^2) oscillation.
  SceneDef d = scene(material(1e5, 5e4, 0.0), {list_source({item({0, 0, 0.5 * kD + 2e-3}, kD, {0, 0, -0.5})})},
                     {plane({0, 0, 0}, {0, 0, 1}, "floor")});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.time_step.dt_s = 2e-6;
  return d;
}

/// Runs to the middle of the compression (overlap >= 2e-5 m), changes dt by `factor`,
/// and returns {|residual change over the change step|, |(kick - dt) F.vbar|}.
std::pair<double, double> change_in_contact(double factor) {
  Simulation sim = build_simulation(bounce());
  for (int k = 0; k < 100000 && particles(sim).z[0] > 0.5 * kD - 2e-5; ++k) step(sim);
  const double overlap = 0.5 * kD - particles(sim).z[0];
  EXPECT_GE(overlap, 2e-5);
  EXPECT_LT(particles(sim).vz[0], 0.0) << "still compressing";
  const double dt0 = time_step_s(sim), dt1 = factor * dt0, kick = 0.5 * (dt0 + dt1);
  set_time_step(sim, dt1);
  const double r0 = energies(sim).residual(), v0 = particles(sim).vz[0];
  step(sim);
  const double r1 = energies(sim).residual(), v1 = particles(sim).vz[0];
  const double contact = particles(sim).fz[0];  // the floor's push of this step
  return {std::fabs(r1 - r0), std::fabs((kick - dt1) * contact * 0.5 * (v0 + v1))};
}

TEST(TimeStepChangeLedger, TheStepAfterAChangeBooksTheContactWorkOfTheWholeKick) {
  for (const double factor : {0.25, 3.0}) {
    const auto [jump, unbooked] = change_in_contact(factor);
    ASSERT_GT(unbooked, 0.0);
    // Measured: the jump is ~1e-6 of the contact share the old code left unbooked.
    EXPECT_LT(jump, 1e-3 * unbooked) << "dt x " << factor;
  }
}

}  // namespace
}  // namespace voidspan::dem
