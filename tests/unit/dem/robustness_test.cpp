// Runtime failures (issue 3, point 3): NaN/Inf detected within the step, naming step and
// sphere ids, with the last good state kept; leave-domain policies error/warn/remove.
#include <gtest/gtest.h>

#include <string>

#include "dem_fem/scene/errors.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

TEST(Robustness, CoincidentCentresAreANonFiniteFailureKeepingTheState) {
  // Two spheres at the same centre: the contact normal is 0/0.
  SceneDef d = scene(material(1e6, 5e5, 0.5), {list_source({item({0, 0, 0}, 0.02), item({0, 0, 0}, 0.02)})});
  d.time_step.dt_s = 1e-6;
  Simulation sim = build_simulation(d);
  try {
    step(sim);
    FAIL() << "expected SimulationFailure";
  } catch (const SimulationFailure& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find(" 0 1"), std::string::npos) << msg;
  }
  const ParticleView p = particles(sim);
  EXPECT_EQ(p.x[0], 0.0);
  EXPECT_EQ(p.vx[0], 0.0);
  EXPECT_EQ(step_count(sim), 0);
}

SceneDef leaving(DomainDef::LeavePolicy policy) {
  SceneDef d = scene(material(1e6, 5e5, 0.5), {list_source({item({0, 0, 0}, 0.02, {0, 0, 10.0}), item({1, 0, 0}, 0.02)})});
  d.domain.min = Vec3d{-0.5, -0.5, -0.5};
  d.domain.max = Vec3d{1.5, 0.5, 0.5};
  d.domain.leave_policy = policy;
  d.time_step.dt_s = 1e-4;
  return d;
}

TEST(Robustness, LeavingTheDomainIsAnErrorByDefault) {
  Simulation sim = build_simulation(leaving(DomainDef::LeavePolicy::error));
  RunDef r;
  r.steps = 1000;
  try {
    run(sim, r);
    FAIL() << "expected SimulationFailure";
  } catch (const SimulationFailure& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 499:"), std::string::npos) << msg;  // z = 10 m/s * 500 * 0.1 ms > 0.5 m
    EXPECT_NE(msg.find("id(s) 0 left"), std::string::npos) << msg;
  }
}

TEST(Robustness, LeavePolicyWarnAndRemove) {
  struct Collect : Observer {
    std::vector<std::string> w;
    void on_warning(const Simulation&, const std::string& m) override { w.push_back(m); }
  };
  RunDef r;
  r.steps = 1000;
  Collect warn_obs, remove_obs;
  Simulation warn = build_simulation(leaving(DomainDef::LeavePolicy::warn));
  run(warn, r, warn_obs);
  ASSERT_EQ(warn_obs.w.size(), 1u);  // once per sphere
  EXPECT_NE(warn_obs.w[0].find("id(s) 0"), std::string::npos);
  EXPECT_EQ(particles(warn).size(), 2u);
  Simulation rem = build_simulation(leaving(DomainDef::LeavePolicy::remove));
  run(rem, r, remove_obs);
  ASSERT_EQ(remove_obs.w.size(), 1u);
  EXPECT_NE(remove_obs.w[0].find("removed"), std::string::npos);
  ASSERT_EQ(particles(rem).size(), 1u);
  EXPECT_EQ(particles(rem).id[0], 1);
}

}  // namespace
}  // namespace voidspan::dem
