#include "dem_fem/model/cluster_shape.h"

#include <cmath>

namespace voidspan::dem {

ResolvedShape resolve_shape(const ClusterShapeDef& def) {
  ResolvedShape s;
  s.radii = def.radii;
  s.unit = cluster_union(def.offsets, def.radii);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.A[r][c] = s.unit.axes[static_cast<std::size_t>(c)][static_cast<std::size_t>(r)];
  for (std::size_t m = 0; m < def.offsets.size(); ++m) {
    double d[3], b[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) d[a] = def.offsets[m][static_cast<std::size_t>(a)] - s.unit.centroid[static_cast<std::size_t>(a)];
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) b[c] += s.A[r][c] * d[r];  // A^T d
    s.body_offsets.push_back({b[0], b[1], b[2]});
    s.bounding_radius = std::max(s.bounding_radius, std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) + def.radii[m]);
  }
  return s;
}

Quat cluster_orientation(const ResolvedShape& shape, const Vec3d& axis) {
  // Minimal rotation taking e_z onto the axis (Rodrigues), then R = R_axis A.
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double a[3] = {axis[0] / n, axis[1] / n, axis[2] / n};
  double Ra[3][3];
  const double c = a[2];
  if (c < -1.0 + 1e-12) {
    const double m[3][3] = {{1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) Ra[r][k] = m[r][k];
  } else {
    const double vx = -a[1], vy = a[0];  // e_z x a
    const double f = 1.0 / (1.0 + c);
    const double K[3][3] = {{0, 0, vy}, {0, 0, -vx}, {-vy, vx, 0}};
    const double K2[3][3] = {{-vy * vy, vx * vy, 0}, {vx * vy, -vx * vx, 0}, {0, 0, -(vx * vx + vy * vy)}};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) Ra[r][k] = (r == k ? 1.0 : 0.0) + K[r][k] + f * K2[r][k];
  }
  double M[3][3];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      M[r][k] = 0;
      for (int j = 0; j < 3; ++j) M[r][k] += Ra[r][j] * shape.A[j][k];
    }
  return from_matrix(M);
}

std::vector<Vec3d> member_world_positions(const ResolvedShape& shape, double D, const Quat& q, const Vec3d& pos) {
  std::vector<Vec3d> out;
  for (const Vec3d& b : shape.body_offsets) {
    double x, y, z;
    rotate(q, b[0] * D, b[1] * D, b[2] * D, x, y, z);
    out.push_back({pos[0] + x, pos[1] + y, pos[2] + z});
  }
  return out;
}

}  // namespace voidspan::dem
