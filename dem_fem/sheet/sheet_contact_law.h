// The particle-sheet contact law of one slot for one step (fem-dem §2.4, §2.5):
//   F_n = k_ni U_n n (no tension: the caller only calls it for U_n > 0),
//   F_t <- rotate(F_t,old) - k_ti dU_t,  dU_t = v_t dt,
//   |F_t| <= tan(delta) F_n with the delta of the face in contact.
//
// Energy bookkeeping (for the ledger of fem-dem §4.12). With F_rot the rotated spring and
// F_trial = F_rot - k_t dU_t, the work of the tangential force on the relative motion,
// -F_t.dU_t, splits exactly (to round-off) into
//   [|F_t|^2 - |F_rot|^2] / (2 k_t)          change of the spring energy,
// + heat    = |F_t| (|F_trial| - |F_t|) / k_t  the work of the capped force over the
//                                               slip increment (|F_trial| - |F_t|)/k_t
//                                               (zero while sticking),
// + centring = |F_t - F_rot|^2 / (2 k_t)       the second-order term of an incremental
//                                               spring, k_t/2 |dU_t|^2 while sticking,
//                                               which the integrators' time-centring of
//                                               the contact force cancels (as the
//                                               engine's Cundall-Strack kernel books it,
//                                               contacts/cundall_strack.h).
// The rotation keeps |F_t| (no energy change); a spring whose projection on the new
// tangent plane vanishes is lost and its energy booked as heat.
#pragma once

#include <cmath>

#include "dem_fem/sheet/sheet_contact_vec.h"

namespace voidspan::dem {

struct SheetLawInput {
  scv::V3 n;      ///< unit normal, sheet -> particle
  double un;      ///< overlap U_n > 0 [m]
  scv::V3 v_rel;  ///< particle contact-point velocity minus sheet-point velocity, v^{n-1/2} [m/s]
  double kn, kt;  ///< [N/m]
  double mu;      ///< tan(delta) of the face in contact
  double dt;      ///< [s]
};

struct SheetLawResult {
  scv::V3 f;        ///< total force on the particle [N]
  scv::V3 ft;       ///< its tangential part = the new spring [N]
  bool sliding;
  double heat;      ///< Coulomb slip work + spring energy lost in the rotation [J]
  double centring;  ///< |F_t - F_rot|^2 / (2 k_t) [J]
};

/// A projected spring shorter than 1e-6 of its length points in a direction set by
/// round-off (the tangent plane turned by ~90 degrees): drop it rather than rescale noise.
inline constexpr double kSpringProjectionFloor2 = 1e-12;

/// One step of the law for a slot whose previous spring is ft_old (zero for a new slot),
/// stored with stiffness kt_old.
inline SheetLawResult sheet_contact_law(const SheetLawInput& in, scv::V3 ft_old, double kt_old) {
  using namespace scv;
  SheetLawResult r{};
  // §2.5 rotation by projection on the new tangent plane + magnitude preservation (robust
  // for the large jumps of a feature change, unlike a small-rotation formula).
  const double o2 = norm2(ft_old);
  V3 f_rot = ft_old - dot(ft_old, in.n) * in.n;
  const double p2 = norm2(f_rot);
  if (p2 > kSpringProjectionFloor2 * o2) {
    f_rot = std::sqrt(o2 / p2) * f_rot;
  } else {
    r.heat += 0.5 * o2 / kt_old;
    f_rot = V3{};
  }
  const V3 vt = in.v_rel - dot(in.v_rel, in.n) * in.n;
  const V3 f_trial = f_rot - (in.kt * in.dt) * vt;
  const double cap = in.mu * in.kn * in.un;
  const double t2 = norm2(f_trial);
  r.sliding = t2 > cap * cap;
  if (r.sliding) {
    const double mag = std::sqrt(t2);
    r.ft = (cap / mag) * f_trial;
    r.heat += cap * (mag - cap) / in.kt;
  } else {
    r.ft = f_trial;
  }
  r.centring = 0.5 * norm2(r.ft - f_rot) / in.kt;
  r.f = (in.kn * in.un) * in.n + r.ft;
  return r;
}

}  // namespace voidspan::dem
