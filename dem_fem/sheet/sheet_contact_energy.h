// Energy terms and stable-step bounds of the particle-sheet contact (fem-dem §4.12,
// §1.8/§3.3).
//
// Normal spring in the second-order ledger (the engine's convention, diagnostics/
// energy.h, contacts/cundall_strack.h): the integrators centre the whole contact force,
// but the normal spring g = k_n U_n n needs no centring, so the contact books the
// opposite, k_n dt/2 sum_n (U_n n)^n.(u^{n+1/2} - u^{n-1/2}), u = v_sphere - v_Q (the
// sheet side receives -w_i g, so the nodes enter through v_Q with the same weights).
// Summed by parts it needs only what one step has: each step books
// dt/2 (P_old - P_new) with P = k_n U_n n.u evaluated with this step's velocities
// u^{n-1/2}, P_old from the slot's previous state (feature, weights, normal, overlap),
// P_new from the new one; P_old is left out at onset, and a lost slot books its P_old
// alone (its "lag"). While a slot lives the remaining lag, dt/2 P with v^{n+1/2}, is what
// sheet_contact_spring_lag adds when the ledger is read.
#pragma once

#include <cstdint>
#include <limits>
#include <span>

#include "dem_fem/sheet/sheet_contact_store.h"
#include "dem_fem/sheet/sheet_contact_views.h"
#include "dem_fem/sheet/sheet_topology.h"

namespace voidspan::dem {

/// P = k_n U_n n.(v_sphere - sum_i w_i v_i) of slot k, with the given node velocities.
/// (The spin term w x (x_c - c) is parallel to n x n = 0 and drops out.)
inline double sheet_slot_normal_spring_power(const SheetContactStore& s, std::size_t k, const SheetTopology& topo,
                                             const SheetNodesView& nodes, scv::V3 v_sphere) {
  std::uint32_t nd[3];
  const int nn = topo.feature_nodes(s.feature[k], nd);
  const double w[3] = {s.w0[k], s.w1[k], s.w2[k]};
  scv::V3 vq{};
  for (int i = 0; i < nn; ++i) vq = vq + w[i] * nodes.vel(nd[i]);
  const scv::V3 n{s.nx[k], s.ny[k], s.nz[k]};
  return s.kn[k] * s.un[k] * scv::dot(n, v_sphere - vq);
}

/// Elastic energy of all slots at their last evaluation [J].
double sheet_contact_elastic_energy(const SheetContactStore& s);

/// The normal-spring lag of the live slots, sum dt/2 P with the velocities after the
/// kick (v^{n+1/2}) and the slots of the last step (x^n): add it to the ledger when read.
double sheet_contact_spring_lag(const SheetContactStore& s, const SheetTopology& topo, const SheetNodesView& nodes,
                                const SheetSpheresView& spheres, double dt);

/// Critical step of one contact of stiffness k between a particle and a single node
/// (the worst feature, weight 1): a spring on x_p - x_i oscillates at
/// omega^2 = k (1/m_p + 1/m_i), explicit stability needs dt <= 2/omega. inv_mass_particle
/// is the inverse effective mass at the particle surface (a free sphere with its
/// rotation: 3.5/m, as 1/m + R^2/I with I = 0.4 m R^2); a pinned node has inv_mass 0.
double sheet_contact_dt_single(double k, double inv_mass_particle, double inv_mass_node);

struct SheetContactDtEstimate {
  double dt = std::numeric_limits<double>::infinity();  ///< 2 / sqrt(lambda_max bound) [s]
  bool node_limited = false;                             ///< the bound is set by a node row (else a sphere row)
  std::uint32_t index = 0;                               ///< that node or sphere
};

/// Bound from the live slots: each contact acts with at most k_c = max(k_n, k_t) on the
/// relative displacement x_p - sum w_i x_i; in mass-normalised coordinates it adds
/// k_c b b^T with b = (sqrt(im_p), w_i sqrt(im_i)), and Gershgorin bounds the largest
/// eigenvalue by the largest row sum, sum_c k_c |b_r| sum_l |b_l|. Several contacts on
/// one node or sphere thus add up. sphere_inv_mass_eff as in sheet_contact_dt_single
/// (a cluster member: 1/M + r_max^2/I_min of its body).
SheetContactDtEstimate sheet_contact_dt_bound(const SheetContactStore& s, const SheetTopology& topo,
                                              std::span<const double> sphere_inv_mass_eff,
                                              std::span<const double> node_inv_mass);

}  // namespace voidspan::dem
