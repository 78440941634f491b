// The active pair sublist (neighbors/active_pairs.h): the kernels test only the listed
// pairs that can touch before the sublist is rebuilt. Leaving the others out must change
// no bit: the oracle is the same run with the same epochs but no pair left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dem_fem/neighbors/active_pairs.h"
#include "dem_fem/core/simulation_state.h"
#include "regression/dem/bitwise_compare.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;
constexpr int kSteps = 3000;  // the drop (short epochs, whole list) and the settled bed (long ones)

SceneDef dropped_bed(int threads) {
  SceneDef d = spheres_and_clusters(150, 5, 40, 6);
  d.threads = threads;
  return d;
}

/// Pairs of the Verlet list left out of the sublist that overlap at the present centres
/// (the positions the next kernel pass uses, once the neighbor stage has run).
int overlapping_left_out(const SimulationState& s) {
  std::vector<char> in(s.pairs.size(), 0);
  for (std::uint32_t k : s.pairs.active) in[k] = 1;
  int bad = 0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    if (in[k]) continue;
    const std::uint32_t i = s.pairs.i[k], j = s.pairs.j[k];
    const double dx = s.p.x[j] - s.p.x[i], dy = s.p.y[j] - s.p.y[i], dz = s.p.z[j] - s.p.z[i];
    const double rs = s.p.radius[i] + s.p.radius[j];
    bad += dx * dx + dy * dy + dz * dz < rs * rs ? 1 : 0;
  }
  return bad;
}

TEST(ActivePairs, LeavingPairsOutChangesNoBitAndNoContactIsMissed) {
  for (int threads : {1, 2}) {
    Simulation lean = build_simulation(dropped_bed(threads));
    Simulation every = build_simulation(dropped_bed(threads));
    every.state().neighbors.active_keep_every_pair = true;
    double smallest_share = 1.0;
    int missed = 0;
    for (int n = 0; n < kSteps; ++n) {
      step(lean);
      step(every);
      SimulationState& s = lean.state();
      refresh_active_pairs(s);  // what the next step's neighbor stage does first
      missed += overlapping_left_out(s);
      if (s.pairs.size() > 0)
        smallest_share = std::min(smallest_share, static_cast<double>(s.pairs.active.size()) / s.pairs.size());
    }
    expect_identical(lean.state(), every.state());
    EXPECT_EQ(missed, 0) << "a pair left out of the sublist overlapped (" << threads << " threads)";
    EXPECT_GT(lean.state().neighbors.epochs, 2) << "the run must end several epochs";
    EXPECT_LT(smallest_share, 0.9) << "the sublist must leave pairs out for the test to mean anything";
    EXPECT_EQ(every.state().pairs.active.size(), every.state().pairs.size());
  }
}

TEST(ActivePairs, ZeroInnerSkinTestsEveryPair) {
  SceneDef d = dropped_bed(1);
  d.neighbors.inner_skin_fraction = 0.0;
  Simulation sim = build_simulation(d);
  for (int n = 0; n < 200; ++n) step(sim);
  EXPECT_EQ(sim.state().pairs.active.size(), sim.state().pairs.size());
  EXPECT_EQ(sim.state().neighbors.epochs, 0);
}

}  // namespace
}  // namespace voidspan::dem
