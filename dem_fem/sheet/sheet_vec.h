// The few 3-vector operations the sheet's setup code needs (meshes, reference frames,
// supports). The hot kernels work on the SoA arrays directly and do not use these.
#pragma once

#include <array>
#include <cmath>

namespace voidspan::dem {

using SheetVec3 = std::array<double, 3>;

/// In a namespace of their own so they cannot collide with the engine's vector helpers.
namespace svec {

inline SheetVec3 sub(const SheetVec3& a, const SheetVec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline SheetVec3 add(const SheetVec3& a, const SheetVec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline SheetVec3 scale(const SheetVec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const SheetVec3& a, const SheetVec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline SheetVec3 cross(const SheetVec3& a, const SheetVec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const SheetVec3& a) { return std::sqrt(dot(a, a)); }

}  // namespace svec
}  // namespace voidspan::dem
