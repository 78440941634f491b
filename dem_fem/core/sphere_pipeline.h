// The fused sphere stage "spheres": per scatter block, the pair kernel, the pair
// gather, the wall contacts and the sphere integration (block_phase.h), in one parallel
// region. A block is integrated as soon as its forces are complete, while its data is
// still in this core's caches. The blocks that a pair from an earlier thread's spheres
// reaches (on 2 threads: the first layer of the high part) are completed last, by their
// own thread, once that thread's flag says those pair kernels are done: no barrier.
// The forces, the ledger and the trajectories are bitwise those of the four phases run
// one after another over all blocks (each sphere sums the same terms in the same order;
// every partial sum is per block, added in block order after the region).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dem_fem/core/block_phase.h"

namespace voidspan::dem {

struct SimulationState;

struct SpherePipeline {
  static constexpr std::size_t kPhases = 4;
  /// pair_forces, pair_gather, wall_forces, integrate_spheres; absent ones have no block.
  std::array<BlockPhase, kPhases> phases{};
  std::array<std::string, kPhases> names{"pair_forces", "pair_gather", "wall_forces", "integrate_spheres"};
  /// Busy seconds per thread and phase (a line per thread: no sharing between cores).
  struct alignas(64) ThreadBusy {
    std::array<double, kPhases> seconds{};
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
  std::size_t stage = 0;  // index of the stage in the stage list (its timing parts)
};

/// The stage function; reads SimulationState::pipeline.
void sphere_pipeline_stage(SimulationState& s);

/// Installs the pipeline's phases and adds the stage with its timing parts.
void add_sphere_pipeline_stage(SimulationState& s, const std::array<BlockPhase, SpherePipeline::kPhases>& phases);

}  // namespace voidspan::dem
