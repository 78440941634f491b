// JSON compare config ("kind": "compare") -> the design input and the staged scene of
// the same case (docs/compare.md).
//
// One config describes the case once (geometry, fill, sheet, interfaces, anchorage,
// subsoil); the `analytical` block adds the design options with the design config's
// own keys (method, arching, options, checks) and the `numerical` block the particle
// model and the stages. From it the reader derives two documents, a design config and a
// scene config, which it validates with their own readers (read_design_config,
// read_scene_config): what compare runs is exactly what `voidspan design` and
// `voidspan simulate` would run on the design_input.json and scene.json it writes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config_reader.h"

namespace voidspan::cli {

/// What the extraction and the report need to know about the case (SI units, the
/// scene's frame: x along the length from the box's left wall, y across, z up, the
/// sheet's mid-surface at z = 0).
struct CompareCase {
  std::string title;
  double length_m = 0, width_m = 0;     ///< the box
  bool circular = false;
  /// The model's cavity, used by both sides: a strip's edges on the subsoil lattice's
  /// cell boundaries (the given edges rounded to the nearest one, docs/compare.md "The
  /// subsoil and the cavity"); a circle as given.
  double cavity_width_m = 0;            ///< strip width or circle diameter
  double cavity_left_m = 0;             ///< x of the cavity's left edge
  double given_cavity_width_m = 0, given_cavity_left_m = 0;  ///< as in the config
  bool subsoil_per_segment = false;     ///< subsoil.layout "per_segment" (edges exact, not reusable)
  double subsoil_spacing_m = 0;         ///< of the uniform lattice along x (0 per segment)
  double cavity_centre_y_m = 0;         ///< circular cavity: y of its centre
  double fill_height_m = 0;             ///< H as designed
  double unit_weight_N_per_m3 = 0;      ///< gamma = (1 - n) rho_s g
  double porosity = 0;
  double grain_density_kg_per_m3 = 0;
  double sheet_left_m = 0, sheet_length_m = 0;
  bool left_end_fixed = false, right_end_fixed = false;
  double upper_friction_deg = 0, lower_friction_deg = 0;
  double mobilisation_displacement_m = 0;  ///< U0 of the analytical method
  double E_ti_N_per_m3 = 0, E_ni_N_per_m3 = 0;
  double expansion_coefficient = 0;        ///< C_e given to the analytical method
  double wall_friction_deg = 0;
  double subsoil_diameter_m = 0, subsoil_modulus_Pa = 0, subsoil_thickness_m = 0;
  double element_size_m = 0;
  double profile_bin_m = 0;                ///< bin length of the stresses and the settlement
  // Particle model (decision 1): as derived.
  long long cluster_count = 0;
  double diameter_min_m = 0, diameter_max_m = 0;
  bool scaled_particles = false;           ///< the count was given and D derived
  double k_n = 0, k_t = 0, mu = 0;
  std::string micro_provenance;            ///< where k_n, k_t, mu come from
  std::vector<double> fibre_orientations_deg;  ///< per family slot of the sheet, in order
  double design_stiffness_N_per_m = 0;     ///< J given to the analytical method
  double sheet_plane_strain_stiffness_N_per_m = 0;  ///< of all the fibre groups, along x
  std::vector<std::string> stage_names;    ///< in order; from collapse_stage on, the collapse
  std::vector<double> stage_damping;       ///< local alpha per stage
  double collapse_damping = 0;
  std::string collapse_stage;              ///< the first stage of the collapse (its start is the reference)
  /// numerical.collapse.support_lowering: the subsoil over the cavity is lowered at this
  /// speed by this depth (stage "lowering") before it is removed; 0 = removed at once.
  double lowering_speed_m_per_s = 0, lowering_depth_m = 0;
  /// numerical.prepared_from: the checkpoint of a prepared embankment (absolute path;
  /// empty = prepare here). The run then starts at the collapse stage.
  std::string prepared_from;
  double deposition_friction = 0;          ///< the fill's friction while it deposits
  /// numerical.deposition.friction_coefficient "auto": found on a column of the fill
  /// before the scene runs, to reach `porosity` (cli/compare_fill.h).
  bool deposition_friction_auto = false;
  // numerical.fill_porosity: the control volume (inset in largest member diameters from
  // the walls, the sheet and the free surface) and the search's tolerance and column.
  double fill_inset_D = 1, porosity_tolerance = 0.005, column_length_m = 0;
  int porosity_max_trials = 6;
  /// numerical.fill_porosity.column_sheet: whether the search column keeps the sheet (cut
  /// to its length) on the subsoil bed. "auto": only when the fill's smallest member
  /// could pass through the bed's gaps (cli/compare_fill.h column_needs_sheet).
  enum class ColumnSheet { when_needed, always, never };
  ColumnSheet column_sheet = ColumnSheet::when_needed;
  double sheet_thickness_m = 0;

  double cavity_right_m() const { return cavity_left_m + cavity_width_m; }
  double cavity_centre_m() const { return cavity_left_m + 0.5 * cavity_width_m; }
  double sheet_right_m() const { return sheet_left_m + sheet_length_m; }
};

struct CompareConfig {
  CompareCase c;
  Json design_doc;  ///< a "kind": "design" config (design_input.json)
  Json scene_doc;   ///< a "kind": "scene" config with stages (scene.json)
  int threads = 1;
  std::size_t fill_source = 0;  ///< index of the fill's cloud in scene_doc["sources"]
  Json resolved;    ///< the compare config with every default filled in
};

/// Reads the compare config and derives both documents. Throws InputError listing
/// every problem, each at its JSON pointer in the compare config (a problem found in a
/// derived document names the compare field it comes from where one exists).
/// `validate_scene`: also run the scene reader on the derived scene (off only for
/// tests of the derivation that need no scene engine).
CompareConfig read_compare_config(const Json& doc, const std::string& source, bool validate_scene = true);

Json resolve_compare_config_json(const Json& doc, const std::string& source);

/// Decision 1: the two-sphere cluster's union volume for nominal diameter D (centres
/// D/2 apart, radii D/2): 2.25 pi (D/2)^3 (physics.md decision 2).
double cluster_volume_m3(double diameter_m);
/// Mean union volume of clusters with D uniform in [d_min, d_max].
double mean_cluster_volume_m3(double d_min, double d_max);

}  // namespace voidspan::cli
