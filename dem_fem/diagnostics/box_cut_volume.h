// The volume of a sphere, or of a union of overlapping spheres (a rigid cluster), that
// lies inside an axis-aligned box: the solid volume of an inner control volume
// (docs/triaxial.md "Porosity in an inner control volume").
//
// A union of balls is the disjoint union of each ball cut by its power cell (the
// half-spaces of the radical planes with the other members), so the union's volume in
// the box is the sum over members of sphere ∩ half-spaces ∩ box. That volume is
// integrated along z: each slice is a disk cut by a convex polygon (the box's rectangle
// clipped by the half-spaces), whose area is exact (a sum of circle-triangle areas).
// The z integral is adaptive Gauss-Kronrod (7/15), split at the slices where the area
// is not smooth, to |Kronrod - Gauss| below 1e-7 of the sphere's volume (the actual
// error is far smaller: the tests hold it to 1e-9 against spherical caps).
#pragma once

#include <span>
#include <vector>

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem {

struct AxisBox {
  Vec3d lo{0, 0, 0}, hi{0, 0, 0};
};

/// The half-space n . x <= c.
struct HalfSpace {
  Vec3d n{0, 0, 1};
  double c = 0.0;
};

/// Volume of {|x - centre| <= r} ∩ box ∩ every cut [m^3].
double sphere_box_volume(const Vec3d& centre, double r, const AxisBox& box, std::span<const HalfSpace> cuts = {});

/// Volume of the union of the spheres (centres, radii) inside the box [m^3], exact
/// for any overlap between them (power-cell decomposition).
double union_box_volume(std::span<const Vec3d> centres, std::span<const double> radii, const AxisBox& box);

}  // namespace voidspan::dem
