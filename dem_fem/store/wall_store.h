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
  bool any_moving() const {
    for (const auto& v : velocity)
      if (v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0) return true;
    return false;
  }
};

}  // namespace voidspan::dem
