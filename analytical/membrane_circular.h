// Circular-arc membrane of Giroud et al. (1990) under a uniform normal pressure
// (analytical-methods.md §2.2). b is the void width (strip) or diameter (circular).
#pragma once

#include "analytical/roots.h"

namespace voidspan::analytical {

/// Omega(y/b) = (2y/b + b/(2y)) / 4, y/b in (0, 0.5] (0.5 = semicircle).
double giroud_omega(double y_over_b);

/// Fixed-end strain of the arc: eps = 2 Omega asin(1/(2 Omega)) - 1 (Omega >= 0.5),
/// with a series for large Omega where the subtraction would cancel.
double giroud_strain_from_omega(double omega);

/// eps(y/b) = giroud_strain_from_omega(giroud_omega(y/b)).
double giroud_strain(double y_over_b);

/// Inverse eps -> y/b in (0, 0.5] by Brent; eps in (0, pi/2 - 1]. Not converged when
/// eps is outside that range.
RootResult giroud_y_over_b_from_strain(double strain);

}  // namespace voidspan::analytical
