// Everything one run owns, behind the Simulation facade. Stages are free functions
// over this state; each reads only the stores it needs.
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "dem_fem/store/cluster_store.h"
#include "dem_fem/model/material_table.h"
#include "dem_fem/store/pair_store.h"
#include "dem_fem/store/neighbor_state.h"
#include "dem_fem/store/particle_store.h"
#include "dem_fem/store/sphere_force_inbox.h"
#include "dem_fem/store/stage_store.h"
#include "dem_fem/store/support_store.h"
#include "dem_fem/def/scene_def.h"
#include "dem_fem/core/sphere_pipeline.h"
#include "dem_fem/core/state_registry.h"
#include "dem_fem/def/values.h"
#include "dem_fem/core/stage_list.h"
#include "dem_fem/store/wall_store.h"

namespace voidspan::dem {

/// Cumulative energy terms updated by the stages (only when the ledger is on).
struct EnergyAccumulators {
  double friction = 0.0, viscous = 0.0, local_damping = 0.0, walls = 0.0;
  /// The jumps of kinetic + elastic energy when the particle sizes are scaled
  /// (scale_particle_sizes): energy put in from outside the equations of motion.
  double size_change = 0.0;
  /// The work of gravity is a state function of the leapfrog (energy.cpp,
  /// gravity_potential_term): W_g = Phi(state) + gravity_offset, no per-step term.
  double gravity_offset = 0.0;
  double initial_kinetic = 0.0, initial_elastic = 0.0;
  /// Time-centring of the contact work (energy.h, "second-order ledger"): what the
  /// dissipation terms booked at v^{n-1/2} miss against the leapfrog's v-bar^n.
  double centring = 0.0;
};

/// Partial sums of one block of the integrators.
struct BlockSums {
  double damping = 0.0, centring = 0.0;
  double max_disp2 = 0.0;
  bool outside = false;
  bool nonfinite = false;  // a force or torque read by the integration was NaN/Inf
};

/// Fixed-size blocks of particles for reductions: partial sums per block, then summed
/// in block order, so results do not depend on the thread count.
inline constexpr std::size_t kReduceBlock = 512;

/// The sheets and their contact (coupling/sheet_system.h). core/ may not include the
/// kernel folders, so the state holds them by a pointer to an incomplete type.
struct SheetSystem;
struct SheetSystemDeleter {
  void operator()(SheetSystem* p) const;  // coupling/sheet_system.cpp
};

struct SimulationState {
  SceneDef def;  // the resolved scene (material names, run options)
  MaterialTable materials;
  ParticleStore p;
  ParticleColdStore cold;
  SphereRanges ranges;
  ClusterStore clusters;
  PairStore pairs;
  WallStore walls;
  WallContactStore wall_contacts;
  NeighborState neighbors;
  StageList stages;
  EnergyAccumulators energy;
  bool ledger = true;
  std::vector<double> wall_block_sums;  // wall stage: per scatter block, per-wall force sums and ledger terms

  double dt = 0.0;
  /// The step before this one, 0 before the first: step n kicks the velocities by
  /// (dt_{n-1} + dt_n) / 2, so the first step kicks by dt/2 from the given v(0) (the
  /// velocity a user gives is the one at t = 0) and a change of dt is a variable-step
  /// leapfrog. Every later step at one dt kicks by exactly dt. Checkpointed (clock).
  double dt_previous = 0.0;
  double kick_dt() const { return 0.5 * (dt_previous + dt); }
  std::int64_t step = 0;
  double time = 0.0;
  int threads = 1;
  // Loops over fewer items run serially: thread wake-up and barriers cost more than the
  // work. Results do not depend on it (fixed-order sums and block reductions).
  std::size_t parallel_min = 2048;
  double gx = 0.0, gy = 0.0, gz = 0.0;
  double local_alpha = 0.0;
  std::optional<double> sheet_local_alpha;  ///< unset: the sheet nodes use local_alpha
  double sheet_alpha() const { return sheet_local_alpha.value_or(local_alpha); }
  double domain_min[3] = {0, 0, 0}, domain_max[3] = {0, 0, 0};
  DomainDef::LeavePolicy leave_policy = DomainDef::LeavePolicy::error;
  TimeStepEstimate dt_estimate;
  TimeStepLimits dt_limits;  // what set dt (build, restart); reports only
  bool left_domain = false;  // set by the integrators, handled by the domain stage
  bool nonfinite = false;    // a force/torque read this step was NaN/Inf (sphere integration, cluster reduction)
  /// Whether the contact kernels store each touching contact's force this step
  /// (PairStore::force; WallContactStore fx..tz). Only outputs, checkpoints and the
  /// unbalanced-force ratio read them; run() turns it off for the steps after which none
  /// of them looks (saves 24 B of writes per pair contact and 48 B per wall contact and
  /// step). true outside run(), so step() keeps every step's forces.
  bool record_contact_forces = true;
  std::vector<std::string> warnings;
  std::set<std::int64_t> warned_ids;  // leave policy "warn": each sphere once
  std::size_t warnings_reported = 0;  // how many run() already passed to the observer

  // Per-block partial sums (scratch for deterministic reductions).
  std::vector<double> block_scratch;
  std::vector<BlockSums> integrate_blocks;
  SpherePipeline pipeline;
  /// Forces on spheres from stages before the fused sphere stage (core/added_forces.h).
  std::vector<SphereForceInbox> inboxes;
  /// The stores' checkpoint sections and sphere-keyed remaps (core/state_registry.h).
  std::vector<StateSection> sections;
  std::vector<SphereKeyedStore> sphere_keyed;
  /// The elastic supports (empty without: then no support stage runs).
  SupportStore support;
  /// The staged run's state (used only by scenes with stages).
  StageStore staging;
  /// The scene's sheets; null without (then nothing of the sheet runs).
  std::unique_ptr<SheetSystem, SheetSystemDeleter> sheets;
  /// Adds the sheets' terms to a ledger (set by build_sheet_system; diagnostics/ may
  /// not include the sheet either).
  void (*add_sheet_ledger)(const SimulationState&, EnergyLedger&) = nullptr;
};

}  // namespace voidspan::dem
