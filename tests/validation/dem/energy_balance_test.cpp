// Energy: an undamped frictionless gas of spheres in a box conserves KE + elastic
// energy; a damped, frictional settling bed closes the ledger of fem-dem §4.12:
//   W_gravity + W_walls = dE_kin + dE_elastic + W_friction + W_viscous + W_local.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_fem/scene/simulation_state.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;
// Leapfrog with half-step velocities: the energy measure oscillates by O((w dt)^2)
// ~ 0.2 % at safety 0.05 during collisions, without drift.
constexpr double kConservationTol = 5e-3;
// fem-dem §3.11.13 / §4.12: the ledger closes within 1-2 %.
constexpr double kLedgerTol = 0.02;

TEST(EnergyBalance, UndampedFrictionlessGasConserves) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::random_cloud;
  s.seed = 7;
  s.count = 60;
  s.box_min = {0, 0, 0};
  s.box_max = {0.15, 0.15, 0.15};
  s.diameter_min_m = 0.015;
  s.diameter_max_m = 0.02;
  SceneDef d = scene(material(1e5, 0.0, 0.0), {s}, {box({0, 0, 0}, {0.15, 0.15, 0.15})});
  d.time_step.safety_factor = 0.05;
  Simulation sim = build_simulation(d);
  // Give every sphere a deterministic velocity.
  auto& p = sim.state().p;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = std::sin(1.3 * static_cast<double>(i));
    p.vy[i] = std::cos(0.7 * static_cast<double>(i));
    p.vz[i] = std::sin(2.1 * static_cast<double>(i) + 0.4);
  }
  auto total = [&] { const EnergyLedger e = energies(sim); return e.kinetic() + e.elastic_contact; };
  const double e0 = total();
  std::int64_t touched = 0;
  double worst = 0;
  for (int k = 0; k < 4000; ++k) {
    step(sim);
    touched += contact_count(sim) + static_cast<std::int64_t>(contacts(sim).size());
    worst = std::max(worst, std::fabs(total() / e0 - 1.0));
  }
  EXPECT_GT(touched, 100) << "the gas must collide";
  EXPECT_LT(worst, kConservationTol);
}

TEST(EnergyBalance, DampedSettlingLedgerCloses) {
  SceneDef d = settling_bed(150, 3, 0.2, true);
  Simulation sim = build_simulation(d);
  RunDef r;
  r.steps = 6000;
  run(sim, r);
  const EnergyLedger e = energies(sim);
  EXPECT_GT(e.work_gravity, 0.0);
  EXPECT_GT(e.friction_dissipation, 0.0);
  EXPECT_GT(e.viscous_dissipation, 0.0);
  EXPECT_GT(e.local_damping_dissipation, 0.0);
  EXPECT_LT(e.relative_residual(), kLedgerTol) << "residual " << e.residual() << " J of W_g " << e.work_gravity;
}

TEST(EnergyBalance, MovingWallWorkEntersTheLedger) {
  SceneDef d = settling_bed(40, 5, 0.1, true);
  d.sources[0].box_max[2] = 0.045;  // all below the piston
  d.walls.push_back(plane({0, 0, 0.05}, {0, 0, -1}, "piston"));
  d.walls.back().velocity_m_per_s = {0, 0, -0.2};
  Simulation sim = build_simulation(d);
  RunDef r;
  r.steps = 4000;
  run(sim, r);
  const EnergyLedger e = energies(sim);
  EXPECT_GT(e.work_walls, 0.0);
  EXPECT_LT(e.relative_residual(), kLedgerTol);
  const auto w = walls(sim);
  EXPECT_EQ(w.back().name, "piston");
  EXPECT_GT(w.back().force[2], 0.0) << "particles push the piston up";
}

}  // namespace
}  // namespace voidspan::dem
