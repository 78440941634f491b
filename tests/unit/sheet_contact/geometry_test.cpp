// Narrow phase (fem-dem §2.1, §2.7 weight check, §2.8 degenerate triangles and side).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "dem_fem/sheet/sheet_contact_geometry.h"
#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using scv::V3;
using namespace scv;

/// Round-off bound for sums of a few products of O(1) numbers.
constexpr double kRoundOff = 1e-14;

double segment_distance(V3 a, V3 b, V3 p) {
  const V3 ab = b - a;
  const double l2 = norm2(ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

/// Independent reference: the plane distance when the projection is inside (solved by
/// Cramer's rule), else the nearest of the three segments.
double reference_distance(V3 a, V3 b, V3 c, V3 p) {
  double best = std::min({segment_distance(a, b, p), segment_distance(b, c, p), segment_distance(c, a, p)});
  const V3 u = b - a, v = c - a, w = p - a;
  const double uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), wu = dot(w, u), wv = dot(w, v);
  const double det = uu * vv - uv * uv;
  if (det > 1e-12 * uu * vv) {
    const double s = (wu * vv - wv * uv) / det, t = (wv * uu - wu * uv) / det;
    if (s >= 0 && t >= 0 && s + t <= 1) best = std::min(best, norm(p - (a + s * u + t * v)));
  }
  return best;
}

void expect_consistent(const TriangleClosestPoint& cp, V3 a, V3 b, V3 c, V3 p) {
  const double sw = cp.w[0] + cp.w[1] + cp.w[2];
  EXPECT_NEAR(sw, 1.0, kRoundOff);
  // Sigma w x = Q, summed in another order than the routine does.
  const V3 q2 = cp.w[0] * a + (cp.w[1] * b + cp.w[2] * c);
  const double scale = std::max({norm(a), norm(b), norm(c), 1.0});
  EXPECT_LE(norm(q2 - cp.q), kRoundOff * scale);
  EXPECT_NEAR(norm(p - cp.q), reference_distance(a, b, c, p), 1e-12 * scale);
  int positive = 0;
  for (double w : cp.w) {
    EXPECT_GE(w, 0.0);
    positive += w > 0.0 ? 1 : 0;
  }
  if (cp.kind == SheetFeatureKind::kFace) {
    EXPECT_EQ(positive, 3);
  }
  if (cp.kind == SheetFeatureKind::kEdge) {
    EXPECT_EQ(positive, 2);
  }
  if (cp.kind == SheetFeatureKind::kNode) {
    EXPECT_EQ(positive, 1);
    EXPECT_EQ(cp.w[cp.local], 1.0);
  }
}

TEST(SheetContactGeometry, RandomTrianglesWeightsAndDistance) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int kinds[3] = {0, 0, 0};
  for (int it = 0; it < 20000; ++it) {
    const V3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    const V3 p{2 * u(rng), 2 * u(rng), 2 * u(rng)};
    const TriangleClosestPoint cp = closest_point_on_triangle(a, b, c, p);
    expect_consistent(cp, a, b, c, p);
    ++kinds[static_cast<int>(cp.kind)];
  }
  for (int k : kinds) EXPECT_GT(k, 500);  // all three regions exercised
}

TEST(SheetContactGeometry, FarFromOriginKeepsWeightsExact) {
  // Sheet coordinates of ~10 m with 5 cm elements: the split must still sum to Q.
  const V3 a{10.0, 0.25, 0.1}, b{10.05, 0.25, 0.1}, c{10.0, 0.30, 0.1};
  const TriangleClosestPoint cp = closest_point_on_triangle(a, b, c, {10.01, 0.26, 0.111});
  EXPECT_EQ(cp.kind, SheetFeatureKind::kFace);
  expect_consistent(cp, a, b, c, {10.01, 0.26, 0.111});
  EXPECT_NEAR(cp.q.z, 0.1, 1e-15);
}

TEST(SheetContactGeometry, DegenerateTrianglesFallBackToEdges) {
  const V3 p{0.3, 0.2, 0.1};
  const V3 cases[][3] = {
      {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}},        // collinear
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}},        // two coincident nodes
      {{0.5, 0, 0}, {0.5, 0, 0}, {0.5, 0, 0}},  // a point
      {{0, 0, 0}, {1, 0, 0}, {0.5, 1e-7, 0}},   // sliver below the threshold
  };
  for (const auto& t : cases) {
    const TriangleClosestPoint cp = closest_point_on_triangle(t[0], t[1], t[2], p);
    for (double w : cp.w) EXPECT_TRUE(std::isfinite(w));
    EXPECT_NE(cp.kind, SheetFeatureKind::kFace);
    EXPECT_NEAR(cp.w[0] + cp.w[1] + cp.w[2], 1.0, kRoundOff);
    const double dref = std::min({segment_distance(t[0], t[1], p), segment_distance(t[1], t[2], p),
                                  segment_distance(t[2], t[0], p)});
    EXPECT_NEAR(norm(p - cp.q), dref, 1e-15);
  }
  // Just above the threshold the face branch is used and stays accurate.
  const V3 a{0, 0, 0}, b{1, 0, 0}, c{0.5, 1e-3, 0};
  const TriangleClosestPoint cp = closest_point_on_triangle(a, b, c, {0.5, 5e-4, 0.01});
  EXPECT_EQ(cp.kind, SheetFeatureKind::kFace);
  expect_consistent(cp, a, b, c, {0.5, 5e-4, 0.01});
}

TEST(SheetContactGeometry, CandidateSideAndCanonicalEdges) {
  SheetProps p;
  p.thickness = 0.002;
  const test::TestSheet s = test::flat_sheet(1, 1, 1.0, 0, 0, test::Diagonals::kSame, p);
  const SheetTopology topo = build_sheet_topology(s.tri, s.tri_sheet, s.n_nodes());
  const double reach = 0.01 + 0.001;
  auto none = [](std::uint32_t, V3) { return 0; };
  SheetCandidate c;
  // Above triangle 0 (below the diagonal x = y): face, upper side.
  ASSERT_TRUE(make_sheet_candidate(topo, s.view(), 0, {0.6, 0.2, 0.0105}, reach, none, c));
  EXPECT_EQ(topo.kind(c.feature), SheetFeatureKind::kFace);
  EXPECT_EQ(c.side, 1);
  EXPECT_EQ(c.n.z, 1.0);
  EXPECT_DOUBLE_EQ(c.d, 0.0105);
  EXPECT_DOUBLE_EQ(c.un, reach - 0.0105);
  // Below the mid-plane with no live contact: lower side.
  ASSERT_TRUE(make_sheet_candidate(topo, s.view(), 0, {0.6, 0.2, -0.0105}, reach, none, c));
  EXPECT_EQ(c.side, -1);
  EXPECT_EQ(c.n.z, -1.0);
  // Same position but a live contact holds the upper side (§2.8): pushed back up hard.
  auto up = [](std::uint32_t, V3) { return 1; };
  ASSERT_TRUE(make_sheet_candidate(topo, s.view(), 0, {0.6, 0.2, -0.001}, reach, up, c));
  EXPECT_EQ(c.side, 1);
  EXPECT_DOUBLE_EQ(c.d, -0.001);
  EXPECT_DOUBLE_EQ(c.un, reach + 0.001);
  // Above the shared diagonal, slightly off it: each triangle reaches the diagonal edge
  // from its own side; the canonical evaluation makes both candidates identical.
  const V3 centre{0.4 + 1e-3, 0.4 + 1e-3 + 1e-9, 0.0105};
  SheetCandidate c0, c1;
  ASSERT_TRUE(make_sheet_candidate(topo, s.view(), 0, centre, reach, none, c0));
  ASSERT_TRUE(make_sheet_candidate(topo, s.view(), 1, centre, reach, none, c1));
  if (c0.feature == c1.feature) {
    EXPECT_EQ(c0.d, c1.d);
    EXPECT_EQ(c0.q.x, c1.q.x);
    EXPECT_EQ(c0.n.y, c1.n.y);
    EXPECT_EQ(c0.w[0], c1.w[0]);
  }
  // A point off the corner (0, 0) in the plane: node region of both triangles.
  ASSERT_TRUE(make_sheet_candidate(topo, s.view(), 0, {-0.002, -0.001, 0.001}, reach, none, c0));
  ASSERT_TRUE(make_sheet_candidate(topo, s.view(), 1, {-0.002, -0.001, 0.001}, reach, none, c1));
  EXPECT_EQ(topo.kind(c0.feature), SheetFeatureKind::kNode);
  EXPECT_EQ(c0.feature, c1.feature);
  EXPECT_EQ(c0.d, c1.d);
  EXPECT_EQ(c0.n.x, c1.n.x);
  EXPECT_EQ(c0.side, 1);  // above the pseudo-normal plane
}

}  // namespace
}  // namespace voidspan::dem
