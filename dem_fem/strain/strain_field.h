// Strain of each Delaunay tetrahedron between the reference state and a later frame
// (fem-dem §3.9), and the volume balance of a set of tetrahedra (a region, the dilated
// zone): mean volumetric strain and expansion coefficient C_e = V_now / V_ref.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "dem_fem/strain/delaunay_mesh.h"

namespace voidspan::dem::strain {

struct StrainField {
  std::vector<std::array<double, 9>> gradient;  ///< D = [u1-u0|u2-u0|u3-u0] [x1-x0|x2-x0|x3-x0]^-1, row-major
  std::vector<double> eps_v;                    ///< tr((D + D^T)/2): small strain
  std::vector<double> dv_over_v;                ///< det(I + D) - 1: exact
  std::size_t inverted = 0;                     ///< tetrahedra turned inside out (det(I + D) <= 0)
  std::size_t size() const { return dv_over_v.size(); }
};

/// `current_points[i]` is the position now of `mesh.reference[i]` (same order, same
/// count: std::invalid_argument otherwise; a NaN/Inf position is a TessellationError).
StrainField volumetric_strain(const DelaunayMesh& mesh, std::span<const Vec3d> current_points);

/// Where a tetrahedron belongs to a region: its reference centroid is inside.
struct Region {
  enum class Kind { everything, box, vertical_cylinder };
  Kind kind = Kind::everything;
  Vec3d min_m{0, 0, 0}, max_m{0, 0, 0};        ///< box
  std::array<double, 2> centre_m{0, 0};        ///< vertical cylinder: axis at (x, y) ...
  double radius_m = 0.0;                       ///< ... radius ...
  double z_min_m = -std::numeric_limits<double>::infinity();  ///< ... and height range
  double z_max_m = std::numeric_limits<double>::infinity();
  bool contains(const Vec3d& x) const;
  std::string describe() const;  ///< e.g. "vertical cylinder r = 0.5 m about (5, 0.25), z in [1, inf) m"
};

/// Volume balance of a set of tetrahedra. The excluded ones (kExcluded: slivers and the
/// hull's oversized skin) are left out of the sums and counted.
struct Expansion {
  std::size_t tets = 0;                   ///< in the set, excluded ones included
  std::size_t excluded = 0;
  double reference_volume_m3 = 0.0;       ///< of the kept tetrahedra
  double current_volume_m3 = 0.0;         ///< of the kept tetrahedra (signed)
  double excluded_volume_fraction = 0.0;  ///< reference volume of the excluded / of all in the set
  double mean_dv_over_v = 0.0;            ///< volume-weighted (= C_e - 1)
  double mean_eps_v = 0.0;                ///< volume-weighted small strain
  double expansion_coefficient = 1.0;     ///< C_e = current / reference volume, kept tetrahedra
  double expansion_coefficient_all = 1.0; ///< the same with the excluded ones (exact tiling)
};

/// `member[t]` != 0 selects tetrahedron t.
Expansion expansion(const DelaunayMesh& mesh, const StrainField& field, std::span<const std::uint8_t> member);
/// The tetrahedra whose reference centroid lies in `region`.
std::vector<std::uint8_t> region_members(const DelaunayMesh& mesh, const Region& region);
Expansion region_expansion(const DelaunayMesh& mesh, const StrainField& field, const Region& region);

/// The dilated zone: the face-connected sets of kept tetrahedra with dV/V > threshold that
/// reach into `seed` (at least one of their tetrahedra has its centroid there).
std::vector<std::uint8_t> dilated_zone(const DelaunayMesh& mesh, const StrainField& field, double threshold,
                                       const Region& seed);

}  // namespace voidspan::dem::strain
