// The Cundall-Strack contact law (fem-dem §3.1), shared by sphere-sphere and
// wall-sphere contacts. Composed at compile time: Viscous adds the dashpots, Zeta the
// sqrt(m_eff k) term, Ledger the dissipation bookkeeping; the scene picks one
// instantiation once (no per-contact branch on a mode, no virtual call).
#pragma once

#include <algorithm>
#include <cmath>

#include "dem_fem/model/material_table.h"

namespace voidspan::dem {

struct ContactDissipation {
  double friction = 0.0;  // Coulomb slip [J]
  double viscous = 0.0;   // dashpots [J]
  double centring = 0.0;  // sticking-spring share of the time-centring (energy.h) [J]
};

/// Contact geometry and kinematics for one step: unit normal n from a to b, overlap
/// delta > 0, relative velocity of b w.r.t. a at the contact point, effective mass.
struct ContactKinematics {
  double nx, ny, nz, delta, vx, vy, vz, m_eff;
};

/// Force on b (a receives the opposite); ft* is the tangential part (for torques).
struct ContactForce {
  double fx, fy, fz, ftx, fty, ftz;
  bool sliding;
};

/// One step of the law. `xi` is the tangential spring displacement (history), updated
/// in place:
///  1. rotate xi into the new tangent plane, keeping its length (fem-dem §2.5,
///     pitfall §3.11.1: a merely projected spring would lose energy, an unrotated one
///     would create normal force);
///  2. xi += v_t dt (incremental spring);
///  3. F_n = k_n delta - c_n v_n (linear dashpot, not clamped: LAMMPS gran/hooke and the
///     closed-form restitution e = exp(-pi zeta / sqrt(1 - zeta^2)) both assume this);
///  4. F_t = -k_t xi - c_t v_t, capped at mu |F_n|; on slip xi is reset so that
///     k_t xi + c_t v_t matches the capped force (as LAMMPS hooke/history).
template <bool Viscous, bool Zeta, bool Ledger>
inline ContactForce cundall_strack(const PairParams& pp, const ContactKinematics& k, double dt,
                                   double& xix, double& xiy, double& xiz, ContactDissipation& diss) {
  const double vn = k.vx * k.nx + k.vy * k.ny + k.vz * k.nz;
  const double vtx = k.vx - vn * k.nx, vty = k.vy - vn * k.ny, vtz = k.vz - vn * k.nz;

  // Rotation by projection and rescaling to the old length: with t = (xi.n)^2/|xi|^2
  // the factor is 1/sqrt(1 - t) = 1 + t/2 + 3t^2/8 + O(t^3); t is the squared tilt of
  // the contact plane in one step (< 1e-6 even for fast rolling), so the series is exact
  // to round-off and keeps the division off the critical path (1/|xi|^2 depends only
  // on the stored history).
  const double old2 = xix * xix + xiy * xiy + xiz * xiz;
  const double inv_old2 = 1.0 / std::max(old2, 1e-300);  // old2 = 0 implies xin = 0, t = 0
  const double xin = xix * k.nx + xiy * k.ny + xiz * k.nz;
  const double t = xin * xin * inv_old2;
  const double scale = 1.0 + t * (0.5 + 0.375 * t);
  xix = (xix - xin * k.nx) * scale;
  xiy = (xiy - xin * k.ny) * scale;
  xiz = (xiz - xin * k.nz) * scale;
  [[maybe_unused]] const double rot2 = Ledger ? xix * xix + xiy * xiy + xiz * xiz : 0.0;
  xix += vtx * dt;
  xiy += vty * dt;
  xiz += vtz * dt;

  double cn = 0.0, ct = 0.0;
  if constexpr (Viscous) {
    cn = k.m_eff * pp.gamma_n;
    ct = k.m_eff * pp.gamma_t;
    if constexpr (Zeta) {
      cn += 2.0 * pp.zeta_n * std::sqrt(k.m_eff * pp.kn);
      ct += 2.0 * pp.zeta_t * std::sqrt(k.m_eff * pp.kt);
    }
  }
  const double fn = pp.kn * k.delta - cn * vn;
  double ftx = -pp.kt * xix - ct * vtx;
  double fty = -pp.kt * xiy - ct * vty;
  double ftz = -pp.kt * xiz - ct * vtz;
  const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
  const double cap = pp.mu * std::fabs(fn);
  // Branch-free slip (selects, no jumps) so the same law runs in the vectorised pair
  // loop; the unselected lane's cap/sqrt(0) is discarded.
  const bool sliding = ft2 > cap * cap;
  const double sc = sliding ? cap / std::sqrt(std::max(ft2, 1e-300)) : 1.0;
  ftx *= sc;
  fty *= sc;
  ftz *= sc;
  xix = sliding ? -(ftx + ct * vtx) * pp.inv_kt : xix;
  xiy = sliding ? -(fty + ct * vty) * pp.inv_kt : xiy;
  xiz = sliding ? -(ftz + ct * vtz) * pp.inv_kt : xiz;
  if constexpr (Ledger) {
    // While slipping, all tangential work not stored in the spring is heat:
    // -F_t.v_t dt - (E_spring,new - E_spring,rotated) (the dashpot's share included).
    const double slip_heat = -(ftx * vtx + fty * vty + ftz * vtz) * dt -
                             0.5 * pp.kt * ((xix * xix + xiy * xiy + xiz * xiz) - rot2);
    diss.friction += sliding ? slip_heat : 0.0;
    // Second-order ledger (diagnostics/energy.h): while sticking, -F_t.v_t dt =
    // dE_spring + c_t |v_t|^2 dt + k_t/2 |v_t dt|^2; the last term is not heat but is
    // cancelled by the time-centring of F_t that the integrators book.
    diss.centring += sliding ? 0.0 : 0.5 * pp.kt * (vtx * vtx + vty * vty + vtz * vtz) * dt * dt;
  }
  if constexpr (Ledger && Viscous) {
    diss.viscous += (cn * vn * vn + (sliding ? 0.0 : ct * (vtx * vtx + vty * vty + vtz * vtz))) * dt;
  }
  return {fn * k.nx + ftx, fn * k.ny + fty, fn * k.nz + ftz, ftx, fty, ftz, sliding};
}

// Second-order ledger, normal spring (derivation in diagnostics/energy.h): the
// integrators centre the whole contact force, -F.(v^{n+1/2} - v^{n-1/2}) dt/2, although
// the normal spring g = k_n delta n needs none. The kernels book the opposite of its
// share, k_n dt/2 sum_n (delta n)^n.(u^{n+1/2} - u^{n-1/2}) (u: velocity of b's centre
// relative to a's), summed by parts over the contact: each step books
// k_n dt/2 ((delta n)^{n-1}.u^{n-1/2} - (delta n)^n.u^{n-1/2}), the first term left out at
// onset; the last one, k_n dt/2 (delta n)^n.u^{n+1/2} ("lag"), is booked when the contact
// opens, or added when the ledger is read while it still touches. (delta n)^{n-1} is
// taken at x^{n-1} = x^n - dt u^{n-1/2}, so the sum is exact for spheres.

/// This step's share: (k_n dt/2)(previous - delta u_n), previous = 0 at onset.
inline double spring_centring_term(double kn, double dt, double previous, double delta, double un) {
  return 0.5 * kn * dt * (previous - delta * un);
}

/// (delta n).u one step back for a sphere pair, from the present distance r, sum of radii
/// rs, u_n = n.u and |u|^2: with d' = d - dt u, (rs/|d'| - 1) d'.u. (A series for
/// 1/|d'| instead of the square root and division counted more instructions in the
/// vectorised law and moved the settle example's residual by 0.6 %.)
inline double spring_pair_previous(double rs, double r, double un, double u2, double dt) {
  const double r_old = std::sqrt(r * r - 2.0 * r * un * dt + u2 * dt * dt);
  return (rs / r_old - 1.0) * (r * un - u2 * dt);
}

/// The same for a sphere-wall contact: delta one step back is delta + (u_n - V_n) dt.
inline double spring_wall_previous(double delta, double un, double vn_rel, double dt) {
  return (delta + vn_rel * dt) * un;
}

/// Elastic energy stored in a contact: normal spring + tangential spring.
inline double contact_elastic_energy(const PairParams& pp, double delta, double xix, double xiy, double xiz) {
  return 0.5 * pp.kn * delta * delta + 0.5 * pp.kt * (xix * xix + xiy * xiy + xiz * xiz);
}

}  // namespace voidspan::dem
