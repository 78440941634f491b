// The end-of-run strain report that `voidspan compare` and the staged scenes call:
// tessellate the reference body centres, strain them to the current ones, write
// delaunay_strain.vtu and return the numbers of docs/strain.md as a plain struct.
//
//   auto ref = strain::body_centres(sim_at_reference, fill_material);   // keep it
//   ...
//   auto m = strain::match(ref, strain::body_centres(sim, fill_material));
//   strain::StrainReportOptions o;
//   o.zone = cavity_column;  // vertical_cylinder over the cavity, z from the sheet up
//   StrainSummary s = strain::delaunay_strain_report(m.reference, m.current, o, out_dir);
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "dem_fem/strain/strain_field.h"

namespace voidspan::dem::strain {

struct StrainReportOptions {
  TessellationOptions tessellation;
  /// The collapsed zone (headline numbers): tetrahedra whose reference centroid lies in
  /// it. Default: every tetrahedron; the caller gives the column over the cavity.
  Region zone;
  /// The dilated zone: connected tetrahedra with dV/V above this that reach into `zone`.
  double dilation_threshold = 0.02;
};

struct StrainSummary {
  std::size_t bodies = 0, tets = 0;
  std::size_t slivers = 0, oversized = 0, excluded = 0, inverted = 0, unused_points = 0;
  double median_edge_m = 0.0;
  double quality_min = 0.0, edge_factor = 0.0;
  Expansion all;       ///< every tetrahedron
  std::string zone;    ///< Region::describe() of the collapsed zone
  Expansion in_zone;   ///< headline: mean dV/V and C_e of the collapsed zone
  double dilation_threshold = 0.0;
  Expansion dilated;   ///< the dilated zone (threshold definition)
  std::string vtu_path;  ///< written file, "" when no directory was given
};

/// Writes `<output_dir>/delaunay_strain.vtu` unless output_dir is empty.
/// TessellationError for degenerate reference points, std::invalid_argument when the
/// two arrays differ in size, std::runtime_error when the file cannot be written.
StrainSummary delaunay_strain_report(std::span<const Vec3d> reference, std::span<const Vec3d> current,
                                     const StrainReportOptions& options, const std::string& output_dir = "");

nlohmann::json to_json(const Expansion& e);
nlohmann::json to_json(const StrainSummary& s);

}  // namespace voidspan::dem::strain
