#include "dem_fem/strain/strain_vtu.h"

#include <stdexcept>

#include "dem_fem/io/vtu_grid.h"

namespace voidspan::dem::strain {

void write_strain_vtu(const std::string& path, const DelaunayMesh& mesh, const StrainField& field,
                      std::span<const Vec3d> now, std::span<const std::uint8_t> zone,
                      std::span<const std::uint8_t> dilated) {
  namespace vtu = io::vtu;
  if (now.size() != mesh.reference.size() || field.size() != mesh.size() ||
      (!zone.empty() && zone.size() != mesh.size()) || (!dilated.empty() && dilated.size() != mesh.size()))
    throw std::invalid_argument("strain VTU writer: the mesh, field, positions and zones do not match");
  vtu::Grid g;
  g.points = now.size();
  g.point = [&](std::size_t i) { return now[i]; };
  g.cell_sizes.assign(mesh.size(), 4);
  g.connectivity.reserve(4 * mesh.size());
  for (const auto& t : mesh.tets)
    for (std::int32_t v : t) g.connectivity.push_back(v);
  g.cell_type = vtu::kTetra;
  g.point_data.push_back({"displacement_m", "Float64", 3, [&](std::ostream& o, std::size_t i, int c) {
                            vtu::put(o, now[i][c] - mesh.reference[i][c]);
                          }});
  auto real = [&](const char* name, const std::vector<double>& v) {
    g.cell_data.push_back({name, "Float64", 1, [&v](std::ostream& o, std::size_t i, int) { vtu::put(o, v[i]); }});
  };
  real("dV_over_V", field.dv_over_v);
  real("eps_v", field.eps_v);
  real("reference_volume_m3", mesh.volume_m3);
  real("quality", mesh.quality);
  auto flag = [&](const char* name, std::span<const std::uint8_t> v, std::uint8_t mask) {
    if (v.empty()) return;
    g.cell_data.push_back({name, "Int64", 1, [v, mask](std::ostream& o, std::size_t i, int) {
                             vtu::put(o, static_cast<std::int64_t>(v[i] & mask));
                           }});
  };
  flag("flags", mesh.flags, 0xff);
  g.cell_data.push_back({"excluded", "Int64", 1, [&](std::ostream& o, std::size_t i, int) {
                           vtu::put(o, static_cast<std::int64_t>((mesh.flags[i] & kExcluded) != 0));
                         }});
  flag("zone", zone, 1);
  flag("dilated_zone", dilated, 1);
  vtu::write_grid(path, g);
}

}  // namespace voidspan::dem::strain
