// The velocity a scene gives is the velocity at t = 0: the first step kicks by dt/2
// (SimulationState::dt_previous), every later one by dt, and a change of dt by the mean
// of the two steps. Under a constant force the leapfrog is then exact: free fall and a
// launched sphere follow the parabola to round-off, whatever dt (issue 15, finding 5:
// the velocity was taken as v(-dt/2), a first-order error of g t dt / 2).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dem_fem/scene/simulation.h"
#include "dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using test::item;
using test::list_source;
using test::material;

constexpr double kG = 9.81;

SceneDef flight(std::vector<ParticleSourceDef::Item> items, bool clusters, double dt) {
  // Soft contacts: no contact happens, and the stable limit stays above the coarse steps.
  SceneDef d = test::scene(material(1e2, 5e1, 0.5), {list_source(std::move(items), clusters)});
  d.gravity_m_per_s2 = {0, 0, -kG};
  d.time_step.dt_s = dt;
  d.domain.min = Vec3d{-10, -10, -10};
  d.domain.max = Vec3d{10, 10, 10};
  return d;
}

void run_steps(Simulation& sim, int n) {
  for (int k = 0; k < n; ++k) step(sim);
}

TEST(LeapfrogStart, FreeFallFromRestIsExact) {
  // The case: z0 = 1 m, 1000 steps of 1e-5 s. Exact: 1 - g t^2 / 2 = 0.9995095.
  Simulation sim = build_simulation(flight({item({0, 0, 1}, 0.05)}, false, 1e-5));
  run_steps(sim, 1000);
  const double t = time_s(sim);
  EXPECT_NEAR(particles(sim).z[0], 1.0 - 0.5 * kG * t * t, 1e-13);
  EXPECT_NEAR(particles(sim).z[0], 0.9995095, 1e-13);
  // The stored velocity is the half-step one, v(t - dt/2).
  EXPECT_NEAR(particles(sim).vz[0], -kG * (t - 0.5 * 1e-5), 1e-13);
  EXPECT_LT(std::abs(energies(sim).relative_residual()), 1e-10);
}

TEST(LeapfrogStart, LaunchedSphereFollowsTheParabolaAtAnyStep) {
  // 5 m/s at 53.13 deg (3, 0, 4): range, apex and time of flight are those of the
  // parabola for a coarse and a fine step alike (the old start was off by g t dt / 2).
  for (const double dt : {1e-3, 1e-4}) {
    Simulation sim = build_simulation(flight({item({0, 0, 0}, 0.05, {3, 0, 4})}, false, dt));
    const int n = static_cast<int>(std::lround(0.5 / dt));
    run_steps(sim, n);
    const double t = time_s(sim);
    const ParticleView p = particles(sim);
    EXPECT_NEAR(p.x[0], 3.0 * t, 1e-12) << "dt " << dt;
    EXPECT_NEAR(p.z[0], 4.0 * t - 0.5 * kG * t * t, 1e-12) << "dt " << dt;
    EXPECT_NEAR(p.vz[0], 4.0 - kG * (t - 0.5 * dt), 1e-12) << "dt " << dt;
    // The ledger starts at the level of the equivalent v^{-1/2} (LedgerStart): without
    // that the residual would be about g dt / (2 |v|), 1e-3 at dt = 1e-3.
    EXPECT_LT(std::abs(energies(sim).relative_residual()), 1e-10) << "dt " << dt;
  }
}

TEST(LeapfrogStart, ClusterCentroidFollowsTheParabolaAndKeepsItsSpin) {
  const double dt = 1e-4;
  Simulation sim = build_simulation(flight({item({0, 0, 0}, 0.05, {1, 2, 3}, {0, 5, 0}, {1, 0, 0})}, true, dt));
  const double w0 = clusters(sim).wy[0];
  run_steps(sim, 2000);
  const double t = time_s(sim);
  const ClusterView c = clusters(sim);
  EXPECT_NEAR(c.x[0], 1.0 * t, 1e-12);
  EXPECT_NEAR(c.y[0], 2.0 * t, 1e-12);
  EXPECT_NEAR(c.z[0], 3.0 * t - 0.5 * kG * t * t, 1e-12);
  // No torque: about a principal axis the spin stays, to the rotation update's
  // O((w dt)^2) (w dt = 5e-4 rad here).
  EXPECT_NEAR(c.wy[0], w0, 1e-6 * std::abs(w0));
  EXPECT_LT(std::abs(energies(sim).relative_residual()), 1e-9);
}

TEST(LeapfrogStart, AChangeOfStepKeepsTheParabolaExact) {
  // Variable-step leapfrog: the kick across a change is (dt_old + dt_new) / 2, which is
  // exact for a constant force.
  Simulation sim = build_simulation(flight({item({0, 0, 0}, 0.05, {3, 0, 4})}, false, 1e-4));
  run_steps(sim, 1000);
  set_time_step(sim, 2.5e-4);
  run_steps(sim, 1000);
  const double t = time_s(sim);
  EXPECT_NEAR(t, 0.35, 1e-12);
  EXPECT_NEAR(particles(sim).x[0], 3.0 * t, 1e-12);
  EXPECT_NEAR(particles(sim).z[0], 4.0 * t - 0.5 * kG * t * t, 1e-12);
}

TEST(LeapfrogStart, ACheckpointBeforeTheFirstStepRestartsWithTheHalfKick) {
  const auto dir = std::filesystem::temp_directory_path() / "voidspan_leapfrog_start";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "step0.bin").string();
  const SceneDef d = flight({item({0, 0, 0}, 0.05, {3, 0, 4})}, false, 1e-4);
  Simulation straight = build_simulation(d);
  write_checkpoint(straight, path);
  run_steps(straight, 500);
  Simulation restarted = build_simulation(d);
  read_checkpoint(restarted, path);
  run_steps(restarted, 500);
  // Bitwise: the same first step (dt/2 kick) and the same ledger start.
  EXPECT_EQ(particles(straight).z[0], particles(restarted).z[0]);
  EXPECT_EQ(particles(straight).vz[0], particles(restarted).vz[0]);
  EXPECT_EQ(energies(straight).residual(), energies(restarted).residual());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace voidspan::dem
