// The §4.2 strip case (fem-dem): closed form and a damped explicit run, shared by the
// validation test and bench/bench_sheet_convergence.cpp.
#pragma once

#include <algorithm>
#include <cmath>

#include "sheet_test_helpers.h"  // relative: bench/ includes this file too

namespace voidspan::dem::test {

inline constexpr double kStripSpan = 2.0;       // b [m]
inline constexpr double kStripPressure = 20e3;  // p [Pa]
inline constexpr double kStripStiffness = 1e6;  // J [N/m]
inline constexpr double kStripArealMass = 0.5;  // rho_s [kg/m^2] (only sets the time scale)
inline constexpr double kStripDamping = 0.7;    // Cundall alpha of the relaxation
// dt = safety x the damped limit dt_crit / sqrt(1 + alpha) (sheet_time_step.h).
inline constexpr double kStripSafety = 0.9;

struct StripSolution {
  double radius_m, tension_N_per_m, strain, sag_m;
};

/// T = p R = J ((R/a) asin(a/R) - 1), solved for R by bisection on [a, 1e6 a].
inline StripSolution strip_closed_form(double b, double p, double J) {
  const double a = b / 2;
  const auto f = [&](double R) { return J * (R / a * std::asin(a / R) - 1) - p * R; };
  double lo = a, hi = 1e6 * a;  // f(lo) > 0 > f(hi) when a solution exists (p a < J (pi/2 - 1))
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? lo : hi) = mid;
  }
  const double R = 0.5 * (lo + hi);
  return {R, p * R, p * R / J, R * (1 - std::cos(std::asin(a / R)))};
}

struct StripRun {
  RelaxResult relax;
  double sag_m = 0, tension_N_per_m = 0, strain = 0;
  double tension_spread = 0;  ///< (max - min) / mean of the element tensions
};

/// Strip of `cells` elements across the span (one cell wide), one fibre family along it
/// (plane strain along x: J_eff = J), y fixed everywhere, both ends anchored; pressure
/// pushes along -z. Relaxed to `residual`.
inline StripRun run_strip(int cells, double residual, std::int64_t max_steps = 2'000'000) {
  SheetDef d = sheet_def({group(1, kStripStiffness)}, kStripArealMass);
  d.loads.follower_pressure_Pa = -kStripPressure;  // normal +z: the strip sags along -z
  TestSheet t = make_sheet(rectangle(kStripSpan, kStripSpan / cells, cells, 1), d);
  apply_sheet_support(t.store, 0, support(NodeSelectorDef::Kind::all, {false, true, false}));
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmin));
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmax));
  const double dt =
      kStripSafety * damped_time_step_factor(kStripDamping) * sheet_critical_time_step(t.store).critical_s;
  StripRun r;
  r.relax = relax(t, dt, kStripDamping, residual, max_steps);
  const SheetStore& s = t.store;
  // Mid-span nodes: reference x = b/2 (cells is even).
  double zsum = 0;
  int nz = 0;
  for (std::size_t i = 0; i < s.node_count(); ++i)
    if (std::fabs(s.x_ref[i] - kStripSpan / 2) < 1e-9) zsum += s.z[i], ++nz;
  r.sag_m = -zsum / nz;
  double tmin = INFINITY, tmax = -INFINITY, tsum = 0, lsum = 0;
  for (std::size_t e = 0; e < s.element_count(); ++e) {
    tmin = std::min(tmin, s.tension[e]);
    tmax = std::max(tmax, s.tension[e]);
    tsum += s.tension[e];
    lsum += s.stretch[e];
  }
  const double n = static_cast<double>(s.element_count());
  r.tension_N_per_m = tsum / n;
  r.strain = lsum / n - 1;
  r.tension_spread = (tmax - tmin) / r.tension_N_per_m;
  return r;
}

}  // namespace voidspan::dem::test
