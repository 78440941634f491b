// Broad phase (fem-dem §2.2): the grid finds exactly the pairs an all-pairs loop finds
// (the distance to the triangle within reach + skin), and the rebuild criterion keeps
// every touching pair listed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "dem_fem/sheet/sheet_contact_geometry.h"
#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using scv::V3;

/// A sheet and spheres with the sheet's topology and a broad phase built at `skin`.
struct Scene {
  test::TestSheet sheet;
  test::TestSpheres sp;
  SheetTopology topo;
  SheetBroadPhase bp;
};

Scene random_scene(std::uint64_t seed, int n_spheres, double skin) {
  Scene s;
  s.sheet.props = {{.thickness = 0.004}};
  test::add_grid_sheet(s.sheet, 30, 20, 0.02, 0, 0, test::Diagonals::kUnionJack,
                       [](double x, double y) { return 0.01 * std::sin(10 * x) * std::cos(7 * y); });
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> j(-0.006, 0.006);
  for (std::size_t i = 0; i < s.sheet.x.size(); ++i) {  // irregular triangles
    s.sheet.x[i] += j(rng);
    s.sheet.y[i] += j(rng);
  }
  std::uniform_real_distribution<double> ux(-0.05, 0.65), uy(-0.05, 0.45), uz(-0.05, 0.05), ur(0.005, 0.02);
  for (int k = 0; k < n_spheres; ++k) s.sp.add(ux(rng), uy(rng), uz(rng), ur(rng));
  s.topo = build_sheet_topology(s.sheet.tri, s.sheet.tri_sheet, s.sheet.n_nodes());
  build_sheet_broad_phase(s.bp, s.topo, s.sheet.view(), s.sheet.props, s.sp.view(), skin);
  return s;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> listed(const SheetBroadPhase& bp) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> v;
  for (std::size_t k = 0; k < bp.sphere.size(); ++k)
    for (std::uint32_t i = bp.begin[k]; i < bp.begin[k + 1]; ++i) v.emplace_back(bp.sphere[k], bp.tri[i]);
  return v;
}

double distance_to_triangle(const test::TestSheet& sh, const SheetTopology& topo, std::uint32_t t, V3 c) {
  const auto& tv = topo.tri[t];
  const SheetNodesView nv = sh.view();
  return scv::norm(c - closest_point_on_triangle(nv.pos(tv[0]), nv.pos(tv[1]), nv.pos(tv[2]), c).q);
}

TEST(SheetBroadPhase, GridEqualsAllPairs) {
  const double skin = 0.003, half_thickness = 0.002;
  Scene s = random_scene(1, 3000, skin);
  // The listing rule by an all-pairs loop: the distance to the triangle at most
  // R + e/2 + skin; and the box rule it refines (every exact pair is in the box).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> brute;
  std::size_t in_box = 0;
  for (std::uint32_t q = 0; q < s.sp.size(); ++q)
    for (std::uint32_t t = 0; t < s.topo.n_tris(); ++t) {
      double box[6];
      sheet_triangle_box(s.topo, s.sheet.view(), s.sheet.props, t, skin, box);
      const bool box_hit = sphere_in_sheet_box(box, s.sp.view().pos(q), s.sp.r[q]);
      in_box += box_hit ? 1 : 0;
      if (distance_to_triangle(s.sheet, s.topo, t, s.sp.view().pos(q)) <= s.sp.r[q] + half_thickness + skin) {
        EXPECT_TRUE(box_hit) << q << " " << t;
        brute.emplace_back(q, t);
      }
    }
  const auto got = listed(s.bp);
  EXPECT_EQ(got, brute);  // same pairs, same (sphere, triangle) order
  EXPECT_GT(got.size(), 1000u);
  // The exact rule lists fewer pairs than the box (measured: 7006 of 11117 here).
  EXPECT_LT(static_cast<double>(got.size()), 0.9 * static_cast<double>(in_box));
}

TEST(SheetBroadPhase, RebuildCriterionKeepsTouchingPairs) {
  const double skin = 0.004;
  Scene s = random_scene(2, 1500, skin);
  // Spheres move up to 0.55 skin, nodes up to 0.4 skin (in random directions): still valid.
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  auto move = [&](double& x, double& y, double& z, double len) {
    V3 d{g(rng), g(rng), g(rng)};
    d = (len / scv::norm(d)) * d;
    x += d.x;
    y += d.y;
    z += d.z;
  };
  for (std::size_t q = 0; q < s.sp.size(); ++q) move(s.sp.x[q], s.sp.y[q], s.sp.z[q], 0.55 * skin);
  for (std::size_t i = 0; i < s.sheet.x.size(); ++i) move(s.sheet.x[i], s.sheet.y[i], s.sheet.z[i], 0.4 * skin);
  ASSERT_TRUE(sheet_broad_phase_valid(s.bp, s.sheet.view(), s.sp.view()));
  const auto got = listed(s.bp);
  const std::set<std::pair<std::uint32_t, std::uint32_t>> in(got.begin(), got.end());
  std::size_t touching = 0;
  for (std::uint32_t q = 0; q < s.sp.size(); ++q)
    for (std::uint32_t t = 0; t < s.topo.n_tris(); ++t)
      if (distance_to_triangle(s.sheet, s.topo, t, s.sp.view().pos(q)) < s.sp.r[q] + 0.002) {
        ++touching;
        EXPECT_TRUE(in.count({q, t}));
      }
  EXPECT_GT(touching, 50u);
  // A radius growth counts against the skin; so does one sphere moving too far.
  s.sp.r[7] += 0.1 * skin;
  EXPECT_FALSE(sheet_broad_phase_valid(s.bp, s.sheet.view(), s.sp.view()));
  s.sp.r[7] -= 0.1 * skin;
  s.sp.x[3] += 1.01 * skin;
  EXPECT_FALSE(sheet_broad_phase_valid(s.bp, s.sheet.view(), s.sp.view()));
  EXPECT_TRUE(refresh_sheet_broad_phase(s.bp, s.topo, s.sheet.view(), s.sheet.props, s.sp.view(), skin));
  EXPECT_FALSE(refresh_sheet_broad_phase(s.bp, s.topo, s.sheet.view(), s.sheet.props, s.sp.view(), skin));
  EXPECT_EQ(s.bp.builds, 2u);
}

}  // namespace
}  // namespace voidspan::dem
