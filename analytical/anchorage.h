// Briançon-Villard anchorage (analytical-methods.md §6.3 items 4-6): a sheet of
// stiffness J pulled at the cavity edge with T_A, held by two-face friction that
// mobilises linearly up to U0: tau(u) = tau_max min(u/U0, 1), J u'' = tau(u),
// T = -J u', X the Lagrangian distance from the edge.
#pragma once

#include <optional>

#include "analytical/design.h"

namespace voidspan::analytical {

struct AnchorageParams {
  double stiffness_N_per_m = 1.1e6;     ///< J
  double tau_max_Pa = 0.0;              ///< q0 (tan delta_u + tan delta_l), both faces
  double mobilisation_m = 0.005;        ///< U0
  std::optional<double> length_m;       ///< LG; empty = infinite
};

struct AnchorageResult {
  Regime regime = Regime::none;
  double T_A = 0.0;          ///< tension applied at the edge (capped at capacity when sliding)
  double k = 0.0;            ///< tau_max / U0
  double lambda = 0.0;       ///< sqrt(k / J)
  double T_p = 0.0;          ///< J lambda U0 = sqrt(J tau_max U0)
  double capacity = 0.0;     ///< tau_max LG (inf for infinite)
  double U = 0.0;            ///< edge displacement towards the cavity (no rigid slip)
  double plastic_length = 0.0;  ///< s_p, fully mobilised length from the edge
  double elastic_length = 0.0;  ///< L_e = LG - s_p (finite), inf for infinite
  double u_end = 0.0;        ///< free-end displacement (0 for infinite)
  double decay_length = 0.0; ///< X beyond which T < 1 % of T_A
  double safety = 0.0;       ///< capacity / T_A
  int iterations = 0;        ///< Brent iterations for L_e
};

struct AnchoragePoint {
  double T = 0.0;  ///< tension
  double u = 0.0;  ///< displacement towards the cavity
};

/// Closed-form response to the edge tension T_A >= 0. Above the capacity of a finite
/// sheet the regime is `sliding` and the state is that at capacity (T_A = T_cap); the
/// rigid slip itself is set by the compatibility of the coupled method.
AnchorageResult anchorage_response(const AnchorageParams& a, double T_A);

/// Tension and displacement at X (0 <= X <= LG) of a solved anchorage.
AnchoragePoint anchorage_state_at(const AnchorageParams& a, const AnchorageResult& r, double X);

}  // namespace voidspan::analytical
