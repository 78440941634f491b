#include "dem_fem/strain/strain_report.h"

#include <filesystem>
#include <vector>

#include "dem_fem/strain/strain_vtu.h"

namespace voidspan::dem::strain {

StrainSummary delaunay_strain_report(std::span<const Vec3d> reference, std::span<const Vec3d> current,
                                     const StrainReportOptions& o, const std::string& output_dir) {
  const DelaunayMesh mesh = tessellate(reference, o.tessellation);
  const StrainField field = volumetric_strain(mesh, current);
  StrainSummary s;
  s.bodies = reference.size();
  s.tets = mesh.size();
  s.slivers = mesh.count(kSliver);
  s.oversized = mesh.count(kOversized);
  s.excluded = mesh.count(kExcluded);
  s.inverted = field.inverted;
  s.unused_points = mesh.unused_points;
  s.median_edge_m = mesh.median_edge_m;
  s.quality_min = o.tessellation.quality_min;
  s.edge_factor = o.tessellation.edge_factor;
  s.all = expansion(mesh, field, std::vector<std::uint8_t>(mesh.size(), 1));
  const auto zone = region_members(mesh, o.zone);
  s.zone = o.zone.describe();
  s.in_zone = expansion(mesh, field, zone);
  s.dilation_threshold = o.dilation_threshold;
  const auto dilated = dilated_zone(mesh, field, o.dilation_threshold, o.zone);
  s.dilated = expansion(mesh, field, dilated);
  if (!output_dir.empty()) {
    std::filesystem::create_directories(output_dir);
    s.vtu_path = (std::filesystem::path(output_dir) / "delaunay_strain.vtu").string();
    write_strain_vtu(s.vtu_path, mesh, field, current, zone, dilated);
  }
  return s;
}

nlohmann::json to_json(const Expansion& e) {
  return {{"tets", e.tets},
          {"excluded_tets", e.excluded},
          {"excluded_volume_fraction", e.excluded_volume_fraction},
          {"reference_volume_m3", e.reference_volume_m3},
          {"current_volume_m3", e.current_volume_m3},
          {"mean_dv_over_v", e.mean_dv_over_v},
          {"mean_eps_v", e.mean_eps_v},
          {"expansion_coefficient", e.expansion_coefficient},
          {"expansion_coefficient_all_tets", e.expansion_coefficient_all}};
}

nlohmann::json to_json(const StrainSummary& s) {
  return {{"bodies", s.bodies},
          {"tets", s.tets},
          {"slivers", s.slivers},
          {"oversized", s.oversized},
          {"excluded", s.excluded},
          {"inverted", s.inverted},
          {"unused_points", s.unused_points},
          {"median_edge_m", s.median_edge_m},
          {"quality_min", s.quality_min},
          {"edge_factor", s.edge_factor},
          {"all", to_json(s.all)},
          {"zone", s.zone},
          {"in_zone", to_json(s.in_zone)},
          {"expansion_coefficient", s.in_zone.expansion_coefficient},
          {"dilation_threshold", s.dilation_threshold},
          {"dilated_zone", to_json(s.dilated)},
          {"vtu", s.vtu_path}};
}

}  // namespace voidspan::dem::strain
