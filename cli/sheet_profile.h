// Results along the sheet of a FEM-DEM run, averaged across the width (docs/compare.md
// "Numerical quantities"): sag, horizontal displacement, strain and tension per element
// column, the normal and shear stresses on each face from the particle-sheet contact
// forces, and the surface settlement from the top particles.
//
// Works on the engine's copied-out outputs (dem::SheetOutput, dem::ContactRecord), so
// it can be tested on a hand-made state.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "dem_fem/scene/simulation.h"

namespace voidspan::cli {

struct SheetProfileSpec {
  double sheet_left_m = 0;   ///< x of the sheet's left end (reference)
  double width_m = 0;        ///< the sheet's width (reference), for the stresses' area
  double bin_m = 0.1;        ///< window of the stresses, centred on each row
  /// Orientation of every family slot (deg from x), for the tension along x:
  /// T = sum_k T_k cos^2(theta_k) (fibre tensions per unit reference width).
  std::vector<double> family_orientations_deg;
};

/// One row per element column (between two node columns), x from the sheet's left end
/// at the column's middle; displacements are since `reference` (see extract).
struct SheetProfile {
  std::vector<double> x_m;
  std::vector<double> sag_m;                      ///< -u_z, mean of the two node columns
  std::vector<double> horizontal_displacement_m;  ///< u_x, same
  std::vector<double> strain;                     ///< |F e_x| - 1 per element, mean over the column
  std::vector<double> tension_N_per_m;            ///< mean over the column's elements
  std::vector<double> normal_upper_Pa, shear_upper_Pa, normal_lower_Pa, shear_lower_Pa;
  /// The node columns themselves (x from the left end, sag, u_x): the maximum sag is
  /// taken here, not on the averaged rows.
  std::vector<double> node_x_m, node_sag_m, node_ux_m;
  std::size_t upper_contacts = 0, lower_contacts = 0;

  /// Linear interpolation of a row quantity at x (from the sheet's left end), clamped.
  double at(const std::vector<double>& v, double x) const;
};

/// Node displacements since a reference (e.g. the start of the collapse stage): pass the
/// SheetOutput::displacement copied then, or empty for "since the sheet was built".
/// Normal stresses are compressive positive; shear stresses are the x component of the
/// contact force on the sheet along its current tangent (positive towards +x), per face.
SheetProfile extract_sheet_profile(const dem::SheetOutput& sheet, const std::vector<dem::ContactRecord>& contacts,
                                   const SheetProfileSpec& spec, const std::vector<dem::Vec3d>& reference = {});

/// Positions of the rigid bodies by id (clusters; free spheres by sphere id): the
/// reference of the surface settlement.
std::map<std::int64_t, dem::Vec3d> body_positions(const dem::Simulation& sim, std::int32_t material);

/// Mean settlement (-dz) of the top particles whose reference x lies within +-half_bin of
/// x_centre: those within `layer` below the highest reference centre in that window.
/// NaN when the window holds no particle.
double surface_settlement(const std::map<std::int64_t, dem::Vec3d>& reference,
                          const std::map<std::int64_t, dem::Vec3d>& now, double x_centre, double half_bin,
                          double layer);

}  // namespace voidspan::cli
