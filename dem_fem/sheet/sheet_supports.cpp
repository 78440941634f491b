#include "dem_fem/sheet/sheet_supports.h"

#include <algorithm>
#include <cmath>

#include "dem_fem/sheet/sheet_build.h"
#include "dem_fem/sheet/sheet_error.h"

namespace voidspan::dem {

namespace {

struct Box {
  SheetVec3 lo, hi;
};

Box reference_box(const SheetStore& s, const SheetInfo& info) {
  Box b{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (std::int32_t i = info.node_first; i < info.node_first + info.node_count; ++i) {
    const SheetVec3 p{s.x_ref[i], s.y_ref[i], s.z_ref[i]};
    for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
  }
  return b;
}

/// 1 for the nodes of the sheet's boundary edges (edges that belong to one triangle).
std::vector<char> boundary_nodes(const SheetStore& s, const SheetInfo& info) {
  std::vector<std::pair<std::int32_t, std::int32_t>> edges;
  for (std::int32_t e = info.element_first; e < info.element_first + info.element_count; ++e) {
    const std::int32_t n[3] = {s.n0[e], s.n1[e], s.n2[e]};
    for (int k = 0; k < 3; ++k) edges.push_back(std::minmax(n[k], n[(k + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  std::vector<char> on(s.node_count(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) on[edges[i].first] = on[edges[i].second] = 1;
    i = j;
  }
  return on;
}

bool selected(const NodeSelectorDef& d, const Box& sheet_box, double tol, const SheetVec3& p) {
  using K = NodeSelectorDef::Kind;
  using E = NodeSelectorDef::Edge;
  switch (d.kind) {
    case K::all:
      return true;
    case K::edge:
      switch (d.edge) {
        case E::xmin:
          return p[0] <= sheet_box.lo[0] + tol;
        case E::xmax:
          return p[0] >= sheet_box.hi[0] - tol;
        case E::ymin:
          return p[1] <= sheet_box.lo[1] + tol;
        case E::ymax:
          return p[1] >= sheet_box.hi[1] - tol;
      }
      return false;
    case K::box:
      for (int k = 0; k < 3; ++k)
        if (p[k] < d.box_min[k] - tol || p[k] > d.box_max[k] + tol) return false;
      return true;
    case K::boundary:
      return false;  // by topology, not position (apply_sheet_support)
  }
  return false;
}

}  // namespace

std::size_t apply_sheet_support(SheetStore& s, int sheet, const SupportDef& d, const std::string& c) {
  if (sheet < 0 || static_cast<std::size_t>(sheet) >= s.sheets.size())
    throw SheetError(c, "refers to sheet " + std::to_string(sheet) + ", which does not exist");
  if (!d.dofs[0] && !d.dofs[1] && !d.dofs[2]) throw SheetError(c + ".dofs", "selects no DOF (x, y, z all false)");
  if (!(d.nodes.tolerance_m >= 0.0)) throw SheetError(c + ".nodes.tolerance_m", "must be >= 0");
  for (double v : d.velocity_m_per_s)
    if (!std::isfinite(v)) throw SheetError(c + ".velocity_m_per_s", "must be finite");
  if (d.nodes.kind == NodeSelectorDef::Kind::box)
    for (int k = 0; k < 3; ++k)
      if (!(d.nodes.box_min[k] <= d.nodes.box_max[k]))
        throw SheetError(c + ".nodes.box_max", "must be >= box_min in every axis");
  const SheetInfo& info = s.sheets[static_cast<std::size_t>(sheet)];
  const Box b = reference_box(s, info);
  double extent = 0.0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, b.hi[k] - b.lo[k]);
  const double tol = d.nodes.tolerance_m > 0.0 ? d.nodes.tolerance_m : 1e-6 * extent;

  std::vector<std::uint8_t>* motion[3] = {&s.motion_x, &s.motion_y, &s.motion_z};
  std::vector<double>* vp[3] = {&s.v_prescribed_x, &s.v_prescribed_y, &s.v_prescribed_z};
  std::vector<double>* v[3] = {&s.vx, &s.vy, &s.vz};
  const bool by_topology = d.nodes.kind == NodeSelectorDef::Kind::boundary;
  const std::vector<char> on_boundary = by_topology ? boundary_nodes(s, info) : std::vector<char>();
  std::size_t count = 0;
  for (std::int32_t i = info.node_first; i < info.node_first + info.node_count; ++i) {
    if (by_topology ? !on_boundary[i] : !selected(d.nodes, b, tol, {s.x_ref[i], s.y_ref[i], s.z_ref[i]})) continue;
    ++count;
    for (int k = 0; k < 3; ++k) {
      if (!d.dofs[k]) continue;
      (*motion[k])[i] = static_cast<std::uint8_t>(d.motion);
      const double vel = d.motion == Motion::prescribed ? d.velocity_m_per_s[k] : 0.0;
      (*vp[k])[i] = vel;
      if (d.motion != Motion::free) (*v[k])[i] = vel;
    }
  }
  if (count == 0) throw SheetError(c + ".nodes", "selects no node of sheet '" + info.name + "'");
  update_inverse_masses(s, sheet);
  return count;
}

}  // namespace voidspan::dem
