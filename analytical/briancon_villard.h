// The coupled Briançon-Villard method (analytical-methods.md §6.3): parabolic
// membrane over the cavity, capstan drop at each edge, two anchorages that stretch
// and slide, closed by the compatibility S0(f) = L + U_left + U_right.
#pragma once

#include <string>

#include "analytical/anchorage.h"
#include "analytical/membrane_parabola.h"

namespace voidspan::analytical {

struct BVInput {
  double span_m = 2.0;             ///< L
  double load_Pa = 0.0;            ///< q over the cavity
  double stiffness_N_per_m = 1.1e6;  ///< J
  double edge_friction = 0.0;      ///< mu_e of the capstan drop exp(-mu_e theta)
  AnchorageParams left, right;     ///< J is taken from stiffness_N_per_m
  CavityStrain cavity_strain = CavityStrain::local;
  int quadrature_points = 64;
};

struct BVResult {
  Status status = Status::ok;
  std::string reason;
  double sag_m = 0.0;               ///< f
  ParabolaResult membrane;
  double T_A = 0.0;                 ///< anchorage-side edge tension
  AnchorageResult left, right;
  double sliding_left_m = 0.0, sliding_right_m = 0.0;  ///< rigid slip (sliding regime)
  double residual_m = 0.0;          ///< g(f) = S0 - L - U_l - U_r at the solution
  double sag_at_capacity_m = 0.0;   ///< f where T_A = min finite capacity (0 if none)
  double min_edge_tension = 0.0;    ///< (qL/2) exp(-mu_e pi/2), the f -> inf limit of T_A
  int iterations = 0;               ///< Brent iterations of the compatibility root
  bool converged = false;
};

/// T_A(f) = T_edge(f) exp(-mu_e theta(f)) (§6.3 items 2-3) without the quadrature.
double bv_anchor_tension(double span_m, double load_Pa, double mu_e, double sag_m);

/// Solves the coupled problem; a physical failure is a status (anchorage_failure, or
/// no_solution when the compatibility root cannot be bracketed), never an exception.
BVResult solve_briancon_villard(const BVInput& in);

}  // namespace voidspan::analytical
