// Runtime failures (issue 3, point 3): NaN/Inf detected within the step, naming step and
// sphere ids, with the last good state kept; leave-domain policies error/warn/remove.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "dem_fem/def/errors.h"
#include "dem_fem/core/added_forces.h"
#include "dem_fem/core/simulation_state.h"
#include "regression/dem/bitwise_compare.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

TEST(Robustness, CoincidentCentresAreANonFiniteFailureKeepingTheState) {
  // Two spheres at the same centre: the contact normal is 0/0. The fused sphere stage
  // has integrated the spheres with that force when check_finite fails the step; run()
  // gives back the state before it.
  SceneDef d = scene(material(1e6, 5e5, 0.5), {list_source({item({0, 0, 0}, 0.02), item({0, 0, 0}, 0.02)})});
  d.time_step.dt_s = 1e-6;
  Simulation sim = build_simulation(d);
  EXPECT_TRUE(contains_all(thrown_message<NonFiniteFailure>([&] { run_for_steps(sim, 5); }), {"step 0", " 0 1"}));
  const ParticleView p = particles(sim);
  EXPECT_EQ(p.x[0], 0.0);
  EXPECT_EQ(p.vx[0], 0.0);
  EXPECT_EQ(step_count(sim), 0);
}

/// Two "ghost" spheres (k_n = 1e-30 N/m: their contact force is far below one ulp of
/// their velocity) fly through each other, and their centres coincide exactly at step
/// 128 (dt = 2^-10 s, x = -/+0.125 m, v = +/-1 m/s: every sum is exact in binary).
/// Meanwhile a sphere slides on a floor, so a contact spring changes every step.
SceneDef late_failure() {
  MaterialDef ghost = material(1e-30, 0.0, 0.0);
  ghost.name = "ghost";
  MaterialDef grain = material(1e3, 5e2, 0.5);
  grain.name = "grain";
  ParticleSourceDef pair = list_source({item({-0.125, 0, 0.5}, 0.02, {1, 0, 0}), item({0.125, 0, 0.5}, 0.02, {-1, 0, 0})});
  pair.material = "ghost";
  ParticleSourceDef slider = list_source({item({0, 0.5, 0.00999}, 0.02, {0.05, 0, 0})});
  slider.material = "grain";
  WallDef floor = plane({0, 0, 0}, {0, 0, 1}, "floor");
  floor.material = "grain";
  SceneDef d = scene(grain, {pair, slider}, {floor});
  d.materials = {ghost, grain};
  d.gravity_m_per_s2 = {0, 0, -9.81};
  d.time_step.dt_s = std::ldexp(1.0, -10);
  return d;
}

TEST(Robustness, ANonFiniteFailureInRunGivesBackTheExactStateBeforeTheFailingStep) {
  Simulation failed = build_simulation(late_failure());
  EXPECT_TRUE(contains_all(thrown_message<NonFiniteFailure>([&] { run_for_steps(failed, 1000); }), {"step 128"}));
  Simulation reference = build_simulation(late_failure());
  for (int k = 0; k < 128; ++k) step(reference);
  const SimulationState& a = failed.state();
  const SimulationState& b = reference.state();
  ASSERT_EQ(a.step, 128);
  EXPECT_TRUE(test::same(a.p.x, b.p.x) && test::same(a.p.vx, b.p.vx) && test::same(a.p.wy, b.p.wy));
  // The springs: the failing step had advanced them; the rewind restores them.
  ASSERT_EQ(a.wall_contacts.size(), b.wall_contacts.size());
  EXPECT_TRUE(test::same(a.wall_contacts.xix, b.wall_contacts.xix));
  EXPECT_NE(b.wall_contacts.xix[0], 0.0) << "the slider's spring must be loaded for this test to mean anything";
  EXPECT_TRUE(test::same(a.pairs.xix, b.pairs.xix) && test::same(a.pairs.state, b.pairs.state));
  EXPECT_EQ(std::memcmp(&a.energy, &b.energy, sizeof a.energy), 0) << "ledger";
}

TEST(Robustness, ANonFiniteWallForceIsCaughtInItsStep) {
  // A sphere touching only the floor: the wall terms are checked with every other force,
  // where the integration reads them.
  SceneDef d = scene(material(1e4, 5e3, 0.5), {list_source({item({0, 0, 0.01 - 1.1e-5}, 0.02)})},  // ~ resting overlap
                     {plane({0, 0, 0}, {0, 0, 1}, "floor")});
  d.gravity_m_per_s2 = {0, 0, -9.81};
  Simulation sim = build_simulation(d);
  for (int k = 0; k < 10; ++k) step(sim);
  sim.state().p.vx[0] = std::nan("");
  EXPECT_TRUE(contains_all(thrown_message<NonFiniteFailure>([&] { step(sim); }), {"step 10"}));
}

TEST(Robustness, ANonFiniteClusterMemberForceIsCaughtInItsStep) {
  // A two-sphere cluster resting on the floor: its members are not integrated as spheres,
  // so the cluster reduction, which reads their forces, must catch it.
  ParticleSourceDef c = list_source({item({0, 0, 0.0099}, 0.02, {0, 0, 0}, {0, 0, 0}, {1, 0, 0})}, true);
  SceneDef d = scene(material(1e4, 5e3, 0.5), {c}, {plane({0, 0, 0}, {0, 0, 1}, "floor")});
  Simulation sim = build_simulation(d);
  ASSERT_EQ(sim.state().clusters.size(), 1u);
  for (int k = 0; k < 5; ++k) step(sim);
  sim.state().p.vx[sim.state().p.size() - 1] = std::nan("");
  EXPECT_TRUE(contains_all(thrown_message<NonFiniteFailure>([&] { step(sim); }), {"step 5"}));
}

/// A scene with a force inbox (core/added_forces.h) filled by a stage that runs before
/// the fused sphere stage, as the sheet contacts do.
struct InboxScene {
  Simulation sim;
  static Vec3d& force() {
    static Vec3d f{0, 0, 0};
    return f;
  }
  static void produce(SimulationState& s) {
    SphereForceInbox& in = s.inboxes[0];
    in.clear();
    in.push(0, force()[0], force()[1], force()[2], 0.0, 0.0, 0.0);
    in.index_blocks((s.p.size() + kScatterBlock - 1) / kScatterBlock, kScatterBlock);
  }
  explicit InboxScene(SceneDef d) : sim(build_simulation(d)) {
    SimulationState& s = sim.state();
    register_force_inbox(s, "test");
    s.pipeline[SpherePhase::added_forces] = added_forces_phase();
    s.stages.stages.insert(s.stages.stages.begin(), Stage{"test_forces", &produce, 0.0, 0, nullptr});
  }
};

TEST(Robustness, AnInboxForceMovesTheSphereAndANonFiniteOneIsCaught) {
  SceneDef d = scene(material(1e4, 5e3, 0.5), {list_source({item({0, 0, 0}, 0.02), item({1, 0, 0}, 0.02)})});
  d.gravity_m_per_s2 = {0, 0, 0};
  d.time_step.dt_s = 1e-3;
  InboxScene t(d);
  InboxScene::force() = {0, 0, 2.0};
  const double m = 1.0 / t.sim.state().p.inv_mass[0];
  for (int k = 0; k < 10; ++k) step(t.sim);
  // v = F/m (t - dt/2) exactly as the leapfrog kicks: half a kick, then 9 of dt F/m (no
  // gravity, no contact).
  EXPECT_NEAR(particles(t.sim).vz[0], 9.5 * 1e-3 * 2.0 / m, 1e-12 * 2.0 / m);
  EXPECT_EQ(particles(t.sim).vz[1], 0.0) << "the force goes to its sphere only";
  InboxScene::force() = {std::nan(""), 0, 0};
  EXPECT_THROW(step(t.sim), NonFiniteFailure);
  InboxScene::force() = {0, 0, 0};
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
  // z = 10 m/s * 500 * 0.1 ms > 0.5 m
  EXPECT_TRUE(contains_all(thrown_message<SimulationFailure>([&] { run_for_steps(sim, 1000); }),
                           {"step 499:", "id(s) 0 left"}));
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
