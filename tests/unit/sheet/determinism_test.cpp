// Bitwise determinism of the sheet kernels for any thread count (per-element slots
// gathered per node in a fixed order, fixed-block sums; sheet_gather.h).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>

#include "validation/sheet/sheet_test_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// 40 x 30 cells (2400 triangles, 1271 nodes) of the paper's composite with breaks
/// possible, deformed randomly (large rotation, slack and taut fibres), pressure and
/// dead load, left edge clamped.
TestSheet scene(int threads) {
  SheetDef d = sheet_def({group(8, 25e3), group(1, 1.1e6)});
  d.fibres[1].strain_at_break = 0.021;  // just above the imposed stretch: breaks within the run
  d.loads.follower_pressure_Pa = -5e3;
  d.loads.dead_load_Pa = {0, 0, -100};
  TestSheet t = make_sheet(rectangle(3.0, 2.0, 40, 30), d, threads);
  t.gather.parallel_min = 1;  // every loop in parallel, however small
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmin));
  affine(t.store, matmul(rotation({0.2, 0.1, 1}, 0.7), diag(1.02, 0.99)));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2e-3, 2e-3);
  for (std::size_t i = 0; i < t.store.node_count(); ++i) {
    if (t.store.inv_mass[i] == 0) continue;
    t.store.x[i] += u(rng), t.store.y[i] += u(rng), t.store.z[i] += u(rng);
    t.store.vx[i] = 50 * u(rng), t.store.vz[i] = 50 * u(rng);
  }
  return t;
}

TEST(SheetDeterminism, ForcesAndStepsAreBitwiseIdenticalOnOneAndTwoThreads) {
  int team = 0;
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    team = omp_get_num_threads();
  }
  if (team < 2) GTEST_SKIP() << "OpenMP gives only one thread here";
  TestSheet one = scene(1), two = scene(2);
  for (TestSheet* t : {&one, &two}) internal_forces(*t);
  EXPECT_TRUE(same_bits(one.store.fint_x, two.store.fint_x));
  EXPECT_TRUE(same_bits(one.store.fint_y, two.store.fint_y));
  EXPECT_TRUE(same_bits(one.store.fint_z, two.store.fint_z));
  EXPECT_TRUE(same_bits(one.store.fz, two.store.fz));
  EXPECT_TRUE(same_bits(sheet_elastic_energy(one.store, one.gather), sheet_elastic_energy(two.store, two.gather)));
  const double dt = 0.5 * sheet_critical_time_step(one.store).critical_s;
  for (int k = 0; k < 40; ++k)
    for (TestSheet* t : {&one, &two}) sheet_step(t->store, t->gather, {k, k * dt, {0, 0, -9.81}}, {dt, 0.2, true});
  EXPECT_GT(one.store.breaks.size(), 0u);  // the yarns broke somewhere: the break path is covered
  EXPECT_EQ(one.store.breaks.size(), two.store.breaks.size());
  for (std::size_t b = 0; b < std::min(one.store.breaks.size(), two.store.breaks.size()); ++b) {
    EXPECT_EQ(one.store.breaks[b].element, two.store.breaks[b].element);
    EXPECT_EQ(one.store.breaks[b].step, two.store.breaks[b].step);
  }
  for (auto [a, b] : {std::pair{&one.store.x, &two.store.x},
                      {&one.store.y, &two.store.y},
                      {&one.store.z, &two.store.z},
                      {&one.store.vx, &two.store.vx},
                      {&one.store.vz, &two.store.vz},
                      {&one.store.tension, &two.store.tension}})
    EXPECT_TRUE(same_bits(*a, *b));
  const SheetEnergy e1 = sheet_energy(one.store, one.gather), e2 = sheet_energy(two.store, two.gather);
  EXPECT_TRUE(same_bits(e1.kinetic_J, e2.kinetic_J));
  EXPECT_TRUE(same_bits(e1.elastic_J, e2.elastic_J));
  EXPECT_TRUE(same_bits(e1.ledger.work_external_J, e2.ledger.work_external_J));
  EXPECT_TRUE(same_bits(e1.ledger.damping_J, e2.ledger.damping_J));
  EXPECT_TRUE(same_bits(e1.ledger.work_supports_J, e2.ledger.work_supports_J));
  EXPECT_TRUE(same_bits(e1.ledger.broken_J, e2.ledger.broken_J));
}

}  // namespace
}  // namespace voidspan::dem
