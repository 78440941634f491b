#include "calibration/control_volume.h"

#include <vector>

namespace voidspan::calib {

double solid_volume_in_box(const dem::Simulation& sim, double density, const dem::AxisBox& box, std::int32_t material) {
  const dem::ParticleView p = dem::particles(sim);
  const dem::ClusterView c = dem::clusters(sim);
  const auto counted = [&](std::size_t i) { return material < 0 || p.material[i] == material; };
  auto inside = [&](std::size_t i) {  // the sphere lies wholly in the box
    const double r = p.radius[i];
    return p.x[i] - r >= box.lo[0] && p.x[i] + r <= box.hi[0] && p.y[i] - r >= box.lo[1] && p.y[i] + r <= box.hi[1] &&
           p.z[i] - r >= box.lo[2] && p.z[i] + r <= box.hi[2];
  };
  auto touches = [&](std::size_t i) {  // the sphere's bounding box meets the box
    const double r = p.radius[i];
    return p.x[i] + r > box.lo[0] && p.x[i] - r < box.hi[0] && p.y[i] + r > box.lo[1] && p.y[i] - r < box.hi[1] &&
           p.z[i] + r > box.lo[2] && p.z[i] - r < box.hi[2];
  };
  // Members grouped by cluster (counting sort: the store's order is not relied on).
  std::vector<std::size_t> begin(c.size() + 1, 0), members(p.size());
  std::vector<char> of_material(c.size(), 0);
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!counted(i)) continue;
    if (p.cluster[i] >= 0) {
      ++begin[static_cast<std::size_t>(p.cluster[i]) + 1];
      of_material[static_cast<std::size_t>(p.cluster[i])] = 1;
    } else if (touches(i)) {
      solid += dem::sphere_box_volume({p.x[i], p.y[i], p.z[i]}, p.radius[i], box);
    }
  }
  for (std::size_t k = 0; k < c.size(); ++k) begin[k + 1] += begin[k];
  std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (counted(i) && p.cluster[i] >= 0) members[fill[static_cast<std::size_t>(p.cluster[i])]++] = i;
  std::vector<dem::Vec3d> centres;
  std::vector<double> radii;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!of_material[k]) continue;
    bool all_in = true, any_near = false;
    for (std::size_t j = begin[k]; j < begin[k + 1]; ++j) {
      all_in = all_in && inside(members[j]);
      any_near = any_near || touches(members[j]);
    }
    if (all_in) {
      solid += c.mass[k] / density;  // the engine's exact union
    } else if (any_near) {
      centres.clear();
      radii.clear();
      for (std::size_t j = begin[k]; j < begin[k + 1]; ++j) {
        const std::size_t i = members[j];
        centres.push_back({p.x[i], p.y[i], p.z[i]});
        radii.push_back(p.radius[i]);
      }
      solid += dem::union_box_volume(centres, radii, box);
    }
  }
  return solid;
}

double box_porosity(const dem::Simulation& sim, double density, const dem::AxisBox& box, std::int32_t material) {
  const double volume = (box.hi[0] - box.lo[0]) * (box.hi[1] - box.lo[1]) * (box.hi[2] - box.lo[2]);
  return 1.0 - solid_volume_in_box(sim, density, box, material) / volume;
}

}  // namespace voidspan::calib
