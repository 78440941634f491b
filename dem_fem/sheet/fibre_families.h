// Fibre families of a sheet and the mapping of a target sheet stiffness to per-family
// stiffness (physics.md decision 3, fem-dem §1.6).
//
// A sheet is a superposition of fibre families; a FibreGroupDef describes a set of
// families that share a law (the non-woven support: 8 orientations; the yarns: one).
// Orientations are periods of 180 deg (a fibre at 190 deg is the fibre at 10 deg), so
// inside a group two orientations equal modulo 180 deg are an input error: it is the
// classic mistake of spreading N "directions" over 360 deg, which counts N/2
// orientations twice (fem-dem §1.1, §3.11 item 10). Families of different groups may
// share an orientation (yarns along the 0 deg family of the non-woven).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace voidspan::dem {

/// What a group's stiffness_N_per_m means.
enum class StiffnessMeaning {
  /// Macroscopic wide-width (plane-strain) stiffness of the group along its first
  /// orientation: J_f = J / sum_k cos^4(theta_k - theta_0). For N >= 3 equally spaced
  /// orientations the sum is 3N/8 in every direction (isotropic, nu = 1/3), so
  /// J_f = J / (3N/8); one or two (0/90) orientations give J_f = J. Default.
  plane_strain,
  /// J is each family's own stiffness J_f (the "25 kN/m per orientation" reading).
  per_orientation,
};

struct FibreGroupDef {
  std::string name;  ///< for messages and output ("nonwoven", "yarns"); may be empty
  /// N equally spaced orientations theta_k = start_deg + k 180/N deg, k = 0..N-1
  /// (ignored when orientations_deg is given). >= 1.
  int count = 8;
  double start_deg = 0.0;
  /// Explicit orientations [deg] in the reference frame (measured from the sheet's
  /// fibre_axis towards reference_normal x fibre_axis), taken modulo 180; no two equal.
  std::vector<double> orientations_deg;
  double stiffness_N_per_m = 0.0;  ///< J > 0, meaning below
  StiffnessMeaning meaning = StiffnessMeaning::plane_strain;
  /// J_c = compression_ratio * J_f, the fibres' stiffness for lambda <= 1 (fem-dem §1.3,
  /// §5.7: "negligible" in the paper; 0 = tension only). 0 <= ratio <= 1.
  double compression_ratio = 0.0;
  /// A family breaks, permanently, when its tension per unit reference width exceeds
  /// this [N/m] (> 0) ...
  std::optional<double> strength_N_per_m;
  /// ... or its strain lambda - 1 exceeds this [-] (> 0). Absent: never.
  std::optional<double> strain_at_break;
};

/// One resolved fibre family: the law T(lambda) = J (lambda - 1) for lambda > 1,
/// J_c (lambda - 1) otherwise; breaks when T > strength or lambda - 1 > strain_at_break
/// (+infinity when the group gives none).
struct FibreFamily {
  double orientation_deg = 0.0;                ///< in [0, 180)
  double stiffness_N_per_m = 0.0;              ///< J_f
  double compression_stiffness_N_per_m = 0.0;  ///< J_c, 0 <= J_c <= J_f
  double strength_N_per_m = 0.0;               ///< +inf: none
  double strain_at_break = 0.0;                ///< +inf: none
  int group = 0;                               ///< index into the FibreGroupDef list
};

/// The families of the groups, in group order; validates every field (SheetError names
/// it as "<context>[g].<field>").
std::vector<FibreFamily> resolve_fibre_families(const std::vector<FibreGroupDef>& groups,
                                                const std::string& context = "fibres");

/// Small-strain plane-strain stiffness of the family set along direction phi [deg]:
/// sum_k J_k cos^4(theta_k - phi) [N/m] (fem-dem §1.6; 1125 kN/m along the yarns of the
/// paper's composite, 25 kN/m across).
double plane_strain_stiffness(const std::vector<FibreFamily>& families, double phi_deg);

}  // namespace voidspan::dem
