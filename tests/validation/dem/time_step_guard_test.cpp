// Time-step guard (fem-dem §3.3, §4.9): a precompressed 1-D chain of 20 spheres between
// two walls. The estimate sqrt(2) sqrt(m / sum k) equals sqrt(m/k) here, the exact limit
// of the fixed-fixed chain is sqrt(m/k) / sin(20 pi / 42) = 1.0028 x that: 1.05 x the
// estimate must diverge, 0.9 x must stay bounded; a user dt above the estimate is an
// input error naming the limiting sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_fem/def/errors.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;
constexpr int kSpheres = 20;
constexpr double kD = 0.02, kOverlap = 2e-4;
// "Diverges": energy grows by more than this factor within 3000 steps (an unstable mode
// at 1.05 x grows by ~1.8 per step, so this is reached within tens of steps).
constexpr double kDivergenceFactor = 1e3;
// "Bounded": the leapfrog energy measure oscillates but the late maximum does not exceed
// the early maximum by more than this factor.
constexpr double kBoundedFactor = 1.5;

SceneDef chain() {
  std::vector<ParticleSourceDef::Item> items;
  const double pitch = kD - kOverlap;
  for (int k = 0; k < kSpheres; ++k) {
    // Tiny deterministic velocity pattern exciting every mode.
    const double v = 1e-4 * std::sin(1.0 + 2.7 * k);
    items.push_back(item({kD / 2 - kOverlap + k * pitch, 0, 0}, kD, {v, 0, 0}));
  }
  const double xmax = kD / 2 - kOverlap + (kSpheres - 1) * pitch + kD / 2 - kOverlap;
  SceneDef d = scene(material(1e5, 0.0, 0.0), {list_source(items, false, Mobility::no_rotation)},
                     {plane({0, 0, 0}, {1, 0, 0}, "left"), plane({xmax, 0, 0}, {-1, 0, 0}, "right")});
  return d;
}

double total_energy(const Simulation& sim) {
  const EnergyLedger e = energies(sim);
  return e.kinetic() + e.elastic_contact;
}

/// Max energy over the first and the second half of the run (NaN -> infinity).
std::pair<double, double> run_at(double factor) {
  Simulation sim = build_simulation(chain());
  const double crit = time_step_estimate(sim).critical_s;
  set_time_step(sim, factor * crit, /*allow_unstable=*/true);
  double early = 0, late = 0;
  try {
    for (int k = 0; k < 3000; ++k) {
      step(sim);
      const double e = total_energy(sim);
      if (!std::isfinite(e)) return {early, INFINITY};
      (k < 1500 ? early : late) = std::max(k < 1500 ? early : late, e);
    }
  } catch (const SimulationFailure&) {
    return {early, INFINITY};
  }
  return {early, late};
}

TEST(TimeStepGuard, EstimateMatchesChainLimit) {
  Simulation sim = build_simulation(chain());
  const double m = 2650 * 4.0 / 3.0 * 3.14159265358979 * 1e-6;
  EXPECT_NEAR(time_step_estimate(sim).critical_s / std::sqrt(m / 1e5), 1.0, 1e-9);
}

TEST(TimeStepGuard, AboveCriticalDiverges) {
  Simulation sim = build_simulation(chain());
  const double e0 = total_energy(sim);
  const auto [early, late] = run_at(1.05);
  EXPECT_GT(std::max(early, late), kDivergenceFactor * e0);
}

TEST(TimeStepGuard, BelowCriticalStaysBounded) {
  const auto [early, late] = run_at(0.9);
  EXPECT_LT(late, kBoundedFactor * early);
}

TEST(TimeStepGuard, UserDtAboveLimitIsAnInputErrorNamingTheSphere) {
  SceneDef d = chain();
  d.time_step.dt_s = 1.0;
  EXPECT_TRUE(contains_all(scene_error(d), {"/time_step/dt_s", "sphere id", "default"}));
}

}  // namespace
}  // namespace voidspan::dem
