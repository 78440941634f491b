// run() stores the per-pair contact forces only on the steps after which the observer
// (or the run's own unbalanced-force check) reads them. An observer that asks for
// every 7th step must see exactly the forces of a run that records every step; an
// off-by-one in the schedule would hand it the previous step's forces.
#include <gtest/gtest.h>

#include <vector>

#include "dem_fem/scene/simulation.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

struct Collect : Observer {
  std::int64_t every;  // 0: the default, forces recorded on every step
  std::vector<std::vector<ContactRecord>> seen;
  std::vector<double> sum_fz;  // per step: sum of the contacts' force z (stale when not recorded)
  explicit Collect(std::int64_t e) : every(e) {}
  bool needs_contact_forces(const Simulation& s, std::int64_t n) const override {
    return every == 0 ? Observer::needs_contact_forces(s, n) : n % every == 0;
  }
  void on_step(const Simulation& s) override {
    if (step_count(s) % 7 == 0) seen.push_back(contacts(s));
    double sum = 0.0;
    for (const ContactRecord& c : contacts(s)) sum += c.force[2];
    sum_fz.push_back(sum);
  }
};

TEST(ContactForces, RecordedOnlyOnTheStepsTheObserverReads) {
  RunDef r;
  r.steps = 3000;  // the cloud has landed: a few hundred contacts
  Collect dense(0), sparse(7);
  Simulation a = build_simulation(settling_bed(150, 5, 0.1, true));
  Simulation b = build_simulation(settling_bed(150, 5, 0.1, true));
  run(a, r, dense);
  run(b, r, sparse);
  ASSERT_EQ(dense.seen.size(), sparse.seen.size());
  std::size_t compared = 0;
  for (std::size_t f = 0; f < dense.seen.size(); ++f) {
    ASSERT_EQ(dense.seen[f].size(), sparse.seen[f].size());
    for (std::size_t c = 0; c < dense.seen[f].size(); ++c, ++compared)
      for (int d = 0; d < 3; ++d) ASSERT_EQ(dense.seen[f][c].force[d], sparse.seen[f][c].force[d]) << "frame " << f;
  }
  EXPECT_GT(compared, 1000u);
  // Between the observer's steps the stored forces are stale (not recorded): the skip
  // really happens. After run() recording is on again for step() callers.
  ASSERT_EQ(dense.sum_fz.size(), sparse.sum_fz.size());
  int stale = 0;
  for (std::size_t k = 0; k < dense.sum_fz.size(); ++k) stale += dense.sum_fz[k] != sparse.sum_fz[k];
  EXPECT_GT(stale, 500);  // 970 of the 2572 unread steps (no contacts before landing)
  step(a);
  step(b);
  const auto fa = contacts(a), fb = contacts(b);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t c = 0; c < fa.size(); ++c) EXPECT_EQ(fa[c].force[2], fb[c].force[2]);
}

}  // namespace
}  // namespace voidspan::dem
