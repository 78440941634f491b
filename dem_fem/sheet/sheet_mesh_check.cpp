#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>

#include "dem_fem/sheet/sheet_error.h"
#include "dem_fem/sheet/sheet_mesh.h"

namespace voidspan::dem {

namespace {

constexpr std::size_t kMaxListed = 20;

/// Problems found so far; thrown together so a user fixes a mesh in one pass.
struct Problems {
  std::vector<std::pair<std::string, std::string>> items;  // field, rule
  std::size_t total = 0;
  void add(std::string field, std::string rule) {
    if (items.size() < kMaxListed) items.emplace_back(std::move(field), std::move(rule));
    ++total;
  }
  void throw_if_any() const {
    if (items.empty()) return;
    std::ostringstream s;
    s << items[0].second;
    for (std::size_t k = 1; k < items.size(); ++k) s << "; " << items[k].first << ": " << items[k].second;
    if (total > items.size()) s << "; ... and " << total - items.size() << " more problem(s)";
    throw SheetError(items[0].first, s.str());
  }
};

std::string tri_text(const std::array<std::int32_t, 3>& t) {
  std::ostringstream s;  // not string operator+: GCC 12 warns falsely (-Wrestrict, PR 105651)
  s << '(' << t[0] << ", " << t[1] << ", " << t[2] << ')';
  return s.str();
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// Triangles whose indices are in range and distinct (the later checks need them).
std::vector<char> check_indices(const SheetMesh& m, const std::string& c, Problems& p) {
  const auto n = static_cast<std::int64_t>(m.nodes.size());
  std::vector<char> ok(m.triangles.size(), 1);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tr = m.triangles[t];
    const std::string f = c + ".triangles[" + std::to_string(t) + "]";
    for (int k = 0; k < 3; ++k)
      if (tr[k] < 0 || tr[k] >= n) {
        p.add(f, "node index " + std::to_string(tr[k]) + " in " + tri_text(tr) + " is out of range [0, " +
                     std::to_string(n) + ")");
        ok[t] = 0;
      }
    if (ok[t] && (tr[0] == tr[1] || tr[1] == tr[2] || tr[0] == tr[2])) {
      p.add(f, tri_text(tr) + " repeats a node: degenerate triangle");
      ok[t] = 0;
    }
  }
  return ok;
}

void check_shapes(const SheetMesh& m, const MeshCheckDef& d, const std::string& c, std::vector<char>& ok, Problems& p) {
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (!ok[t]) continue;
    const auto& tr = m.triangles[t];
    const SheetVec3 &a = m.nodes[tr[0]], &b = m.nodes[tr[1]], &e = m.nodes[tr[2]];
    const SheetVec3 u = svec::sub(b, a), v = svec::sub(e, a), w = svec::sub(e, b);
    const SheetVec3 n = svec::cross(u, v);
    const double area = 0.5 * svec::norm(n);
    const double longest2 = std::max({svec::dot(u, u), svec::dot(v, v), svec::dot(w, w)});
    const std::string f = c + ".triangles[" + std::to_string(t) + "]";
    if (!(area > d.degenerate_area_ratio * longest2)) {
      p.add(f, tri_text(tr) + " is degenerate: area " + num(area) + " m^2 (collinear or coincident nodes)");
      ok[t] = 0;
    } else if (!(svec::dot(n, d.reference_normal) > 0.0)) {
      p.add(f, tri_text(tr) +
                   " is inverted: it faces away from the reference normal (list its nodes counter-clockwise seen "
                   "from the side the reference normal points to)");
      ok[t] = 0;
    }
  }
}

/// Each directed edge a->b of a well-oriented surface appears once, and its reverse at
/// most once (the neighbour). Same direction twice: the neighbours disagree on the
/// orientation (or a triangle is duplicated); three or more: non-manifold.
void check_edges(const SheetMesh& m, const std::string& c, const std::vector<char>& ok, Problems& p) {
  struct Edge {
    std::int32_t lo, hi, tri;
    bool forward;  // lo -> hi in the triangle's node order
  };
  std::vector<Edge> edges;
  edges.reserve(3 * m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (!ok[t]) continue;
    const auto& tr = m.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = tr[k], b = tr[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<std::int32_t>(t), a < b});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return std::tie(x.lo, x.hi, x.tri) < std::tie(y.lo, y.hi, y.tri); });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    const std::string edge = "edge (" + std::to_string(edges[i].lo) + ", " + std::to_string(edges[i].hi) + ")";
    const std::string f = c + ".triangles[" + std::to_string(edges[i + (j - i > 1)].tri) + "]";
    if (j - i > 2)
      p.add(f, edge + " is shared by " + std::to_string(j - i) + " triangles (non-manifold; first triangles[" +
                   std::to_string(edges[i].tri) + "])");
    else if (j - i == 2 && edges[i].forward == edges[i + 1].forward)
      p.add(f, "orientation inconsistent with its neighbour triangles[" + std::to_string(edges[i].tri) +
                   "]: both run " + edge + " in the same direction (flipped or duplicated triangle)");
    i = j;
  }
}

void check_nodes(const SheetMesh& m, const MeshCheckDef& d, const std::string& c, Problems& p) {
  std::vector<char> used(m.nodes.size(), 0);
  for (const auto& tr : m.triangles)
    for (std::int32_t k : tr)
      if (k >= 0 && static_cast<std::size_t>(k) < m.nodes.size()) used[k] = 1;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (!used[i]) p.add(c + ".nodes[" + std::to_string(i) + "]", "is referenced by no triangle (unreferenced node)");

  SheetVec3 lo = m.nodes[0], hi = m.nodes[0];
  for (const SheetVec3& x : m.nodes)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  const double tol = d.duplicate_tolerance_m > 0.0 ? d.duplicate_tolerance_m : 1e-9 * svec::norm(svec::sub(hi, lo));
  // Sort by x and compare within an x-window of tol: O(n log n) for any sheet.
  std::vector<std::int32_t> order(m.nodes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::int32_t a, std::int32_t b) { return std::tie(m.nodes[a][0], a) < std::tie(m.nodes[b][0], b); });
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && m.nodes[order[j]][0] - m.nodes[order[i]][0] <= tol; ++j) {
      const double dist = svec::norm(svec::sub(m.nodes[order[j]], m.nodes[order[i]]));
      if (dist <= tol) {
        const auto [a, b] = std::minmax(order[i], order[j]);
        p.add(c + ".nodes[" + std::to_string(b) + "]", "duplicates nodes[" + std::to_string(a) + "] (distance " +
                                                           num(dist) + " m <= tolerance " + num(tol) + " m)");
      }
    }
}

}  // namespace

void check_sheet_mesh(const SheetMesh& mesh, const MeshCheckDef& def, const std::string& context) {
  if (mesh.nodes.empty() || mesh.triangles.empty())
    throw SheetError(context, "the mesh has " + std::to_string(mesh.nodes.size()) + " nodes and " +
                                  std::to_string(mesh.triangles.size()) + " triangles: it needs at least one triangle");
  if (!(svec::norm(def.reference_normal) > 0.0)) throw SheetError(context + ".reference_normal", "must not be zero");
  Problems p;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
    for (double v : mesh.nodes[i])
      if (!std::isfinite(v)) {
        p.add(context + ".nodes[" + std::to_string(i) + "]", "has a non-finite coordinate");
        break;
      }
  p.throw_if_any();  // the geometric checks below need finite coordinates
  std::vector<char> ok = check_indices(mesh, context, p);
  check_shapes(mesh, def, context, ok, p);
  check_edges(mesh, context, ok, p);
  check_nodes(mesh, def, context, p);
  p.throw_if_any();
}

}  // namespace voidspan::dem
