// Delaunay tessellation of a point set (body centres at a reference state), done once
// and reused for any number of later frames (strain_field.h). qhull (reentrant C
// library) builds it; the mesh keeps only plain arrays, no qhull state.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem::strain {

/// The points cannot be tessellated: fewer than 4, a NaN/Inf coordinate (the message
/// names the index), all coplanar or collinear, or qhull failed (its message is quoted).
class TessellationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Shape flags of a reference tetrahedron (bits of DelaunayMesh::flags).
enum TetFlag : std::uint8_t {
  kSliver = 1,     ///< quality < quality_min: nearly flat (four almost coplanar vertices)
  kOversized = 2,  ///< longest edge > edge_factor x the median edge of the mesh (hull skin)
  kOnHull = 4,     ///< has a face without neighbour: on the hull (information; not excluded by itself)
};
inline constexpr std::uint8_t kExcluded = kSliver | kOversized;  ///< left out of region sums

struct TessellationOptions {
  /// Sliver bound on the normalised volume q = 6 sqrt(2) V / l_rms^3 (1 for the regular
  /// tetrahedron, 0 for a flat one; l_rms = root mean square of the 6 edges).
  double quality_min = 0.05;
  /// A tetrahedron whose longest edge exceeds this many median edge lengths does not join
  /// neighbouring bodies: it bridges a free surface's hollows on the hull.
  double edge_factor = 3.0;
};

struct DelaunayMesh {
  std::vector<Vec3d> reference;                  ///< the input points [m]
  std::vector<std::array<std::int32_t, 4>> tets; ///< vertex indices, positively oriented
  /// Across the face opposite vertex k; -1 on the hull (or next to a dropped flat tetrahedron).
  std::vector<std::array<std::int32_t, 4>> neighbours;
  std::vector<double> volume_m3;                 ///< reference volume (> 0)
  std::vector<std::array<double, 9>> inverse_edges;  ///< [x1-x0|x2-x0|x3-x0]^-1, row-major [1/m]
  std::vector<Vec3d> centroid;                   ///< reference centroid [m]
  std::vector<double> quality;                   ///< q above, in [0, 1]
  std::vector<std::uint8_t> flags;               ///< TetFlag bits
  double median_edge_m = 0.0;
  TessellationOptions options;
  std::size_t unused_points = 0;  ///< points in no tetrahedron (duplicates, qhull's coplanar points)
  std::size_t size() const { return tets.size(); }
  std::size_t count(std::uint8_t flag) const;
};

/// Delaunay tetrahedra of `reference_points` (qhull "d Qbb Qc Qz Qt"). TessellationError
/// for input with no tetrahedron (see above). Cospherical groups (lattices) are split
/// into tetrahedra, some of them flat: they get kSliver.
DelaunayMesh tessellate(std::span<const Vec3d> reference_points, const TessellationOptions& options = {});

}  // namespace voidspan::dem::strain
