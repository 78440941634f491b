// Narrow phase of the particle-sheet contact (fem-dem §2.1, §2.8): closest point of a
// sphere centre on a triangle with its Voronoi-region class, and the contact candidate
// on the sphere-swept sheet (prism of thickness e on faces, cylinders on edges, spheres
// on nodes).
#pragma once

#include <cstdint>

#include "dem_fem/sheet/sheet_contact_vec.h"
#include "dem_fem/sheet/sheet_contact_views.h"
#include "dem_fem/sheet/sheet_topology.h"

namespace voidspan::dem {

/// Closest point of a triangle (a, b, c) to p.
struct TriangleClosestPoint {
  scv::V3 q;              ///< = w[0] a + w[1] b + w[2] c (computed that way, so the split of §2.7 is exact)
  double w[3];            ///< barycentric weights, sum 1 to round-off
  SheetFeatureKind kind;  ///< face: 3 weights > 0; edge: 2; node: 1 weight = 1
  int local;              ///< edge: joins local nodes (local, local + 1 mod 3); node: local; face: -1
};

/// A triangle is treated as degenerate, and its closest point found on its three edges
/// only, when (2 area / L_max^2)^2 is below this: the face-region weights divide by
/// |ab x ac|^2, whose cancellation error relative to L^4 is ~1e-16, so the weights would
/// carry a relative error ~1e-16 / ratio^2 (<= 1e-8 here). Such a sliver is thinner than
/// 1e-4 L, so the edge answer is off by less than that width (§2.8).
inline constexpr double kSliverRatio2 = 1e-8;

/// Ericson's Voronoi-region algorithm (Real-Time Collision Detection, 2005, §5.1.5),
/// with the degenerate fallback above. No division by a vanishing quantity: edge
/// parameters divide by a squared edge length of a non-degenerate triangle.
TriangleClosestPoint closest_point_on_triangle(scv::V3 a, scv::V3 b, scv::V3 c, scv::V3 p);

/// One contact candidate of a sphere with the sheet (§2.3).
struct SheetCandidate {
  scv::V3 q;             ///< closest point on the mid-surface
  scv::V3 n;             ///< unit normal from the sheet to the sphere
  double w[3];           ///< weights on the feature's canonical nodes (topology.feature_nodes)
  double d;              ///< distance of the centre along n (face with a held side: may be < 0)
  double un;             ///< overlap U_n = R + e/2 - d
  std::uint32_t feature;
  std::uint32_t tri;     ///< triangle that produced it (tie-break only)
  std::uint32_t sheet;
  std::uint32_t nodes[3];
  std::int8_t n_nodes;
  std::int8_t side;      ///< +1: on the +n (upper) face, -1: lower face
};

/// (x1 - x0) x (x2 - x0) of triangle t: twice its area times the reference normal +n.
scv::V3 triangle_cross(const SheetTopology& topo, const SheetNodesView& nodes, std::uint32_t t);

/// Builds the candidate of the sphere (centre c, reach = R + e/2) on triangle t.
/// Edge and node candidates are recomputed from the feature's canonical nodes, so the
/// same feature found from two triangles gives bitwise the same candidate (the dedupe of
/// §2.3 then keeps either). Their side is that of the pseudo-normal (sum of the adjacent
/// triangle cross products), which picks the face whose friction angle applies.
/// `held_side(feature, unit_face_normal)` returns the side a live contact imposes on a
/// face (§2.8: kept while the centre crosses the mid-plane), or 0 for none.
/// Returns false when no normal can be defined (centre exactly on an edge or node of a
/// sheet folded flat there).
template <class HeldSide>
bool make_sheet_candidate(const SheetTopology& topo, const SheetNodesView& nodes, std::uint32_t t, scv::V3 c,
                          double reach, HeldSide&& held_side, SheetCandidate& out);

// ---------------------------------------------------------------------------------------

namespace sheet_detail {
/// Pseudo-normal of an edge or node feature (area-weighted sum of adjacent triangle
/// normals), unnormalised.
scv::V3 feature_pseudo_normal(const SheetTopology& topo, const SheetNodesView& nodes, std::uint32_t feature);
/// Fills q, w, nodes of an edge or node feature from its canonical nodes.
void canonical_feature_point(const SheetTopology& topo, const SheetNodesView& nodes, std::uint32_t feature,
                             scv::V3 c, SheetCandidate& out);
}  // namespace sheet_detail

template <class HeldSide>
bool make_sheet_candidate(const SheetTopology& topo, const SheetNodesView& nodes, std::uint32_t t, scv::V3 c,
                          double reach, HeldSide&& held_side, SheetCandidate& out) {
  using namespace scv;
  const auto& tv = topo.tri[t];
  const V3 a = nodes.pos(tv[0]), b = nodes.pos(tv[1]), cc = nodes.pos(tv[2]);
  const TriangleClosestPoint cp = closest_point_on_triangle(a, b, cc, c);
  out.tri = t;
  out.sheet = topo.tri_sheet[t];
  if (cp.kind == SheetFeatureKind::kFace) {
    // Face region: n = side * n_T exactly, d = side * (c - Q).n_T (§2.1 item 3, §2.8).
    const V3 cr = cross(b - a, cc - a);
    const V3 nt = (1.0 / norm(cr)) * cr;
    const double h = dot(c - cp.q, nt);
    int side = held_side(topo.face_feature(t), nt);
    if (side == 0) side = h >= 0.0 ? 1 : -1;
    out.feature = topo.face_feature(t);
    out.q = cp.q;
    for (int i = 0; i < 3; ++i) {
      out.w[i] = cp.w[i];
      out.nodes[i] = tv[i];
    }
    out.n_nodes = 3;
    out.side = static_cast<std::int8_t>(side);
    out.n = static_cast<double>(side) * nt;
    out.d = static_cast<double>(side) * h;
    out.un = reach - out.d;
    return true;
  }
  out.feature = cp.kind == SheetFeatureKind::kEdge ? topo.edge_feature(topo.tri_edge[t][cp.local])
                                                    : topo.node_feature(tv[cp.local]);
  sheet_detail::canonical_feature_point(topo, nodes, out.feature, c, out);
  const V3 r = c - out.q;
  out.d = norm(r);
  out.un = reach - out.d;
  if (out.un <= 0.0) return true;  // no contact: the caller drops it, side and normal unused
  const V3 pn = sheet_detail::feature_pseudo_normal(topo, nodes, out.feature);
  if (out.d > 1e-12 * reach) {
    out.n = (1.0 / out.d) * r;
  } else {
    // Centre on the mid-surface edge/node: the direction is undefined, take the
    // pseudo-normal (the sphere is pushed out to the upper side).
    const double pl = norm(pn);
    if (!(pl > 0.0)) return false;
    out.n = (1.0 / pl) * pn;
  }
  out.side = dot(out.n, pn) >= 0.0 ? 1 : -1;
  return true;
}

}  // namespace voidspan::dem
