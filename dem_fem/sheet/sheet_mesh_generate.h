// Generated sheet meshes: a structured rectangle and a ring-structured disc. Both are
// planar, in the plane spanned by two orthonormal in-plane axes u, v through an origin,
// with triangles counter-clockwise about u x v (their reference normal).
#pragma once

#include "dem_fem/sheet/sheet_mesh.h"

namespace voidspan::dem {

/// How each rectangular cell is split.
enum class DiagonalPattern {
  uniform,      ///< every cell along the same diagonal (directionally biased; for tests)
  alternating,  ///< the diagonal alternates in a checkerboard: no preferred direction. Default
  crossed,      ///< 4 triangles per cell around a centre node (union-jack; symmetric, more nodes)
};

struct RectangularMeshDef {
  SheetVec3 origin{0.0, 0.0, 0.0};            ///< corner of the rectangle [m] (z = z0 for a horizontal sheet)
  SheetVec3 axis_u{1.0, 0.0, 0.0};            ///< unit in-plane axis of the length_u side
  SheetVec3 axis_v{0.0, 1.0, 0.0};            ///< unit in-plane axis of the length_v side, orthogonal to axis_u
  double length_u_m = 1.0, length_v_m = 1.0;  ///< > 0
  /// Cells along u and v (>= 1); 0 = ceil(length / element_size_m).
  int cells_u = 0, cells_v = 0;
  double element_size_m = 0.0;  ///< cell side when the counts are 0 [m]
  DiagonalPattern pattern = DiagonalPattern::alternating;
};

/// Nodes row by row (index j (cells_u + 1) + i at origin + i du u + j dv v), then, for
/// the crossed pattern, one centre node per cell (row by row).
SheetMesh rectangular_sheet_mesh(const RectangularMeshDef& def, const std::string& context = "mesh");

struct DiscMeshDef {
  SheetVec3 centre{0.0, 0.0, 0.0};
  SheetVec3 axis_u{1.0, 0.0, 0.0}, axis_v{0.0, 1.0, 0.0};  ///< orthonormal in-plane axes
  double radius_m = 1.0;                                   ///< > 0
  int rings = 10;                                          ///< >= 1; ring j has 6j nodes at radius j R / rings
};

/// Node 0 at the centre, then ring after ring (ring j starts at angle 0); the outer
/// ring's nodes lie exactly on the circle. 6 rings^2 triangles of near-uniform size,
/// without the directional bias of a structured grid.
SheetMesh disc_sheet_mesh(const DiscMeshDef& def, const std::string& context = "mesh");

}  // namespace voidspan::dem
