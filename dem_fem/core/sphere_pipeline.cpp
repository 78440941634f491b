#include "dem_fem/core/sphere_pipeline.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "dem_fem/core/block_partition.h"
#include "dem_fem/core/cpu_relax.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

/// Spins until `flag` reaches `epoch` (acquire: the writer's stores are then visible);
/// yields after a while, in case the thread it waits for is not running (more threads
/// than cores).
void wait_for(const std::atomic<std::int64_t>& flag, std::int64_t epoch) {
  for (int spins = 0; flag.load(std::memory_order_acquire) < epoch; ++spins) {
    if (spins < 4096) cpu_relax();
    else std::this_thread::yield();
  }
}

}  // namespace

void sphere_pipeline_stage(SimulationState& s) {
  SpherePipeline& pl = s.pipeline;
  for (const BlockPhase& ph : pl.phases)
    if (ph.present() && ph.prepare) ph.prepare(s);
  const std::size_t n = s.p.size();
  const std::size_t nblocks = (n + kScatterBlock - 1) / kScatterBlock;
  const std::uint32_t* ib = s.pairs.i_begin.data();
  const std::vector<std::uint32_t>& reached_from = s.pairs.block_min_i;
  const std::vector<std::uint32_t>& reaches = s.pairs.block_max_j;
  pl.ensure_threads(s.threads);
  const std::int64_t epoch = ++pl.epoch;
#pragma omp parallel num_threads(s.threads) if (n >= s.parallel_min)
  {
    using Clock = std::chrono::steady_clock;
    const int t = omp_get_thread_num();
    const auto [bfirst, blast] = thread_blocks(ib, n, nblocks, t, omp_get_num_threads(), s.neighbors.part_cut);
    const auto lo = static_cast<std::uint32_t>(bfirst * kScatterBlock);
    const auto j_remote = static_cast<std::uint32_t>(std::min(n, blast * kScatterBlock));
    std::array<double, SpherePipeline::kPhases>& busy = pl.busy[static_cast<std::size_t>(t)].seconds;
    auto t0 = Clock::now();
    const auto run = [&](std::size_t phase, std::size_t b) {
      if (!pl.phases[phase].present()) return;
      pl.phases[phase].block(s, b, j_remote);
      const auto t1 = Clock::now();
      busy[phase] += std::chrono::duration<double>(t1 - t0).count();
      t0 = t1;
    };
    const auto complete = [&](std::size_t b) {
      for (std::size_t phase = 1; phase < SpherePipeline::kPhases; ++phase) run(phase, b);
    };
    // Blocks whose pairs reach a later thread's spheres ("outgoing": they write its
    // cross slots and read its spheres) go through the kernel first; a flag then tells
    // the later threads. Blocks that an earlier thread's pairs reach ("incoming") are
    // completed last, after that thread's flag: by then it is long set. The two-part
    // sphere order (spatial_sort.cpp) makes both a thin layer at the cut.
    const auto outgoing = [&](std::size_t b) { return b >= reaches.size() || reaches[b] >= j_remote; };
    const auto incoming = [&](std::size_t b) { return b >= reached_from.size() || reached_from[b] < lo; };
    for (std::size_t b = bfirst; b < blast; ++b)
      if (outgoing(b)) run(0, b);
    pl.flags[static_cast<std::size_t>(t)].pairs.store(epoch, std::memory_order_release);
    bool any_incoming = false;
    for (std::size_t b = bfirst; b < blast; ++b) {
      if (!outgoing(b)) run(0, b);
      if (incoming(b)) any_incoming = true;
      else complete(b);
    }
    if (any_incoming) {
      for (int u = 0; u < t; ++u) wait_for(pl.flags[static_cast<std::size_t>(u)].pairs, epoch);
      t0 = Clock::now();
      for (std::size_t b = bfirst; b < blast; ++b)
        if (incoming(b)) complete(b);
    }
  }
  for (const BlockPhase& ph : pl.phases)
    if (ph.present() && ph.finish) ph.finish(s);
}

void add_sphere_pipeline_stage(SimulationState& s, const std::array<BlockPhase, SpherePipeline::kPhases>& phases) {
  SpherePipeline& pl = s.pipeline;
  pl.phases = phases;
  pl.ensure_threads(s.threads);
  pl.stage = s.stages.stages.size();
  s.stages.add("spheres", &sphere_pipeline_stage);
}

}  // namespace voidspan::dem
