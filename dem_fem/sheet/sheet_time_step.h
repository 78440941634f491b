// Stable time step of the sheets' explicit integration, and the mass scaling that makes
// a sheet stable at a given step (fem-dem §1.5, §1.8; physics.md decision 6).
//
// Derivation (rigorous bound, no safety factor inside). Family k of element e adds
//   K_e,k = A0 c_k c_k^T (x) M_k,   M_k = J_t a(x)a + (T/lambda)(I - a(x)a)   (§1.5)
// to the tangent stiffness. For the bilinear law with 0 <= J_c <= J, every eigenvalue
// of M_k is at most mu_k = J_k in every state (J_t is J or J_c, T/lambda = J(1 - 1/lambda)
// < J, and negative in compression), so for nodal displacements u_i
//   u^T K u <= sum_e sum_k A0 mu_k |sum_i c_ik u_i|^2
//           <= sum_e sum_k A0 mu_k (sum_j |c_jk|) (sum_i |c_ik| |u_i|^2)     (Cauchy-Schwarz)
//           =  sum_i K_i |u_i|^2,   K_i = sum_{e ∋ i} sum_k A0 mu_k |c_ik| sum_j |c_jk|,
// i.e. K_i is the Gershgorin (absolute row-sum) bound of node i. With lumped masses,
// omega_max^2 <= max_i K_i / m_i, and the leapfrog is stable for dt < 2 / omega_max, so
//   dt_crit = 2 min_i sqrt(m_i / K_i)       (over nodes with a free DOF; fixed DOFs only
//                                             remove rows).
// It holds in any deformed state (no re-estimate needed as the sheet stretches; broken
// families are left out, which only lengthens it) and ignores the follower-pressure load
// stiffness (~ p h, negligible against J). It equals the exact limit of a uniform 1-D
// fibre chain (K_i = 4k: the sqrt(2) sqrt(m / k_diag) rule) and is below it elsewhere;
// tests/validation/sheet/time_step_guard_test.cpp measures the margin.
// Contact springs on the sheet add their own limit (fem-dem §1.8); not included here.
// Cundall local damping shrinks the limit: in the highest mode the force always opposes
// v^{n-1/2}, so damping scales it by (1 + alpha) and the mode sees (1 + alpha) K; a damped
// run needs dt <= dt_crit / sqrt(1 + alpha) (damped_time_step_factor). Measured limits of
// a 40-element fibre chain: alpha 0.3, 0.5, 0.7, 0.9 -> > 1.0, 0.94, 0.89, 0.83 dt_crit,
// against the factor's 0.88, 0.82, 0.77, 0.73 (conservative).
// Slack fibres: the bound is the linear one. A tension-only sheet whose fibres go slack
// and taut again (T has a kink at lambda = 1) has no smooth shadow energy under the
// leapfrog, and undamped runs gain energy spuriously well below dt_crit (1-D chain with
// random velocities: K + E doubles within ~1e4 steps at 0.5 dt_crit, drifts +70 % over
// 2e5 steps at 0.2, stays within 5 % at 0.1). Damping (alpha >= 0.3) removed it in the
// strip tests; see docs/sheet.md.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "dem_fem/sheet/sheet_store.h"

namespace voidspan::dem {

struct SheetTimeStep {
  double critical_s = 0.0;  ///< 2 min sqrt(m_i / K_i); +inf when nothing constrains it
  std::int32_t node = -1;   ///< the limiting node (store index), -1 if none
  std::int32_t sheet = -1;
  double stiffness_N_per_m = 0.0;  ///< its K_i
  double mass_kg = 0.0;            ///< its m_i
};

/// dt_crit multiplier of a run with Cundall local damping alpha: 1 / sqrt(1 + alpha).
inline double damped_time_step_factor(double alpha) { return 1.0 / std::sqrt(1.0 + alpha); }

/// K_i of every node [N/m] (resized to the node count).
void sheet_nodal_stiffness_bound(const SheetStore& store, std::vector<double>& k);

/// The critical step of one sheet, or of all sheets when sheet < 0.
SheetTimeStep sheet_critical_time_step(const SheetStore& store, int sheet = -1);

struct SheetMassScaling {
  double factor = 1.0;               ///< mass_scaling to set (>= 1: never lighter than physical)
  double critical_s_physical = 0.0;  ///< dt_crit of the sheet at mass_scaling 1
  double critical_s_scaled = 0.0;    ///< dt_crit with `factor`
};

/// The mass scaling s that makes the sheet stable at dt_target (dt_crit grows as sqrt(s)):
/// s = max(1, (dt_target / dt_crit(s = 1))^2). Apply it with set_mass_scaling and report it.
/// Pass dt_target / safety to keep a margin.
SheetMassScaling required_mass_scaling(const SheetStore& store, int sheet, double dt_target_s);

}  // namespace voidspan::dem
