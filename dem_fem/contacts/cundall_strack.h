// The Cundall-Strack contact law (fem-dem §3.1), shared by sphere-sphere and
// wall-sphere contacts. Composed at compile time: Viscous adds the dashpots, Zeta the
// sqrt(m_eff k) term, Ledger the dissipation bookkeeping; the scene picks one
// instantiation once (no per-contact branch on a mode, no virtual call).
#pragma once

#include <cmath>

#include "dem_fem/contacts/material_table.h"

namespace voidspan::dem {

struct ContactDissipation {
  double friction = 0.0;  // Coulomb slip [J]
  double viscous = 0.0;   // dashpots [J]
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

  const double xin = xix * k.nx + xiy * k.ny + xiz * k.nz;
  if (xin != 0.0) {
    const double old2 = xix * xix + xiy * xiy + xiz * xiz;
    xix -= xin * k.nx;
    xiy -= xin * k.ny;
    xiz -= xin * k.nz;
    const double new2 = xix * xix + xiy * xiy + xiz * xiz;
    const double s = new2 > 0.0 ? std::sqrt(old2 / new2) : 0.0;
    xix *= s;
    xiy *= s;
    xiz *= s;
  }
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
  bool sliding = false;
  if (ft2 > cap * cap) {
    sliding = true;
    const double s = cap / std::sqrt(ft2);
    ftx *= s;
    fty *= s;
    ftz *= s;
    if (pp.kt > 0.0) {
      const double inv_kt = 1.0 / pp.kt;
      xix = -(ftx + ct * vtx) * inv_kt;
      xiy = -(fty + ct * vty) * inv_kt;
      xiz = -(ftz + ct * vtz) * inv_kt;
    } else {
      xix = xiy = xiz = 0.0;
    }
    if constexpr (Ledger) {
      // While slipping, all tangential work not stored in the spring is heat:
      // -F_t.v_t dt - (E_spring,new - E_spring,rotated) (the dashpot's share included).
      diss.friction += -(ftx * vtx + fty * vty + ftz * vtz) * dt -
                       0.5 * pp.kt * ((xix * xix + xiy * xiy + xiz * xiz) - rot2);
    }
  }
  if constexpr (Ledger && Viscous) {
    diss.viscous += (cn * vn * vn + (sliding ? 0.0 : ct * (vtx * vtx + vty * vty + vtz * vtz))) * dt;
  }
  return {fn * k.nx + ftx, fn * k.ny + fty, fn * k.nz + ftz, ftx, fty, ftz, sliding};
}

/// Elastic energy stored in a contact: normal spring + tangential spring.
inline double contact_elastic_energy(const PairParams& pp, double delta, double xix, double xiy, double xiz) {
  return 0.5 * pp.kn * delta * delta + 0.5 * pp.kt * (xix * xix + xiy * xiy + xiz * xiz);
}

}  // namespace voidspan::dem
