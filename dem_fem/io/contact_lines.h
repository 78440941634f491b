// Contacts as drawable line segments: particle-particle contacts join the two sphere
// centres, the others (walls, sheet) join the sphere centre to the contact point. Built from the
// facade's copied-out records at output frequency (ids are mapped to current indices).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dem_fem/scene/simulation.h"

namespace voidspan::dem::io {

struct ContactLines {
  std::vector<Vec3d> end_a_m, end_b_m;
  std::vector<double> normal_force_N;  ///< force . normal (compression positive)
  std::vector<std::int32_t> kind;      ///< ContactKind value
  std::vector<std::int32_t> wall;      ///< wall index for a wall contact, else -1
  std::size_t size() const { return end_a_m.size(); }
};

ContactLines contact_lines(const ParticleView& particles, std::span<const ContactRecord> contacts);

/// Axis-aligned box used to draw infinite wall planes as finite polygons.
struct Box {
  Vec3d min_m{0, 0, 0}, max_m{1, 1, 1};
};

}  // namespace voidspan::dem::io
