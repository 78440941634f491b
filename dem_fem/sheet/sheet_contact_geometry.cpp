#include "dem_fem/sheet/sheet_contact_geometry.h"

#include <algorithm>

namespace voidspan::dem {

using namespace scv;

namespace {

/// Closest point of segment (a, b) to p as the parameter t in [0, 1] (t = 0 for a
/// zero-length segment).
double segment_parameter(V3 a, V3 b, V3 p) {
  const V3 ab = b - a;
  const double l2 = norm2(ab);
  if (!(l2 > 0.0)) return 0.0;
  return std::clamp(dot(p - a, ab) / l2, 0.0, 1.0);
}

TriangleClosestPoint from_weights(V3 a, V3 b, V3 c, double w0, double w1, double w2, SheetFeatureKind kind,
                                  int local) {
  TriangleClosestPoint r;
  r.w[0] = w0;
  r.w[1] = w1;
  r.w[2] = w2;
  r.q = (w0 * a + w1 * b) + w2 * c;
  r.kind = kind;
  r.local = local;
  return r;
}

/// Degenerate fallback: nearest of the three edges (first one on ties).
TriangleClosestPoint closest_on_edges(V3 a, V3 b, V3 c, V3 p) {
  const V3 x[3] = {a, b, c};
  TriangleClosestPoint best{};
  double best_d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    const double t = segment_parameter(x[k], x[k1], p);
    double w[3] = {0.0, 0.0, 0.0};
    SheetFeatureKind kind = SheetFeatureKind::kEdge;
    int local = k;
    if (t <= 0.0) {
      kind = SheetFeatureKind::kNode;
      w[k] = 1.0;
    } else if (t >= 1.0) {
      kind = SheetFeatureKind::kNode;
      local = k1;
      w[k1] = 1.0;
    } else {
      w[k] = 1.0 - t;
      w[k1] = t;
    }
    const TriangleClosestPoint r = from_weights(a, b, c, w[0], w[1], w[2], kind, local);
    const double d2 = norm2(p - r.q);
    if (k == 0 || d2 < best_d2) {
      best = r;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace

TriangleClosestPoint closest_point_on_triangle(V3 a, V3 b, V3 c, V3 p) {
  const V3 ab = b - a, ac = c - a, bc = c - b;
  const double l2 = std::max({norm2(ab), norm2(ac), norm2(bc)});
  const double area2 = norm2(cross(ab, ac));  // (2 area)^2
  if (!(area2 > kSliverRatio2 * l2 * l2)) return closest_on_edges(a, b, c, p);

  // Vertex regions, then edge regions, then the face (Ericson §5.1.5).
  const V3 ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return from_weights(a, b, c, 1.0, 0.0, 0.0, SheetFeatureKind::kNode, 0);
  const V3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return from_weights(a, b, c, 0.0, 1.0, 0.0, SheetFeatureKind::kNode, 1);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);  // d1 - d3 = |ab|^2 > 0
    return from_weights(a, b, c, 1.0 - v, v, 0.0, SheetFeatureKind::kEdge, 0);
  }
  const V3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return from_weights(a, b, c, 0.0, 0.0, 1.0, SheetFeatureKind::kNode, 2);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);  // |ac|^2
    return from_weights(a, b, c, 1.0 - w, 0.0, w, SheetFeatureKind::kEdge, 2);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));  // |bc|^2
    return from_weights(a, b, c, 0.0, 1.0 - w, w, SheetFeatureKind::kEdge, 1);
  }
  // va + vb + vc = |ab x ac|^2 > 0 (checked above).
  const double inv = 1.0 / (va + vb + vc);
  const double v = vb * inv, w = vc * inv;
  return from_weights(a, b, c, 1.0 - v - w, v, w, SheetFeatureKind::kFace, -1);
}

V3 triangle_cross(const SheetTopology& topo, const SheetNodesView& nodes, std::uint32_t t) {
  const auto& tv = topo.tri[t];
  const V3 a = nodes.pos(tv[0]);
  return cross(nodes.pos(tv[1]) - a, nodes.pos(tv[2]) - a);
}

namespace sheet_detail {

V3 feature_pseudo_normal(const SheetTopology& topo, const SheetNodesView& nodes, std::uint32_t feature) {
  V3 s{};
  const std::uint32_t i = topo.index(feature);
  if (topo.kind(feature) == SheetFeatureKind::kEdge) {
    for (std::uint32_t t : topo.edge_tri[i])
      if (t != kNoTriangle) s = s + triangle_cross(topo, nodes, t);
    return s;
  }
  for (std::uint32_t k = topo.node_tri_begin[i]; k < topo.node_tri_begin[i + 1]; ++k)
    s = s + triangle_cross(topo, nodes, topo.node_tri[k]);
  return s;
}

void canonical_feature_point(const SheetTopology& topo, const SheetNodesView& nodes, std::uint32_t feature, V3 c,
                             SheetCandidate& out) {
  out.n_nodes = static_cast<std::int8_t>(topo.feature_nodes(feature, out.nodes));
  out.nodes[2] = out.nodes[1] = out.n_nodes == 1 ? out.nodes[0] : out.nodes[1];  // unused slots: weight 0
  if (out.n_nodes == 1) {
    out.w[0] = 1.0;
    out.w[1] = out.w[2] = 0.0;
    out.q = nodes.pos(out.nodes[0]);
    return;
  }
  const V3 a = nodes.pos(out.nodes[0]), b = nodes.pos(out.nodes[1]);
  const double t = segment_parameter(a, b, c);
  out.w[0] = 1.0 - t;
  out.w[1] = t;
  out.w[2] = 0.0;
  out.q = out.w[0] * a + out.w[1] * b;
}

}  // namespace sheet_detail

}  // namespace voidspan::dem
