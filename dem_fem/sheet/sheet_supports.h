// Supports of a sheet: fixed, free or prescribed-velocity DOFs on selected nodes
// (fem-dem §1.7). Nodes are selected by their reference positions, so a support means
// the same nodes whatever the sheet does. Supports apply in order; a later one
// overrides the selected DOFs of an earlier one (e.g. "all nodes: y fixed" for plane
// strain, then "edge xmin: all fixed").
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "dem_fem/sheet/sheet_store.h"

namespace voidspan::dem {

struct NodeSelectorDef {
  enum class Kind {
    all,       ///< every node of the sheet
    edge,      ///< the nodes at the sheet's extreme reference x or y (a rectangle's side)
    box,       ///< the nodes whose reference position lies in [box_min, box_max]
    boundary,  ///< the nodes on the mesh boundary (edges of one triangle only): clamps a perimeter
  };
  enum class Edge { xmin, xmax, ymin, ymax };
  Kind kind = Kind::all;
  Edge edge = Edge::xmin;
  SheetVec3 box_min{0.0, 0.0, 0.0}, box_max{0.0, 0.0, 0.0};  ///< [m], global axes
  /// Slack of the edge and box tests [m]; 0 = 1e-6 x the sheet's largest reference extent.
  double tolerance_m = 0.0;
};

struct SupportDef {
  NodeSelectorDef nodes;
  Motion motion = Motion::fixed;
  std::array<bool, 3> dofs{true, true, true};  ///< which of x, y, z it sets
  SheetVec3 velocity_m_per_s{0.0, 0.0, 0.0};   ///< prescribed motion only
};

/// Applies the support to the sheet's nodes (sets the velocity of the selected DOFs to
/// the prescribed one, 0 for fixed) and updates the inverse masses; returns the number
/// of nodes selected. A support that selects no node, or sets no DOF, is an input error
/// (SheetError naming `context`).
std::size_t apply_sheet_support(SheetStore& store, int sheet, const SupportDef& def,
                                const std::string& context = "supports[0]");

}  // namespace voidspan::dem
