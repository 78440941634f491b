// Giroud et al. (1990) circular-arc design, self-consistent with T = J eps
// (analytical-methods.md §2.2): strip T = p b Omega, circular void T = p r Omega(y/2r).
#pragma once

#include "analytical/design.h"

namespace voidspan::analytical {

struct GiroudInput {
  CavityShape shape = CavityShape::strip;
  double width_m = 2.0;          ///< b (strip) or D = 2r (circular)
  double pressure_Pa = 0.0;      ///< p on the sheet
  double stiffness_N_per_m = 1.1e6;  ///< J
};

struct GiroudResult {
  bool solved = false;   ///< false: even a semicircle cannot carry p (T > J (pi/2 - 1))
  double lever_m = 0.0;  ///< b (strip) or r (circular): T = p lever Omega
  double y_over_b = 0.0;
  double sag_m = 0.0;    ///< y
  double omega = 0.0;
  double strain = 0.0;
  double tension_N_per_m = 0.0;
  int iterations = 0;
};

GiroudResult giroud_design(const GiroudInput& in);

}  // namespace voidspan::analytical
