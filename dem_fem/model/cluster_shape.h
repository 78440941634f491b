// A cluster shape resolved once per source: union properties for D = 1, member offsets
// in the principal (body) frame relative to the centroid, and the orientation helpers
// that place a cluster with its shape z axis along a given world direction.
#pragma once

#include <vector>

#include "dem_fem/model/cluster_properties.h"
#include "dem_fem/model/quaternion.h"

namespace voidspan::dem {

struct ResolvedShape {
  UnionProperties unit;             // for D = 1 (volume scales D^3, inertia/density D^5)
  std::vector<Vec3d> body_offsets;  // principal frame, centroid origin, D = 1
  std::vector<double> radii;        // D = 1
  double A[3][3] = {};              // columns: principal axes in the shape frame
  double bounding_radius = 0.0;     // max |offset| + radius, D = 1
};

ResolvedShape resolve_shape(const ClusterShapeDef& def);

/// Body -> world orientation of a cluster whose shape z axis points along `axis`.
Quat cluster_orientation(const ResolvedShape& shape, const Vec3d& axis);

/// World centres of the members of a cluster (scale D, centroid at `pos`).
std::vector<Vec3d> member_world_positions(const ResolvedShape& shape, double D, const Quat& q, const Vec3d& pos);

}  // namespace voidspan::dem
