// Minimal unit-quaternion algebra for the cluster rotation update (fem-dem §3.2).
// q = (w, x, y, z) maps body -> world.
#pragma once

#include <cmath>

namespace voidspan::dem {

struct Quat {
  double w, x, y, z;
};

/// q (x) (0, v)
inline Quat mul_pure(const Quat& q, double vx, double vy, double vz) {
  return {-q.x * vx - q.y * vy - q.z * vz, q.w * vx + q.y * vz - q.z * vy, q.w * vy + q.z * vx - q.x * vz,
          q.w * vz + q.x * vy - q.y * vx};
}

inline Quat normalised(const Quat& q) {
  const double s = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

/// World = R(q) body.
inline void rotate(const Quat& q, double bx, double by, double bz, double& ox, double& oy, double& oz) {
  const double ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  ox = (ww + xx - yy - zz) * bx + 2 * (xy - wz) * by + 2 * (xz + wy) * bz;
  oy = 2 * (xy + wz) * bx + (ww - xx + yy - zz) * by + 2 * (yz - wx) * bz;
  oz = 2 * (xz - wy) * bx + 2 * (yz + wx) * by + (ww - xx - yy + zz) * bz;
}

/// Body = R(q)^T world.
inline void rotate_inverse(const Quat& q, double wx_, double wy_, double wz_, double& ox, double& oy, double& oz) {
  rotate(Quat{q.w, -q.x, -q.y, -q.z}, wx_, wy_, wz_, ox, oy, oz);
}

/// Quaternion of a proper rotation matrix given by its columns (Shepperd's method).
inline Quat from_matrix(const double m[3][3]) {
  const double tr = m[0][0] + m[1][1] + m[2][2];
  Quat q;
  if (tr > 0) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    q = {0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
    q = {(m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
  } else if (m[1][1] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]);
    q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]);
    q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s};
  }
  return normalised(q);
}

}  // namespace voidspan::dem
