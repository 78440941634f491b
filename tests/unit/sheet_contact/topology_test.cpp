// Sheet topology for the contact (fem-dem §2.3 feature ids, §2.6 adjacency).
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using test::Diagonals;

TEST(SheetTopology, EdgesTrianglesAndValences) {
  const test::TestSheet s = test::flat_sheet(2, 2, 1.0, 0, 0, Diagonals::kSame, SheetProps{});
  const SheetTopology t = build_sheet_topology(s.tri, s.tri_sheet, s.n_nodes());
  EXPECT_EQ(t.n_tris(), 8u);
  EXPECT_EQ(t.n_edges(), 16u);  // Euler for a disc: E = V + T - 1
  EXPECT_EQ(t.n_features(), 8u + 16u + 9u);
  int border = 0;
  for (std::uint32_t e = 0; e < t.n_edges(); ++e) {
    EXPECT_LT(t.edge_nodes[e][0], t.edge_nodes[e][1]);
    border += t.edge_tri[e][1] == kNoTriangle ? 1 : 0;
  }
  EXPECT_EQ(border, 8);
  for (std::uint32_t k = 0; k < t.n_tris(); ++k)
    for (int i = 0; i < 3; ++i) {
      const auto& en = t.edge_nodes[t.tri_edge[k][i]];
      const std::uint32_t a = t.tri[k][i], b = t.tri[k][(i + 1) % 3];
      EXPECT_EQ(en[0], std::min(a, b));
      EXPECT_EQ(en[1], std::max(a, b));
      const auto& et = t.edge_tri[t.tri_edge[k][i]];
      EXPECT_TRUE(et[0] == k || et[1] == k);
    }
  EXPECT_EQ(t.node_tri_begin[5] - t.node_tri_begin[4], 6u);  // centre node, valence 6
  const test::TestSheet u = test::flat_sheet(2, 2, 1.0, 0, 0, Diagonals::kUnionJack, SheetProps{});
  const SheetTopology tu = build_sheet_topology(u.tri, u.tri_sheet, u.n_nodes());
  EXPECT_EQ(tu.node_tri_begin[5] - tu.node_tri_begin[4], 8u);  // union jack centre, valence 8
}

TEST(SheetTopology, FeatureIdsRoundTripAndAdjacency) {
  const test::TestSheet s = test::flat_sheet(3, 2, 1.0, 0, 0, Diagonals::kSame, SheetProps{});
  const SheetTopology t = build_sheet_topology(s.tri, s.tri_sheet, s.n_nodes());
  for (std::uint32_t k = 0; k < t.n_tris(); ++k) {
    EXPECT_EQ(t.kind(t.face_feature(k)), SheetFeatureKind::kFace);
    EXPECT_EQ(t.index(t.face_feature(k)), k);
  }
  for (std::uint32_t e = 0; e < t.n_edges(); ++e) {
    EXPECT_EQ(t.kind(t.edge_feature(e)), SheetFeatureKind::kEdge);
    EXPECT_EQ(t.index(t.edge_feature(e)), e);
    std::uint32_t nd[3];
    ASSERT_EQ(t.feature_nodes(t.edge_feature(e), nd), 2);
    EXPECT_EQ(nd[0], t.edge_nodes[e][0]);
    // An edge is adjacent to both its triangles and to its end nodes.
    for (std::uint32_t tr : t.edge_tri[e]) {
      if (tr != kNoTriangle) {
        EXPECT_TRUE(t.features_share_node(t.edge_feature(e), t.face_feature(tr)));
      }
    }
    EXPECT_TRUE(t.features_share_node(t.edge_feature(e), t.node_feature(nd[1])));
  }
  for (std::uint32_t v = 0; v < t.n_nodes; ++v) {
    EXPECT_EQ(t.kind(t.node_feature(v)), SheetFeatureKind::kNode);
    EXPECT_EQ(t.index(t.node_feature(v)), v);
  }
  // Opposite corners of the strip share no node.
  EXPECT_FALSE(t.features_share_node(t.face_feature(0), t.face_feature(t.n_tris() - 1)));
  EXPECT_TRUE(t.features_share_node(t.face_feature(0), t.face_feature(1)));
}

TEST(SheetTopology, RejectsBadMeshes) {
  std::vector<std::array<std::uint32_t, 3>> tri = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};
  std::vector<std::uint32_t> sh = {0, 0, 0};
  EXPECT_THROW(build_sheet_topology(tri, sh, 5), std::invalid_argument);  // non-manifold edge
  tri = {{0, 1, 7}};
  sh = {0};
  EXPECT_THROW(build_sheet_topology(tri, sh, 5), std::invalid_argument);  // index out of range
  tri = {{0, 1, 1}};
  EXPECT_THROW(build_sheet_topology(tri, sh, 5), std::invalid_argument);  // repeated node
  tri = {{0, 1, 2}, {2, 3, 4}};
  sh = {0, 1};
  EXPECT_THROW(build_sheet_topology(tri, sh, 5), std::invalid_argument);  // node 2 in two sheets
  sh = {0};
  EXPECT_THROW(build_sheet_topology(tri, sh, 5), std::invalid_argument);  // sizes differ
}

TEST(SheetContactStep, RejectsBadInputs) {
  SheetProps p;
  test::Harness H(test::flat_sheet(2, 2, 0.01, 0, 0, Diagonals::kSame, p));
  test::TestSpheres sp;
  sp.add(0.01, 0.01, 0.0, 0.01);
  EXPECT_THROW(sheet_contact_step(H.topo, H.sheet.view(), H.sheet.props, sp.view(), H.bp, 1e-6, H.params, H.slots,
                                  H.work, H.res),
               std::invalid_argument);  // broad phase not built
  H.step(sp, 1e-6);
  EXPECT_THROW(H.step(sp, -1.0), std::invalid_argument);
  H.sheet.props[0].e_ti = 0.0;
  EXPECT_THROW(H.step(sp, 1e-6), std::invalid_argument);
  H.sheet.props[0].e_ti = 1e7;
  H.sheet.props[0].delta_upper = 2.0;
  EXPECT_THROW(H.step(sp, 1e-6), std::invalid_argument);
}

}  // namespace
}  // namespace voidspan::dem
