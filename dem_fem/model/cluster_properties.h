// Mass properties of a rigid cluster of overlapping spheres from the exact union
// volume (fem-dem §3.2: overlaps are not double counted), per unit density.
//  - two equal spheres: the axisymmetric profile r(z)^2 = R^2 - (|z| - d/2)^2 integrated
//    exactly (polynomial integrands, Gauss-Legendre of sufficient order);
//  - n spheres: deterministic column quadrature: for every (x, y) column of a midpoint
//    grid the union of the spheres' chords is found exactly and the z-moments integrated
//    in closed form (no Monte Carlo, same result on every run).
#pragma once

#include <array>
#include <vector>

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem {

struct UnionProperties {
  double volume = 0.0;                    ///< [m^3]
  Vec3d centroid{0, 0, 0};                ///< in the input frame
  std::array<double, 3> principal{};      ///< principal inertia / density [m^5], ascending
  std::array<Vec3d, 3> axes{};            ///< principal axes (input frame), right-handed
  std::array<double, 6> tensor{};         ///< inertia/density about the centroid: xx yy zz xy xz yz
};

/// Two spheres of radius R with centre distance d (0 <= d), centres on the z axis at
/// -d/2 and +d/2. For d = R: V = 9/4 pi R^3, I_axial = 17/40 m R^2, I_trans = 59/80 m R^2.
UnionProperties two_sphere_union(double R, double d);

/// Any number of spheres (column quadrature with `columns` x `columns` columns).
UnionProperties sphere_union(const std::vector<Vec3d>& centres, const std::vector<double>& radii, int columns = 600);

/// Chooses the exact two-sphere formula when it applies, else the quadrature.
UnionProperties cluster_union(const std::vector<Vec3d>& centres, const std::vector<double>& radii);

}  // namespace voidspan::dem
