#include "dem_fem/io/contact_lines.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace voidspan::dem::io {

ContactLines contact_lines(const ParticleView& p, std::span<const ContactRecord> contacts) {
  // Ids are dense from 0 in scene order (simulation.h), so a vector maps id -> index.
  std::int64_t max_id = -1;
  for (std::int64_t id : p.id) max_id = std::max(max_id, id);
  std::vector<std::int64_t> index(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t i = 0; i < p.id.size(); ++i) index[static_cast<std::size_t>(p.id[i])] = static_cast<std::int64_t>(i);
  auto centre = [&](std::int64_t id) {
    if (id < 0 || id > max_id || index[static_cast<std::size_t>(id)] < 0)
      throw std::out_of_range("contact names sphere id " + std::to_string(id) + ", which is not in the particle view");
    const auto i = static_cast<std::size_t>(index[static_cast<std::size_t>(id)]);
    return Vec3d{p.x[i], p.y[i], p.z[i]};
  };
  ContactLines out;
  for (const auto& c : contacts) {
    out.end_a_m.push_back(centre(c.id_a));
    out.end_b_m.push_back(c.kind == ContactKind::particle_particle ? centre(c.id_b) : c.point);
    out.normal_force_N.push_back(c.force[0] * c.normal[0] + c.force[1] * c.normal[1] + c.force[2] * c.normal[2]);
    out.kind.push_back(static_cast<std::int32_t>(c.kind));
    out.wall.push_back(c.kind == ContactKind::particle_wall ? c.body_b : -1);
  }
  return out;
}

}  // namespace voidspan::dem::io
