// One step of the particle-sheet contact (fem-dem §2.9): narrow phase on the broad-phase
// candidates, dedupe and shadow filter (§2.3), matching to the previous slots (§2.6),
// the law (§2.4, §2.5), the force split to the nodes (§2.7) and the energy terms.
//
// Determinism: the spheres are processed in parallel, each writing only its own range of
// the work buffers (its range of the candidate list); everything that crosses spheres
// (compaction, energy sums, the node gather) runs in a fixed order, so the results are
// bitwise the same for any OpenMP thread count. The buffers keep their capacity, so a
// steady state allocates nothing (they grow only with the candidate list).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dem_fem/sheet/sheet_contact_broad_phase.h"
#include "dem_fem/sheet/sheet_contact_geometry.h"
#include "dem_fem/sheet/sheet_contact_store.h"
#include "dem_fem/sheet/sheet_contact_views.h"
#include "dem_fem/sheet/sheet_topology.h"

namespace voidspan::dem {

/// Energy terms of one step (add them to the ledger; see sheet_contact_law.h and
/// sheet_contact_energy.h for their definitions).
struct SheetContactEnergy {
  double friction = 0.0;             ///< Coulomb slip work + tangential springs released [J]
  double centring_tangential = 0.0;  ///< |F_t - F_rot|^2 / (2 k_t) per contact [J]
  double centring_normal = 0.0;      ///< normal-spring share of the second-order ledger [J]
};

struct SheetContactCounts {
  std::uint32_t contacts = 0, face = 0, edge = 0, node = 0, sliding = 0;
  std::uint32_t created = 0;  ///< new slots (F_t = 0)
  std::uint32_t lost = 0;     ///< deleted slots
};

/// A contact whose normal turned by more than 90 degrees since the previous step (the
/// new candidate against the slot it continues): the sphere's centre crossed the
/// mid-surface near that feature. Edge and node contacts have an unsigned distance, so
/// this is how a particle passing through the sheet there shows (a face contact keeps
/// its held side instead, and shows by U_n > R + e/2). A sphere going round a free
/// border turns its normal gradually and does not trip it.
struct SheetContactFlip {
  std::uint32_t sphere = 0, sheet = 0, feature = 0;
};

struct SheetContactResult {
  /// Per sphere in contact, ascending sphere index: the sum of its contacts' forces and
  /// torques about the sphere centre, (x_c - c) x F (§2.7), in slot order.
  std::vector<std::uint32_t> sphere;
  std::vector<double> fx, fy, fz, tx, ty, tz;
  /// Per sheet node receiving a reaction, ascending node index: sum of -w_i F.
  std::vector<std::uint32_t> node;
  std::vector<double> nfx, nfy, nfz;
  SheetContactEnergy energy;
  SheetContactCounts counts;
  std::vector<SheetContactFlip> flips;  ///< ascending sphere; empty in a sound run
};

/// Per-sphere sums of one step (internal, kept in SheetContactWork).
struct SheetSphereSums {
  double f[3], t[3];
  double friction, centring_t, centring_n;
  std::uint32_t count, face, edge, node, sliding, created, lost;
  std::uint32_t flip;  ///< slot (in the step's order) whose normal reversed, or kNoFlip
};
inline constexpr std::uint32_t kNoFlip = 0xffffffffu;

/// Scratch of the step; keep one per contact stage and pass it every step.
struct SheetContactWork {
  std::vector<SheetCandidate> cand;   ///< per broad-phase pair
  std::vector<std::uint32_t> match;   ///< per pair: matched old slot
  std::vector<std::uint8_t> by_feature;
  SheetContactStore staging;          ///< new slots at their sphere's pair offset
  std::vector<SheetSphereSums> sums;  ///< per broad-phase sphere
  std::vector<std::uint32_t> out_begin;
  std::vector<std::uint8_t> handled;  ///< per old slot: matched or booked as lost
  std::vector<double> mu_upper, mu_lower;
  std::vector<std::uint32_t> node_start, node_fill, node_entry;
};

/// Computes the contacts of this step from the current state and updates `slots`.
/// Inputs at the engine's time levels: positions x^n, velocities v^{n-1/2}; `bp` must be
/// valid for them (refresh_sheet_broad_phase). Outputs replace `out`.
void sheet_contact_step(const SheetTopology& topo, const SheetNodesView& nodes, std::span<const SheetProps> sheets,
                        const SheetSpheresView& spheres, const SheetBroadPhase& bp, double dt,
                        const SheetContactParams& params, SheetContactStore& slots, SheetContactWork& work,
                        SheetContactResult& out);

/// Adds the sphere-side results to force/torque arrays (in list order).
void add_sheet_contact_sphere_forces(const SheetContactResult& r, std::span<double> fx, std::span<double> fy,
                                     std::span<double> fz, std::span<double> tx, std::span<double> ty,
                                     std::span<double> tz);
/// Adds the node-side results to node force arrays.
void add_sheet_contact_node_forces(const SheetContactResult& r, std::span<double> fx, std::span<double> fy,
                                   std::span<double> fz);

}  // namespace voidspan::dem
