// Energy: an undamped frictionless gas of spheres in a box conserves KE + elastic
// energy; a damped, frictional settling bed closes the ledger of fem-dem §4.12:
//   W_gravity + W_walls = dE_kin + dE_elastic + W_friction + W_viscous + W_local.
#include <gtest/gtest.h>

#include <array>

#include <cmath>

#include "dem_fem/core/simulation_state.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;
// Leapfrog with half-step velocities: the energy measure oscillates by O((w dt)^2)
// ~ 0.2 % at safety 0.05 during collisions, without drift.
constexpr double kConservationTol = 5e-3;
// fem-dem §3.11.13 / §4.12: the ledger closes within 1-2 %.
constexpr double kLedgerTol = 0.02;
// Second-order ledger (dem_fem/diagnostics/energy.h): the residual falls ~4x when dt
// halves. Measured 3.4-4.4 on the cases below; 3 leaves room for the O(dt^3)
// remainder and for contact events that differ between the two runs.
constexpr double kOrderRatio = 3.0;

/// Relative ledger residual after `time_s` of `d` at dt = `dt` (explicit dt_s).
double residual_at(SceneDef d, double dt, double time_s) {
  d.time_step.dt_s = dt;
  Simulation sim = build_simulation(d);
  run_for_steps(sim, std::llround(time_s / dt));
  return energies(sim).relative_residual();
}

double default_dt(const SceneDef& d) {
  Simulation sim = build_simulation(d);
  return time_step_s(sim);
}

/// One sphere (no pair contacts: only the wall kernel, whatever the pair kernel does)
/// thrown spinning into a box: impacts, sliding, rolling, dashpots and local damping.
SceneDef bouncing_sphere() {
  MaterialDef m = material(1e5, 5e4, 0.3);
  m.viscous.mode = ViscousDampingDef::Mode::ratio;
  m.viscous.normal = 0.3;
  m.viscous.tangential = 0.2;
  SceneDef d = scene(m, {list_source({item({0.03, 0.05, 0.08}, 0.02, {1.2, 0.4, -0.5}, {0, 40, 0})})},
                     {box({0, 0, 0}, {0.1, 0.1, 0.1})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.damping.local_alpha = 0.1;
  return d;
}

TEST(EnergyBalance, UndampedFrictionlessGasConserves) {
  SceneDef d = scene(material(1e5, 0.0, 0.0), {random_cloud(7, 60, {0, 0, 0}, {0.15, 0.15, 0.15}, 0.015, 0.02)},
                     {box({0, 0, 0}, {0.15, 0.15, 0.15})});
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
  run_for_steps(sim, 6000);
  const EnergyLedger e = energies(sim);
  EXPECT_GT(e.work_gravity, 0.0);
  EXPECT_GT(e.friction_dissipation, 0.0);
  EXPECT_GT(e.viscous_dissipation, 0.0);
  EXPECT_GT(e.local_damping_dissipation, 0.0);
  EXPECT_LT(e.relative_residual(), kLedgerTol) << "residual " << e.residual() << " J of W_g " << e.work_gravity;
  // Second-order ledger: 0.08 % measured (was 1.2 %).
  EXPECT_LT(e.relative_residual(), 2e-3);
}

// Root cause of the former O(dt) residual: contact heat booked with v^{n-1/2} while the
// leapfrog works through (v^{n-1/2} + v^{n+1/2})/2, and the tangential spring released
// at separation not booked. Wall contacts only: the wall kernel books its share.
TEST(EnergyBalance, WallContactLedgerIsSecondOrder) {
  const SceneDef d = bouncing_sphere();
  const double dt = default_dt(d);
  // One body: which contact events fall on which step changes with dt, so a single
  // halving is noisy (measured ratios 2.3-8.8 between dt and dt/8); over two halvings
  // r(dt)/r(dt/4) = 12.2 (ideal 16), asserted > kOrderRatio^2.
  const double r1 = residual_at(d, dt, 0.4), r4 = residual_at(d, 0.25 * dt, 0.4);
  EXPECT_LT(r1, 5e-3);  // 3.2e-3 measured
  EXPECT_GT(r1 / r4, kOrderRatio * kOrderRatio) << "r(dt) = " << r1 << ", r(dt/4) = " << r4;
}

/// A settling bed's residual after 0.25 s at the default dt is below `bound` and drops
/// by more than kOrderRatio when dt is halved.
void expect_settling_second_order(const SceneDef& d, double bound) {
  const double dt = default_dt(d);
  const double r1 = residual_at(d, dt, 0.25), r2 = residual_at(d, 0.5 * dt, 0.25);
  EXPECT_LT(r1, bound);
  EXPECT_GT(r1 / r2, kOrderRatio) << "r(dt) = " << r1 << ", r(dt/2) = " << r2;
}

// The same with sphere-sphere contacts: a damped, viscous, frictional settling bed.
// Measured: r(dt) 1.5e-3, r(dt/2) 3.9e-4, r(dt/4) 1.1e-4.
TEST(EnergyBalance, SettlingLedgerIsSecondOrder) { expect_settling_second_order(settling_bed(60, 3, 0.2, true), 3e-3); }

// Undamped, frictional: slip heat only (was 10 % at safety 0.2, halving with dt).
// Measured: r(dt) 5.7e-4, r(dt/2) 2.1e-5, r(dt/4) 6.0e-6.
TEST(EnergyBalance, FrictionalUndampedLedgerIsSecondOrder) {
  expect_settling_second_order(settling_bed(60, 5, 0.0, false), 1.5e-3);
}

// A state read with overlaps (e.g. a packing file) stores elastic energy before any
// force evaluation: the ledger must start from it. Two frictionless spheres overlapping
// by 0.2 mm at rest, no gravity: the release turns k_n delta^2 / 2 into kinetic energy.
// The first step kicks by dt/2 from rest, so the trajectory is the exact leapfrog of a
// release at t = 0; the ledger's start for a contact touching then carries a one-time
// offset of order (omega dt)^2 (the kernels' by-parts normal-spring centring assumes a
// v^{-1/2} the first step does not have), second order in dt: measured 0.98 % at the
// default dt, 0.087 % at dt/2.
double initial_overlap_residual(double dt_factor, double& kinetic_over_elastic) {
  const double d = 0.02, overlap = 2e-4, kn = 1e5;
  SceneDef s = scene(material(kn, 0.0, 0.0), {list_source({item({0, 0, 0}, d), item({d - overlap, 0, 0}, d)})});
  Simulation probe = build_simulation(s);
  s.time_step.dt_s = dt_factor * time_step_s(probe);
  Simulation sim = build_simulation(s);
  const EnergyLedger e0 = energies(sim);
  EXPECT_NEAR(e0.initial_elastic, 0.5 * kn * overlap * overlap, 1e-3 * 0.5 * kn * overlap * overlap);
  run_for_steps(sim, static_cast<std::int64_t>(2000 / dt_factor));  // well past separation
  const EnergyLedger e = energies(sim);
  EXPECT_EQ(e.elastic_contact, 0.0);
  kinetic_over_elastic = e.kinetic() / e0.initial_elastic;
  return e.relative_residual();
}

TEST(EnergyBalance, InitialOverlapsStartTheLedger) {
  double ratio1 = 0, ratio2 = 0;
  const double r1 = initial_overlap_residual(1.0, ratio1), r2 = initial_overlap_residual(0.5, ratio2);
  // The release gives back the stored energy (before the ledger counted the initial
  // overlaps it missed all of it: 100 %).
  EXPECT_NEAR(ratio1, 1.0, 2e-2);
  EXPECT_NEAR(ratio2, 1.0, 5e-3);
  EXPECT_LT(r1, 1.5e-2);
  EXPECT_GT(r1 / r2, 3.0) << "second order: r(dt) = " << r1 << ", r(dt/2) = " << r2;
}

TEST(EnergyBalance, MovingWallWorkEntersTheLedger) {
  SceneDef d = settling_bed(40, 5, 0.1, true);
  d.sources[0].box_max[2] = 0.045;  // all below the piston
  d.walls.push_back(plane({0, 0, 0.05}, {0, 0, -1}, "piston"));
  d.walls.back().velocity_m_per_s = {0, 0, -0.2};
  Simulation sim = build_simulation(d);
  run_for_steps(sim, 4000);
  const EnergyLedger e = energies(sim);
  EXPECT_GT(e.work_walls, 0.0);
  EXPECT_LT(e.relative_residual(), kLedgerTol);
  const auto w = walls(sim);
  EXPECT_EQ(w.back().name, "piston");
  EXPECT_GT(w.back().force[2], 0.0) << "particles push the piston up";
}

// The work of gravity is a state function of the leapfrog (dem_fem/diagnostics/energy.cpp):
// in free fall it must equal the kinetic energy change to round-off, also across a change
// of dt and after a sphere has left the run (policy "remove"), which banks its share.
SceneDef free_fall(DomainDef::LeavePolicy policy) {
  SceneDef d = scene(material(1e6, 5e5, 0.5),
                     {list_source({item({0, 0, 0.2}, 0.02, {0.3, 0, 0.0}), item({1, 0, 0.9}, 0.03, {0, -0.2, 5.0})})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.domain.min = Vec3d{-0.5, -0.5, -0.1};
  d.domain.max = Vec3d{1.5, 0.5, 5.0};
  d.domain.leave_policy = policy;
  d.time_step.dt_s = 1e-4;
  return d;
}

double sphere_kinetic(const ParticleView& v, std::size_t i, double mass) {
  return 0.5 * mass * (v.vx[i] * v.vx[i] + v.vy[i] * v.vy[i] + v.vz[i] * v.vz[i]);
}

TEST(EnergyBalance, GravityWorkIsExactAcrossATimeStepChange) {
  for (const bool ledger : {true, false}) {  // a state function: exact without the ledger too
    SceneDef d = free_fall(DomainDef::LeavePolicy::error);
    d.output.energy_ledger = ledger;
    Simulation sim = build_simulation(d);
    for (int k = 0; k < 1500; ++k) step(sim);
    // The ledger's start: the kinetic energy at the level v^{-1/2} of the leapfrog the
    // first half kick makes of the given v(0) (diagnostics/energy.h, LedgerStart).
    const double k0 = energies(sim).initial_kinetic;
    set_time_step(sim, 0.37e-4, false);
    for (int k = 0; k < 1500; ++k) step(sim);
    const EnergyLedger e = energies(sim);
    ASSERT_GT(std::fabs(e.work_gravity), 0.1) << "ledger " << ledger;  // one sphere falls, the other rises
    EXPECT_NEAR(e.work_gravity, e.kinetic() - k0, 1e-12 * std::fabs(e.work_gravity)) << "ledger " << ledger;
  }
}

TEST(EnergyBalance, GravityWorkOfARemovedSphereStays) {
  Simulation sim = build_simulation(free_fall(DomainDef::LeavePolicy::remove));
  const auto& st = sim.state();
  const double m0 = 1.0 / st.p.inv_mass[0], m1 = 1.0 / st.p.inv_mass[1];
  const auto id_of = [&](std::size_t i) { return particles(sim).id[i]; };
  const std::size_t a = id_of(0) == 0 ? 0 : 1, b = 1 - a;
  // The start level of each sphere's kinetic energy: at v^{-1/2} = 2 v(0) - v^{1/2}
  // (the first step kicks by dt/2; diagnostics/energy.h, LedgerStart).
  const ParticleView given = particles(sim);
  const std::array<double, 6> v0 = {given.vx[0], given.vy[0], given.vz[0], given.vx[1], given.vy[1], given.vz[1]};
  step(sim);
  const auto start_kinetic = [&](std::size_t i, double m) {
    const ParticleView v1 = particles(sim);
    const double ex = 2 * v0[3 * i] - v1.vx[i], ey = 2 * v0[3 * i + 1] - v1.vy[i], ez = 2 * v0[3 * i + 2] - v1.vz[i];
    return 0.5 * m * (ex * ex + ey * ey + ez * ez);
  };
  const double ka0 = start_kinetic(a, a == 0 ? m0 : m1);
  const double kb0 = start_kinetic(b, b == 0 ? m0 : m1);
  const double mb = b == 0 ? m0 : m1;
  // Sphere id 0 falls below z = -0.1 after ~2470 steps and is removed; its kinetic energy when it left is
  // that of the step before plus the last kick (free fall).
  double ka_left = -1.0;
  for (int k = 0; k < 4000 && ka_left < 0; ++k) {
    const ParticleView before = particles(sim);
    std::size_t ia = before.id[0] == 0 ? 0 : 1;
    const double vx = before.vx[ia], vy = before.vy[ia], vz = before.vz[ia] - 9.81 * time_step_s(sim);
    step(sim);
    if (particles(sim).size() == 1) ka_left = 0.5 * (a == 0 ? m0 : m1) * (vx * vx + vy * vy + vz * vz);
  }
  ASSERT_GT(ka_left, 0.0) << "sphere 0 must leave the domain";
  ASSERT_EQ(particles(sim).id[0], 1);
  for (int k = 0; k < 200; ++k) step(sim);
  const double expected = (ka_left - ka0) + (sphere_kinetic(particles(sim), 0, mb) - kb0);
  EXPECT_NEAR(energies(sim).work_gravity, expected, 1e-11 * std::fabs(expected));
}

}  // namespace
}  // namespace voidspan::dem
