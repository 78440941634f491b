// The §4.3 Hencky membrane (fem-dem): Föppl-Hencky solution by shooting and a damped
// explicit run on a ring-structured disc mesh, shared by the validation test and
// bench/bench_sheet_convergence.cpp.
#pragma once

#include <cmath>
#include <numbers>

#include "sheet_test_helpers.h"  // relative: bench/ includes this file too

namespace voidspan::dem::test {

inline constexpr double kHenckyRadius = 0.5;      // a [m]
inline constexpr double kHenckyLoad = 200.0;      // q [Pa], dead load per reference area
inline constexpr double kHenckyStiffness = 25e3;  // plane-strain J of 8 families: J_f = 8.333 kN/m
inline constexpr int kHenckyFamilies = 8;
inline constexpr double kHenckyArealMass = 0.5;  // only sets the time scale
inline constexpr double kHenckyDamping = 0.7;
inline constexpr double kHenckySafety = 0.9;  // x the damped limit

struct HenckySolution {
  double w0_m, nr_centre_N_per_m, nr_edge_N_per_m;
};

/// Föppl-Hencky membrane (fem-dem §4.3): r N'' + 3 N' + Y q^2 r / (8 N^2) = 0, N'(0) = 0,
/// a N'(a) + (1 - nu) N(a) = 0, w' = -q r / (2 N). Shooting on N(0) (bisection), RK4 in r
/// from a series start N = S - Y q^2 r^2 / (64 S^2) near the centre.
inline HenckySolution hencky_solution(double a, double q, double Y, double nu, int steps = 4000) {
  struct State {
    double n, dn, w;  // N_r, N_r', integral of q r / (2 N) from 0
  };
  const auto rhs = [&](double r, const State& s) {
    return State{s.dn, (-3 * s.dn - Y * q * q * r / (8 * s.n * s.n)) / r, q * r / (2 * s.n)};
  };
  const auto shoot = [&](double S, State& out) {
    const double c = -Y * q * q / (64 * S * S), r0 = 1e-6 * a;
    State s{S + c * r0 * r0, 2 * c * r0, q * r0 * r0 / (4 * S)};
    const double h = (a - r0) / steps;
    double r = r0;
    for (int k = 0; k < steps; ++k) {
      const auto add = [](const State& x, const State& d, double f) {
        return State{x.n + f * d.n, x.dn + f * d.dn, x.w + f * d.w};
      };
      const State k1 = rhs(r, s), k2 = rhs(r + h / 2, add(s, k1, h / 2)), k3 = rhs(r + h / 2, add(s, k2, h / 2)),
                  k4 = rhs(r + h, add(s, k3, h));
      s = State{s.n + h / 6 * (k1.n + 2 * k2.n + 2 * k3.n + k4.n),
                s.dn + h / 6 * (k1.dn + 2 * k2.dn + 2 * k3.dn + k4.dn),
                s.w + h / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w)};
      r += h;
    }
    out = s;
    return a * s.dn + (1 - nu) * s.n;  // boundary residual: > 0 when S is too large
  };
  const double scale = std::cbrt(Y * q * q * a * a);
  double lo = 0.1 * scale, hi = 2.0 * scale;
  State end{};
  for (int it = 0; it < 60; ++it) {  // 2^-60 of the bracket: below round-off
    const double mid = 0.5 * (lo + hi);
    (shoot(mid, end) > 0 ? hi : lo) = mid;
  }
  const double S = 0.5 * (lo + hi);
  shoot(S, end);
  return {end.w, S, end.n};
}

struct HenckyRun {
  RelaxResult relax;
  HenckySolution fe;
  std::size_t elements = 0;
};

/// Clamped disc of `rings` rings (6 rings^2 triangles), 8 families, dead load -q e_z.
inline HenckyRun run_hencky(int rings, double residual, std::int64_t max_steps = 2'000'000) {
  DiscMeshDef md;
  md.radius_m = kHenckyRadius;
  md.rings = rings;
  SheetDef d = sheet_def({group(kHenckyFamilies, kHenckyStiffness)}, kHenckyArealMass);
  d.loads.dead_load_Pa = {0, 0, -kHenckyLoad};
  TestSheet t = make_sheet(disc_sheet_mesh(md), d);
  apply_sheet_support(t.store, 0, support(NodeSelectorDef::Kind::boundary));
  const double dt =
      kHenckySafety * damped_time_step_factor(kHenckyDamping) * sheet_critical_time_step(t.store).critical_s;
  HenckyRun r;
  r.elements = t.store.element_count();
  r.relax = relax(t, dt, kHenckyDamping, residual, max_steps);
  const SheetStore& s = t.store;
  r.fe.w0_m = -s.z[0];  // node 0 is the centre
  // N_r(0): the isotropic membrane force of the 6 triangles around the centre.
  double nc = 0;
  int count = 0;
  for (std::size_t e = 0; e < s.element_count(); ++e)
    if (s.n0[e] == 0 || s.n1[e] == 0 || s.n2[e] == 0) {
      const auto n = element_membrane_force(s, e);
      nc += 0.5 * (n[0] + n[4]);
      ++count;
    }
  r.fe.nr_centre_N_per_m = nc / count;
  // N_r(a): the horizontal radial reaction of the clamped ring per unit length of the
  // edge (Föppl's N_r is the in-plane component, w' = -q r / (2 N_r)).
  double h = 0, perimeter = 0;
  const std::size_t first = 1 + 3 * static_cast<std::size_t>(rings) * (rings - 1), count_edge = 6 * rings;
  for (std::size_t k = 0; k < count_edge; ++k) {
    const std::size_t i = first + k, j = first + (k + 1) % count_edge;
    const double rr = std::hypot(s.x_ref[i], s.y_ref[i]);
    h += (s.fint_x[i] * s.x_ref[i] + s.fint_y[i] * s.y_ref[i]) / rr;
    perimeter += std::hypot(s.x_ref[j] - s.x_ref[i], s.y_ref[j] - s.y_ref[i]);
  }
  r.fe.nr_edge_N_per_m = h / perimeter;
  return r;
}

}  // namespace voidspan::dem::test
