// Double counting (fem-dem §2.3): on a flat sheet every sphere has exactly one contact,
// wherever it is over faces, edges and nodes; the node reactions balance it (§2.7).
#include <gtest/gtest.h>

#include <random>

#include "dem_fem/sheet/sheet_contact_select.h"
#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using test::Diagonals;

/// U_n = reach - z carries the round-off of z (~1e-18 m) relative to U = 1e-4 m.
constexpr double kForceRel = 1e-11;
/// Tangential components of an edge/node normal come from round-off in Q (~1e-18 m over d).
constexpr double kLateralRel = 1e-12;

void check_flat(Diagonals pattern) {
  const double R = 0.01, h = 0.01, U = 1e-4, kn = 1e5;
  const SheetProps p = test::sphere_props(0.002, kn, 5e4, R);
  test::Harness H(test::flat_sheet(10, 10, h, 0, 0, pattern, p));
  const double z = R + 0.5 * p.thickness - U;
  test::TestSpheres sp;
  // Every interior node, every interior edge midpoint (grid and diagonal), random points.
  for (int j = 1; j < 10; ++j)
    for (int i = 1; i < 10; ++i) {
      sp.add(i * h, j * h, z, R);
      sp.add((i + 0.5) * h, j * h, z, R);
      sp.add(i * h, (j + 0.5) * h, z, R);
      sp.add((i + 0.5) * h, (j + 0.5) * h, z, R);
    }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.015, 0.085);
  for (int k = 0; k < 2000; ++k) sp.add(u(rng), u(rng), z, R);

  const SheetContactResult& r = H.step(sp, 1e-6);
  EXPECT_EQ(r.counts.contacts, sp.size());
  ASSERT_EQ(r.sphere.size(), sp.size());
  EXPECT_GT(r.counts.edge + r.counts.node, 0u);  // the special positions hit edges and nodes
  double sum_s[3] = {0, 0, 0}, sum_n[3] = {0, 0, 0};
  for (std::size_t q = 0; q < r.sphere.size(); ++q) {
    EXPECT_EQ(r.sphere[q], q);
    EXPECT_NEAR(r.fz[q], kn * U, kForceRel * kn * U) << "sphere " << q;
    EXPECT_NEAR(r.fx[q], 0.0, kLateralRel * kn * U);
    EXPECT_NEAR(r.fy[q], 0.0, kLateralRel * kn * U);
    sum_s[0] += r.fx[q];
    sum_s[1] += r.fy[q];
    sum_s[2] += r.fz[q];
  }
  for (std::size_t q = 0; q < r.node.size(); ++q) {
    if (q > 0) {
      EXPECT_LT(r.node[q - 1], r.node[q]);
    }
    sum_n[0] += r.nfx[q];
    sum_n[1] += r.nfy[q];
    sum_n[2] += r.nfz[q];
  }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(sum_s[a] + sum_n[a], 0.0, 1e-12 * sum_s[2]);
}

TEST(SheetContactSelect, FlatSheetOneContactEverywhere) { check_flat(Diagonals::kSame); }
TEST(SheetContactSelect, FlatUnionJackSheetOneContactEverywhere) { check_flat(Diagonals::kUnionJack); }

SheetCandidate face_candidate(std::uint32_t feature, double d, scv::V3 n, double un) {
  SheetCandidate c{};
  c.feature = feature;
  c.d = d;
  c.n = n;
  c.un = un;
  return c;
}

TEST(SheetContactSelect, ShadowFilterRules) {
  const double s = std::sin(0.3), co = std::cos(0.3);
  // Concave fold: two faces tilted towards the sphere, both kept.
  SheetCandidate v[2] = {face_candidate(1, 0.01, {s, 0, co}, 1e-4), face_candidate(2, 0.01, {-s, 0, co}, 1e-4)};
  EXPECT_EQ(select_sheet_contacts(v, 2, 1e-9), 2u);
  // Flat sheet: an edge candidate of the neighbour lies in the face's plane: dropped.
  const double de = 0.0102;
  SheetCandidate f[2] = {face_candidate(5, de, {0.2, 0, std::sqrt(1 - 0.04)}, 1e-4 - 2e-4),
                         face_candidate(0, 0.01, {0, 0, 1}, 1e-4)};
  f[0].d = 0.01 / std::sqrt(1 - 0.04);  // Q_j on the plane z = 0 of candidate i
  EXPECT_EQ(select_sheet_contacts(f, 2, 1e-9), 1u);
  EXPECT_EQ(f[0].feature, 0u);
  // Duplicates of one feature: one kept (the nearer).
  SheetCandidate d[3] = {face_candidate(7, 0.02, {0, 0, 1}, 1e-4), face_candidate(7, 0.01, {0, 0, 1}, 1e-4),
                         face_candidate(7, 0.01, {0, 0, 1}, 1e-4)};
  d[2].tri = 3;
  EXPECT_EQ(select_sheet_contacts(d, 3, 1e-9), 1u);
  EXPECT_EQ(d[0].d, 0.01);
  EXPECT_EQ(d[0].tri, 0u);
  // Other sheets never shadow each other.
  SheetCandidate t[2] = {face_candidate(1, 0.01, {0, 0, 1}, 1e-4), face_candidate(9, 0.01, {0, 0, 1}, 1e-4)};
  t[1].sheet = 1;
  EXPECT_EQ(select_sheet_contacts(t, 2, 1e-9), 2u);
}

}  // namespace
}  // namespace voidspan::dem
