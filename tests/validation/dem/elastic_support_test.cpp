// Elastic supports (sources[].elastic_support, fem-dem §3.8): a sphere on its spring
// settles at z_0 - m g / k_s and oscillates at sqrt(k_s / m); a bed on a supported grid
// is carried by the springs (their forces sum to its weight); the energy ledger closes
// with the support's energy and centring in it. A lowered support (lower_supports, the
// trapdoor moved down at a controlled rate) carries its sphere down with it, stops at
// its depth, and does the work -m g D of a quasi-static descent, the ledger closed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem_fem/support/elastic_support.h"
#include "dem_fem/core/simulation_state.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem::test {
namespace {

constexpr double kD = 0.04, kE = 2.5e8, kH = 0.5, kArea = kD * kD;  // the paper's subsoil (fem-dem §3.8)
constexpr double kKs = kE * kArea / kH;                                // 8e5 N/m
const double kMass = 2650.0 * std::numbers::pi / 6.0 * kD * kD * kD;

ParticleSourceDef supported(std::vector<ParticleSourceDef::Item> items) {
  ParticleSourceDef s = list_source(std::move(items), false, Mobility::vertical_only);
  s.elastic_support = ElasticSupportDef{kE, kH, kArea};
  return s;
}

SceneDef one_sphere(double alpha) {
  SceneDef d = scene(material(1e5, 5e4, 0.5), {supported({item({0, 0, 0.02}, kD)})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.damping.local_alpha = alpha;
  return d;
}

TEST(ElasticSupport, ASphereSettlesWhereItsSpringCarriesItsWeight) {
  Simulation sim = build_simulation(one_sphere(0.7));
  const std::vector<std::string> names = stage_names(sim);
  EXPECT_NE(std::find(names.begin(), names.end(), "support"), names.end());
  RunDef r;
  r.steps = 20000;
  run(sim, r);
  const double settlement = kMass * 9.81 / kKs;  // 1.09e-6 m
  EXPECT_NEAR(particles(sim).z[0], 0.02 - settlement, 1e-9 * settlement);
  EXPECT_NEAR(support_force_sum(sim.state()), kMass * 9.81, 1e-9 * kMass * 9.81);
}

TEST(ElasticSupport, AnUndampedSphereOscillatesAtItsNaturalFrequency) {
  SceneDef d = one_sphere(0.0);
  const double period = 2.0 * std::numbers::pi * std::sqrt(kMass / kKs);
  d.time_step.dt_s = period / 400.0;  // leapfrog period error (w dt)^2 / 24 = 1e-5
  Simulation sim = build_simulation(d);
  const double z_eq = 0.02 - kMass * 9.81 / kKs;
  // Upward crossings of z_eq, interpolated linearly: 20 periods.
  std::vector<double> crossings;
  double prev = particles(sim).z[0] - z_eq;
  while (crossings.size() < 21) {
    step(sim);
    const double now = particles(sim).z[0] - z_eq;
    if (prev < 0.0 && now >= 0.0) crossings.push_back(time_s(sim) - time_step_s(sim) * now / (now - prev));
    prev = now;
  }
  EXPECT_NEAR((crossings.back() - crossings.front()) / 20.0, period, 1e-3 * period);
  // Undamped: gravity's work goes into kinetic and spring energy only.
  const EnergyLedger e = energies(sim);
  EXPECT_GT(e.support_elastic, 0.0);
  // The leapfrog keeps K + U - k/4 (u dt)^2: a bounded (w dt)^2 / 4 = 6e-5 of the energy.
  EXPECT_LT(e.relative_residual(), 1e-4) << "residual " << e.residual() << " J";
}

TEST(ElasticSupport, ABedOnASupportedGridIsCarriedByTheSprings) {
  // A 4 x 4 grid of supported spheres and a 3 x 3 layer of free spheres in its pockets,
  // between frictionless walls (they carry no weight).
  std::vector<ParticleSourceDef::Item> grid, bed;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) grid.push_back(item({kD * (i + 0.5), kD * (j + 0.5), 0.02}, kD));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) bed.push_back(item({kD * (i + 1), kD * (j + 1), 0.02 + 0.75 * kD}, kD));
  SceneDef d = scene(material(1e5, 5e4, 0.5), {supported(grid), list_source(bed)},
                     {plane({0, 0, 0}, {1, 0, 0}, "x0"), plane({4 * kD, 0, 0}, {-1, 0, 0}, "x1"),
                      plane({0, 0, 0}, {0, 1, 0}, "y0"), plane({0, 4 * kD, 0}, {0, -1, 0}, "y1")});
  MaterialDef wall = material(1e5, 5e4, 0.0);
  wall.name = "wall";
  d.materials.push_back(wall);
  for (WallDef& w : d.walls) w.material = "wall";
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.damping.local_alpha = 0.5;
  Simulation sim = build_simulation(d);
  RunDef r;
  r.unbalanced_force_ratio = 1e-9;
  r.max_steps = 400000;
  const RunSummary sum = run(sim, r);
  ASSERT_EQ(sum.reason, StopReason::unbalanced_force);
  EXPECT_GT(sum.steps_run, 1000);
  const double weight = 25 * kMass * 9.81;
  EXPECT_NEAR(support_force_sum(sim.state()), weight, 1e-6 * weight);
  // Measured 9.4e-4 (1590 steps of a damped drop onto the grid; the undamped spring alone: 6e-5).
  EXPECT_LT(sum.energies.relative_residual(), 2e-3) << "residual " << sum.energies.residual() << " J";
}

RegionDef everywhere() {
  RegionDef r;
  r.min = {-1, -1, -1};
  r.max = {1, 1, 1};
  return r;
}

TEST(LoweredSupport, ASphereFollowsItsSupportDownAndStopsAtTheDepth) {
  Simulation sim = build_simulation(one_sphere(0.7));
  RunDef settle;
  settle.steps = 20000;
  run(sim, settle);
  const double z_rest = particles(sim).z[0], depth = 0.01, speed = 0.05;
  ASSERT_EQ(lower_supports(sim, everywhere(), std::nullopt, speed, depth), 1);
  RunDef half;
  half.time_s = 0.5 * depth / speed;
  run(sim, half);
  // Moving: the sphere rides on its spring, 5 mm down, give or take the oscillation the
  // start set off (amplitude v / w = 17 um; local damping, which opposes the velocity,
  // not the motion relative to the support, does not damp it while both move down).
  const double amplitude = speed / std::sqrt(kKs / kMass);
  EXPECT_NEAR(z_rest - particles(sim).z[0], 0.5 * depth, amplitude);
  RunDef rest;
  rest.time_s = depth / speed;  // the second half, then as long again at rest
  run(sim, rest);
  EXPECT_NEAR(z_rest - particles(sim).z[0], depth, 1e-6 * depth) << "it stops at the depth, not below";
  EXPECT_NEAR(support_force_sum(sim.state()), kMass * 9.81, 1e-6 * kMass * 9.81);
  EXPECT_EQ(lower_supports(sim, RegionDef{RegionDef::Kind::box, {5, 5, 5}, {6, 6, 6}}, std::nullopt, speed, depth), 0)
      << "a region without supported spheres lowers nothing";
}

TEST(LoweredSupport, ItsWorkIsTheLoweredWeightAndTheLedgerCloses) {
  SceneDef d = one_sphere(0.7);
  d.time_step.dt_s = 2.0 * std::numbers::pi * std::sqrt(kMass / kKs) / 400.0;
  Simulation sim = build_simulation(d);
  RunDef settle;
  settle.steps = 20000;
  run(sim, settle);
  set_local_damping(sim, 0.0);  // undamped from here: the ledger has nothing to hide in
  const EnergyLedger e0 = energies(sim);
  const double depth = 0.02, speed = 0.1;
  // The sphere ends within the oscillation's amplitude of D below: gravity's work too.
  const double amplitude_share = 2.0 * speed / std::sqrt(kKs / kMass) / depth;
  ASSERT_EQ(lower_supports(sim, everywhere(), std::nullopt, speed, depth), 1);
  RunDef r;
  r.time_s = 1.5 * depth / speed;
  const EnergyLedger e = run(sim, r).energies;
  // The supports take out the lowered weight's work less the energy of the oscillation
  // the start and the stop set off (each of amplitude v / w: together at most 2 m v^2,
  // 10 % here; measured 1.75e-3 J of 1.74e-2 J).
  const double weight_work = kMass * 9.81 * depth, jerks = 2.0 * kMass * speed * speed;
  const double left = e.work_walls - e0.work_walls + weight_work;
  EXPECT_GT(left, 0.0);
  EXPECT_LT(left, jerks);
  EXPECT_NEAR(e.work_gravity - e0.work_gravity, weight_work, amplitude_share * weight_work);
  // Without the anchor's terms the residual would be the whole lowered weight.
  EXPECT_LT(std::abs(e.residual() - e0.residual()), 1e-4 * weight_work)
      << "residual " << e.residual() - e0.residual() << " J of " << weight_work << " J";
}

TEST(LoweredSupport, TheRejectedSpeedsAndDepthsAreNamed) {
  Simulation sim = build_simulation(one_sphere(0.7));
  EXPECT_THROW(lower_supports(sim, everywhere(), std::nullopt, 0.0, 0.01), SceneError);
  EXPECT_THROW(lower_supports(sim, everywhere(), std::nullopt, 0.1, -1.0), SceneError);
  EXPECT_THROW(lower_supports(sim, everywhere(), std::nullopt, std::nan(""), 0.01), SceneError);
  EXPECT_THROW(lower_supports(sim, everywhere(), std::string("clay"), 0.1, 0.01), SceneError);
}

}  // namespace
}  // namespace voidspan::dem::test
