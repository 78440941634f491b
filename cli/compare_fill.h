// The compare fill at its porosity (docs/compare.md "The fill's porosity"): the
// measure, in a control volume that leaves out the layers along the walls, the sheet
// and the free surface, and the search of the deposition friction that reaches
// fill.porosity, on a column of the same fill before the scene runs.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "compare_config.h"
#include "dem_fem/diagnostics/box_cut_volume.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::cli {

/// The fill's porosity in its control volume: x and y inset by inset_D D_max from the
/// walls, z from the sheet's upper face + inset_D D_max to the free surface - inset_D
/// D_max, the surface being the mean over profile_bin_m bins of the highest cluster
/// centre + D_mean/4; the solid is each body's exact union volume inside the box.
struct FillPorosity {
  double porosity = 0;  ///< NaN when the control volume is empty
  dem::AxisBox box;
  double surface_m = 0;
};
/// `length_m`: the box's length (the scene's, or the search column's).
FillPorosity measure_fill_porosity(const dem::Simulation& sim, const CompareCase& c, double length_m);
/// The surface estimate above from the fill bodies' centres (id -> position).
double fill_surface_m(const std::map<std::int64_t, dem::Vec3d>& bodies, const CompareCase& c, double length_m);
/// One line that says what fill_porosity is (the JSON's and report's definition).
std::string fill_porosity_definition(const CompareCase& c);

struct FillTrial {
  double friction = 0, porosity = 0;
  std::int64_t steps = 0;
  double wall_s = 0;
};

/// The search of numerical.deposition.friction_coefficient "auto".
struct FillSearch {
  bool ran = false;
  double friction = 0;   ///< what the scene's deposition uses
  bool met = false;      ///< a trial within the tolerance
  std::vector<FillTrial> trials;
  double column_length_m = 0;  ///< column_length_m moved to a cell boundary of the subsoil lattice
  bool column_sheet = false;   ///< the column kept the sheet (column_needs_sheet)
  double bed_gap_m = 0;        ///< bed_gap_m: what "auto" compared the fill's smallest member with
  long long column_clusters = 0;
  double wall_s = 0;
};

/// The widest gap of the subsoil bed a sphere can pass through (m): the hole of a square
/// lattice cell, √2 s - d, or the one between two neighbours and a side wall.
double bed_gap_m(const CompareConfig& cfg);
/// Whether the search column keeps the sheet: numerical.fill_porosity.column_sheet, and
/// with "auto" when the fill's smallest member (diameter_min_m) could pass the bed's
/// gaps (bed_gap_m). Without the sheet the column is cheaper and its fill rests on the
/// bed as the scene's rests on the sheet lying on it; a finer fill would fall through.
bool column_needs_sheet(const CompareConfig& cfg);

/// Deposits a column of the fill (column_length_m of the box, moved to the nearest cell
/// boundary of the subsoil lattice: the same width, subsoil bed and its springs, cloud,
/// walls, damping, stages and dt; the sheet cut to the column when column_needs_sheet) at
/// growth friction mu_g and measures it as the scene's fill: mu_g = mu (the loosest),
/// mu/10, mu_g = 0 (the densest) only when the target lies below n(mu/10), then regula
/// falsi (Illinois) in the bracket, up to max_trials columns, until one is within half
/// the tolerance. InputError at /fill/porosity when the target lies outside
/// [n(0), n(mu)] by more than that; none within it after max_trials: the trial closest
/// to the target is used (the caller warns). `dt_s`: the scene's step.
FillSearch search_deposition_friction(const CompareConfig& cfg, const std::string& base_dir, double dt_s);

/// The deposition friction a prepared embankment was deposited at: its run's scene.json
/// beside the simulation/ folder of `prepared_from` (NaN when it cannot be read).
double prepared_deposition_friction(const std::string& prepared_from);

/// The scene's deposition stage (scene_doc and def) set to `friction`.
void set_deposition_friction(CompareConfig& cfg, dem::SceneDef& def, double friction);

/// The warning when the scene's fill is off the target by more than the tolerance
/// (issue 13 §5), with the value, how it was prepared and the fix; "" otherwise.
std::string fill_porosity_warning(const CompareCase& c, double porosity, const FillSearch& search);

}  // namespace voidspan::cli
