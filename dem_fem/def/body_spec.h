// A body as produced by the particle sources, before it is placed in the stores:
// a sphere, or a cluster of `shape` scaled by `diameter`.
#pragma once

#include <cstdint>

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem {

struct BodySpec {
  Vec3d position{0, 0, 0};  ///< sphere centre / cluster centroid
  Vec3d velocity{0, 0, 0};
  Vec3d omega{0, 0, 0};
  Vec3d axis{0, 0, 1};      ///< cluster: world direction of the shape's z axis
  double diameter = 0.0;    ///< sphere diameter / cluster scale D
  std::int32_t material = 0;
  Mobility mobility = Mobility::free;
  std::int32_t source = 0;
  bool cluster = false;
  /// Cluster: index into the scene's resolved shapes when the body has its own (a
  /// cluster read member by member from a file); -1 = its source's shape.
  std::int32_t shape = -1;
};

inline std::size_t shape_index(const BodySpec& b) { return static_cast<std::size_t>(b.shape >= 0 ? b.shape : b.source); }

}  // namespace voidspan::dem
