// Stress-controlled walls (fem-dem §3.6, §4.11: "the stress servo must hold σ_target
// within 0.1 %"): a loose cloud in a box whose six faces are servo-controlled is
// compressed isotropically to a known stress, which every face then holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dem_fem/def/errors.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

constexpr double kTarget = 10e3;  // [Pa], the paper's confining stress
/// fem-dem §4.11: the servo holds the target within 0.1 % once the sample is at rest.
constexpr double kHoldTolerance = 1e-3;
/// The gain closes half the force error per step against the contacts' stiffness, which
/// is stiffer than the packing behind them: the stress may pass the target only by the
/// rattle of a settling packing, bounded here at 2 %.
constexpr double kOvershootTolerance = 0.02;

SceneDef servo_box(double gain) {
  MaterialDef m = material(2e5, 1e5, 0.3);
  WallDef b = box({0, 0, 0}, {0.12, 0.12, 0.12});
  for (auto& f : b.face_control) {
    f.mode = WallControlDef::Mode::stress;
    f.stress_Pa = kTarget;
    f.gain = gain;
    f.max_speed_m_per_s = 0.5;
  }
  SceneDef d = scene(m, {random_cloud(3, 400, {0.0, 0.0, 0.0}, {0.12, 0.12, 0.12}, 0.01, 0.014)}, {b});
  d.damping.local_alpha = 0.7;
  return d;
}

TEST(ServoWalls, AnIsotropicBoxReachesAndHoldsTheTargetStress) {
  Simulation sim = build_simulation(servo_box(0.5));
  double peak = 0.0;
  RunDef r;
  r.steps = 200;
  // Until the sample is at rest (unbalanced force ratio 1e-4), at most 40k steps.
  for (int k = 0; k < 200 && !(k > 0 && unbalanced_force_ratio(sim) < 1e-4); ++k) {
    run(sim, r);
    for (const WallState& w : walls(sim)) peak = std::max(peak, w.stress_Pa);
  }
  ASSERT_LT(unbalanced_force_ratio(sim), 1e-4) << "the sample did not come to rest";
  const auto ws = walls(sim);
  ASSERT_EQ(ws.size(), 6u);
  for (const WallState& w : ws) {
    EXPECT_EQ(w.control, WallControlDef::Mode::stress);
    EXPECT_GT(w.contact_count, 10) << w.name;
    EXPECT_NEAR(w.stress_Pa, kTarget, kHoldTolerance * kTarget) << w.name;
  }
  EXPECT_LT(peak, (1 + kOvershootTolerance) * kTarget) << "the servo overshoots the target";
  // The box faces' area comes from their neighbours: the box has shrunk.
  EXPECT_LT(ws[0].area_m2, 0.12 * 0.12);
  EXPECT_NEAR(ws[0].area_m2, (ws[3].point[1] - ws[2].point[1]) * (ws[5].point[2] - ws[4].point[2]), 1e-15);
}

TEST(ServoWalls, AFixedWallCannotBeSetInMotionAndBadControlsAreNamed) {
  SceneDef d = settling_bed(50, 1, 0.1, false);
  Simulation sim = build_simulation(d);
  EXPECT_THROW(set_wall_velocity(sim, 0, {0, 0, 0.1}), SceneError);
  SceneDef bad = servo_box(1.5);
  EXPECT_TRUE(contains_all(scene_error(bad), {"/walls/0/faces/xmin/gain"}));
  SceneDef plane_servo = settling_bed(50, 1, 0.1, false);
  plane_servo.walls.push_back(plane({0, 0, 0.3}, {0, 0, -1}, "lid"));
  plane_servo.walls.back().control.mode = WallControlDef::Mode::stress;
  EXPECT_TRUE(contains_all(scene_error(plane_servo), {"/walls/1/control/area_m2"}));
}

}  // namespace
}  // namespace voidspan::dem
