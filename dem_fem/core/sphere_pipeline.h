// The fused sphere stage "spheres": per scatter block, the phases below (block_phase.h)
// in one parallel region. A block is integrated as soon as its forces are complete,
// while its data is still in this core's caches. The blocks that a pair from an earlier
// thread's spheres reaches (on 2 threads: the first layer of the high part) are
// completed last, by their own thread, once that thread's flag says those pair kernels
// are done: no barrier. The forces, the ledger and the trajectories are bitwise those of
// the phases run one after another over all blocks (each sphere sums the same terms in
// the same order; every partial sum is per block, added in block order after the region).
//
// Where a new force on the spheres goes (docs/dem-engine.md, "How to add a stage"):
// - a contact evaluated per scatter block, like the walls: a phase of its own between
//   pair_gather and integrate_spheres;
// - a force computed by a stage that runs before this one (the sheet contacts, any body
//   whose contacts are found from its own side): the stage fills a SphereForceInbox
//   (store/sphere_force_inbox.h) and added_forces adds it, block by block, in a fixed
//   order. Nothing may write a sphere's force outside these two places: clear_forces
//   zeroes it at the start of its block.
// The forces are checked for NaN/Inf once, where they are read: by the sphere
// integration (and, for cluster members, by the cluster reduction).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "dem_fem/core/block_phase.h"
#include "dem_fem/core/stage_list.h"

namespace voidspan::dem {

struct SimulationState;

/// The phases in the order each block runs them; the first two are the block's "kernel"
/// (run early for blocks whose pairs reach another thread), the rest "complete" it.
enum class SpherePhase : std::uint8_t {
  clear_forces,       ///< zeroes the block's forces and torques
  pair_forces,        ///< sphere-sphere contacts (contacts/pair_forces.h)
  pair_gather,        ///< adds the cross-block pair terms to each sphere
  wall_forces,        ///< sphere-wall contacts (walls/wall_forces.h)
  added_forces,       ///< forces of earlier stages, from the inboxes (core/added_forces.h)
  integrate_spheres,  ///< leapfrog, local damping, ledger terms; the finite check (integrate/leapfrog.h)
  count
};
inline constexpr std::size_t kSpherePhases = static_cast<std::size_t>(SpherePhase::count);
inline constexpr std::size_t kFirstCompletingPhase = static_cast<std::size_t>(SpherePhase::pair_gather);
const char* sphere_phase_name(SpherePhase p);

struct SpherePipeline {
  /// Indexed by SpherePhase; absent ones have no block function.
  std::array<BlockPhase, kSpherePhases> phases{};
  BlockPhase& operator[](SpherePhase p) { return phases[static_cast<std::size_t>(p)]; }
  const BlockPhase& operator[](SpherePhase p) const { return phases[static_cast<std::size_t>(p)]; }
  /// Busy seconds per thread and phase (a line per thread: no sharing between cores).
  struct alignas(64) ThreadBusy {
    std::array<double, kSpherePhases> seconds{};
  };
  std::vector<ThreadBusy> busy;
  /// Per thread, the last pipeline call (epoch) whose kernel it has finished over its
  /// blocks that reach later threads.
  struct alignas(64) ThreadFlags {
    std::atomic<std::int64_t> pairs{0};
  };
  std::unique_ptr<ThreadFlags[]> flags;
  std::size_t flag_count = 0;
  std::int64_t epoch = 0;
  void ensure_threads(int threads) {
    const auto nt = static_cast<std::size_t>(std::max(1, threads));
    if (busy.size() < nt) busy.resize(nt);
    if (flag_count < nt) {
      flags = std::make_unique<ThreadFlags[]>(nt);
      flag_count = nt;
      epoch = 0;
    }
  }
};

/// The stage function; reads SimulationState::pipeline.
void sphere_pipeline_stage(SimulationState& s);

/// Installs the phases (clear_forces is always there) and adds the stage "spheres" with
/// its timing rows: the phases' mean busy time per thread, and "spheres_wait".
void add_sphere_pipeline_stage(SimulationState& s, const SpherePipeline& phases);

}  // namespace voidspan::dem
