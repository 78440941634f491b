// The unbalanced-force stop (fem-dem §3.4) means "the packing carries its weight" only
// once a contact network exists. A cloud in free fall with one hard impact has a ratio
// of m g over the impact's force, far below 0.01: the stop must wait for a mean
// coordination of 1 (contact_network_formed). Found on the faithful paper column, whose
// deposition stopped at 0.087 s with one contact and n = 0.85.
#include <gtest/gtest.h>

#include <algorithm>

#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem::test {
namespace {

constexpr double kD = 0.02;
constexpr int kCloud = 1000;

/// 1000 spheres high in a 0.12 m box with a floor, and two spheres near the floor
/// thrown at each other at 2 m/s: the only contact while the cloud falls. The ratio is
/// then about m g / F_impact + 2 / N_bodies (the pair's own resultant).
SceneDef falling_cloud_with_impact() {
  SceneDef d = scene(material(1e5, 5e4, 0.5), {random_cloud(3, kCloud, {0, 0, 0.5}, {0.12, 0.12, 2.5}, kD, kD),
                                                list_source({item({0.06 - 0.0105, 0.06, 0.1}, kD, {2, 0, 0}),
                                                             item({0.06 + 0.0105, 0.06, 0.1}, kD, {-2, 0, 0})})},
                     {box({0, 0, 0}, {0.12, 0.12, 2.5})});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.damping.local_alpha = 0.3;
  return d;
}

TEST(UnbalancedForceStop, AFallingCloudWithOneImpactHasATinyRatioButNoNetwork) {
  Simulation sim = build_simulation(falling_cloud_with_impact());
  double lowest = 1.0;
  bool network = false;
  for (int k = 0; k < 400; ++k) {  // the impact comes and goes in these steps
    step(sim);
    if (contact_count(sim) > 0) {
      lowest = std::min(lowest, unbalanced_force_ratio(sim));
      network = network || contact_network_formed(sim);
    }
  }
  // The ratio alone would have stopped here (measured: well below 1e-2).
  EXPECT_LT(lowest, 1e-2);
  EXPECT_FALSE(network);
}

TEST(UnbalancedForceStop, AFallingCloudRunsToItsGuard) {
  Simulation sim = build_simulation(falling_cloud_with_impact());
  RunDef r;
  r.unbalanced_force_ratio = 1e-2;
  r.max_time_s = 0.1;  // the cloud falls 0.05 m: nowhere near the floor
  const RunSummary sum = run(sim, r);
  EXPECT_EQ(sum.reason, StopReason::max_steps);
  const auto z = particles(sim).z;
  EXPECT_EQ(std::count_if(z.begin(), z.end(), [](double h) { return h > 0.4; }), kCloud);  // all still falling
}

TEST(UnbalancedForceStop, ALandedBedStopsOnTheRatio) {
  Simulation sim = build_simulation(settling_bed(200, 7, 0.3, false));
  RunDef r;
  r.unbalanced_force_ratio = 1e-2;
  r.max_time_s = 5.0;
  const RunSummary sum = run(sim, r);
  ASSERT_EQ(sum.reason, StopReason::unbalanced_force);
  EXPECT_TRUE(contact_network_formed(sim));
  EXPECT_GE(coordination_number(sim), 1.0);
  EXPECT_LT(max_particle_speed(sim), 0.1);
}

}  // namespace
}  // namespace voidspan::dem::test
