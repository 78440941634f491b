// Planar walls (boxes are expanded into six planes at build time). Each plane has a
// point, an inward unit normal, a material and a prescribed velocity; the force the
// particles exert on it is summed every step in a fixed order (deterministic).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace voidspan::dem {

struct WallStore {
  std::vector<std::string> name;
  std::vector<std::array<double, 3>> point, normal, velocity, force;
  std::vector<std::int32_t> material;
  std::vector<std::int64_t> contact_count;
  std::vector<std::array<double, 3>> point_at_rebuild;  // for the Verlet skin criterion
  // Control (def/scene_def.h, WallControlDef): the mode, and for stress control the
  // target, gain, speed cap, a fixed area (< 0: from the box's neighbouring faces) and
  // the box's first plane (-1 for a plane wall: its six planes are consecutive).
  enum Mode : std::uint8_t { kFixed = 0, kVelocity = 1, kStress = 2 };
  std::vector<std::uint8_t> mode;
  std::vector<double> target_stress, gain, max_speed, area;
  std::vector<std::int32_t> box_first;
  std::vector<double> stress;  // measured normal stress, compression positive, last step [Pa]

  std::size_t size() const { return name.size(); }

  /// The per-wall arrays a run changes (position, velocity, reference of the Verlet
  /// criterion): what a checkpoint carries. Name, normal and material come from the scene;
  /// force and contact_count are rewritten every step.
  template <class F>
  void for_each_array(F&& f) {
    f(point);
    f(velocity);
    f(point_at_rebuild);
  }
  /// Overlap R - (x - point).normal of a sphere (centre x, radius r) with plane w; > 0 in
  /// contact. The one formula of the kernel, the time-step estimate and the ledger.
  double overlap(std::size_t w, double x, double y, double z, double r) const {
    const auto& pt = point[w];
    const auto& nv = normal[w];
    return r - ((x - pt[0]) * nv[0] + (y - pt[1]) * nv[1] + (z - pt[2]) * nv[2]);
  }
  bool any_movable() const {
    for (const std::uint8_t m : mode)
      if (m != kFixed) return true;
    return false;
  }
  /// Current area of plane w: its fixed area, or for a box face the product of the box's
  /// extents across it, from the neighbouring faces' current points.
  double current_area(std::size_t w) const {
    if (area[w] >= 0.0 || box_first[w] < 0) return area[w];
    const auto b = static_cast<std::size_t>(box_first[w]);
    const std::size_t axis = (w - b) / 2;
    double a = 1.0;
    for (std::size_t k = 0; k < 3; ++k)
      if (k != axis) a *= point[b + 2 * k + 1][k] - point[b + 2 * k][k];
    return a;
  }
};

}  // namespace voidspan::dem
