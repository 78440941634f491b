// Helpers shared by the bitwise restart/determinism regressions.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem::test {

inline std::string temp_path(const char* name) { return std::string(::testing::TempDir()) + name; }

/// Bitwise equality of two arrays (NaN-safe, -0 != +0): restart must reproduce bits.
template <class T>
bool same(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// The whole dynamic state, bit for bit: what a restart or another thread count must
/// reproduce (positions, velocities, spins, forces, order, pair and wall histories,
/// clusters, ledger, time, dt, list rebuilds, skin, domain).
inline void expect_identical(const SimulationState& a, const SimulationState& b) {
  ASSERT_EQ(a.step, b.step);
  EXPECT_EQ(std::memcmp(&a.time, &b.time, sizeof a.time), 0) << "time";
  EXPECT_EQ(std::memcmp(&a.dt, &b.dt, sizeof a.dt), 0) << "dt";
  EXPECT_TRUE(same(a.p.x, b.p.x) && same(a.p.y, b.p.y) && same(a.p.z, b.p.z)) << "positions";
  EXPECT_TRUE(same(a.p.vx, b.p.vx) && same(a.p.vy, b.p.vy) && same(a.p.vz, b.p.vz)) << "velocities";
  EXPECT_TRUE(same(a.p.wx, b.p.wx) && same(a.p.wy, b.p.wy) && same(a.p.wz, b.p.wz)) << "spins";
  EXPECT_TRUE(same(a.p.fx, b.p.fx) && same(a.p.fy, b.p.fy) && same(a.p.fz, b.p.fz)) << "forces";
  EXPECT_TRUE(same(a.cold.id, b.cold.id)) << "order";
  EXPECT_TRUE(same(a.pairs.i, b.pairs.i) && same(a.pairs.j, b.pairs.j)) << "pair list";
  EXPECT_TRUE(same(a.pairs.xix, b.pairs.xix) && same(a.pairs.xiy, b.pairs.xiy) && same(a.pairs.xiz, b.pairs.xiz))
      << "pair history";
  EXPECT_TRUE(same(a.wall_contacts.xix, b.wall_contacts.xix) && same(a.wall_contacts.xiz, b.wall_contacts.xiz))
      << "wall history";
  EXPECT_TRUE(same(a.clusters.x, b.clusters.x) && same(a.clusters.z, b.clusters.z) && same(a.clusters.qw, b.clusters.qw) &&
              same(a.clusters.Lx, b.clusters.Lx))
      << "clusters";
  EXPECT_EQ(std::memcmp(&a.energy, &b.energy, sizeof a.energy), 0) << "ledger";
  EXPECT_EQ(a.neighbors.builds, b.neighbors.builds) << "rebuild count";
  EXPECT_EQ(std::memcmp(&a.neighbors.skin, &b.neighbors.skin, sizeof(double)), 0) << "skin";
  EXPECT_EQ(std::memcmp(a.domain_min, b.domain_min, sizeof a.domain_min), 0) << "domain min";
  EXPECT_EQ(std::memcmp(a.domain_max, b.domain_max, sizeof a.domain_max), 0) << "domain max";
}

}  // namespace voidspan::dem::test
