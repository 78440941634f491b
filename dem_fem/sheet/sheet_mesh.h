// A sheet's triangle mesh in its reference (unstressed) configuration, and its checks.
// Nodes are 3-D points; triangles list 3 node indices (0-based), counter-clockwise seen
// from the side the sheet's reference normal points to.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dem_fem/sheet/sheet_vec.h"

namespace voidspan::dem {

struct SheetMesh {
  std::vector<SheetVec3> nodes;                        ///< reference positions [m]
  std::vector<std::array<std::int32_t, 3>> triangles;  ///< node indices
};

struct MeshCheckDef {
  /// Triangles must face this way (normal . reference_normal > 0); unit length not needed.
  SheetVec3 reference_normal{0.0, 0.0, 1.0};
  /// Two nodes closer than this are duplicates [m]; 0 = 1e-9 x the bounding-box diagonal.
  double duplicate_tolerance_m = 0.0;
  /// A triangle whose area is below this fraction of its longest edge squared is
  /// degenerate (a sliver that would give huge shape-function gradients).
  double degenerate_area_ratio = 1e-10;
};

/// Throws SheetError listing every problem found (up to 20, each naming the item as
/// "<context>.nodes[i]" / "<context>.triangles[t]"): empty mesh, non-finite coordinates,
/// out-of-range or repeated indices, degenerate (zero-area) triangles, triangles facing
/// away from the reference normal (inverted), edges shared with the same orientation by
/// two triangles (inconsistent with a neighbour, or a duplicated triangle) or by more
/// than two (non-manifold), unreferenced nodes, duplicate nodes.
void check_sheet_mesh(const SheetMesh& mesh, const MeshCheckDef& def = {}, const std::string& context = "mesh");

}  // namespace voidspan::dem
