// Force stage of the sheets (fem-dem §1.2-1.4, §1.7): internal fibre forces
//   b_k = sum_i c_ik x_i,  lambda_k = |b_k|,  a_k = b_k / lambda_k,
//   f_int,i = A0 sum_k T_k(lambda_k) c_ik a_k,
// tension-only law T = J (lambda - 1) for lambda > 1, J_c (lambda - 1) otherwise, fibre
// breaks, and the sheet loads (dead load, gravity with the physical mass, follower
// pressure). Deterministic for any thread count (sheet_gather.h); no allocation.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "dem_fem/sheet/sheet_gather.h"
#include "dem_fem/sheet/sheet_store.h"

namespace voidspan::dem {

struct SheetForceStep {
  std::int64_t step = 0;  ///< for the break log
  double time_s = 0.0;    ///< for the break log
  SheetVec3 gravity_m_per_s2{0.0, 0.0, 0.0};
  /// The step, for the energy a break releases: that of x^{n-1/2} = x^n - (dt/2) v^{n-1/2},
  /// where the ledger's time-centred work of f_int has reached (booking A0 W(lambda^n)
  /// instead left an O(dt) residual per break). 0: the energy at x^n.
  double dt_s = 0.0;
};

/// Overwrites f_int, stretch and tension; adds the loads to f (which holds the contact
/// forces of the step, or zeros). A family whose strain exceeds its strain at break, or
/// whose tension exceeds its strength, breaks at this evaluation and carries nothing from
/// then on; each break is appended to store.breaks (in element, family order) and its
/// released elastic energy (see SheetForceStep::dt_s) booked in store.ledger.broken_J.
/// Returns the number of new breaks.
std::size_t compute_sheet_forces(SheetStore& store, SheetGather& gather, const SheetForceStep& step);

/// Fibre tension per unit reference width T(lambda) and energy density W(lambda) with
/// W' = T, W(1) = 0, for one family (unbroken).
inline double fibre_tension(const FibreFamily& f, double lambda) {
  const double e = lambda - 1.0;
  return (e > 0.0 ? f.stiffness_N_per_m : f.compression_stiffness_N_per_m) * e;
}
inline double fibre_energy_density(const FibreFamily& f, double lambda) {
  const double e = lambda - 1.0;
  return 0.5 * (e > 0.0 ? f.stiffness_N_per_m : f.compression_stiffness_N_per_m) * e * e;
}

/// Elastic energy sum_e A0_e sum_k W_k(lambda_k) of the unbroken families at the last
/// force evaluation [J] (deterministic sum).
double sheet_elastic_energy(const SheetStore& store, SheetGather& gather);

/// Reference direction a0_k of family k of element e (= sum_i c_ik X_i, X the reference
/// positions: the reference deformation gradient is the identity).
SheetVec3 reference_fibre_direction(const SheetStore& store, std::size_t e, int k);

/// Membrane force of element e at the last force evaluation, N = sum_k T_k a0_k (x) a0_k
/// [N/m per unit reference width] in global axes, row-major 3x3 (output, post-processing).
std::array<double, 9> element_membrane_force(const SheetStore& store, std::size_t e);

}  // namespace voidspan::dem
