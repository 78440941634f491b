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

/// clear_forces: every later producer adds to the block's forces and torques.
void clear_block(SimulationState& s, std::size_t b, std::uint32_t) {
  ParticleStore& p = s.p;
  const std::size_t i0 = b * kScatterBlock, i1 = std::min(p.size(), i0 + kScatterBlock);
  for (auto* a : {&p.fx, &p.fy, &p.fz, &p.tx, &p.ty, &p.tz}) std::fill(a->data() + i0, a->data() + i1, 0.0);
}

/// Timing rows: each present phase's mean busy seconds per thread that ran any, and
/// what is left of the stage's wall time: the wait on the flag, the imbalance and the
/// region's fork and join.
void pipeline_rows(const SimulationState& s, const Stage& st, std::vector<StageTiming>& out) {
  const SpherePipeline& pl = s.pipeline;
  double used = 0.0;
  for (const auto& tb : pl.busy) {
    double any = 0.0;
    for (double v : tb.seconds) any += v;
    used += any > 0.0 ? 1.0 : 0.0;
  }
  double parts = 0.0;
  for (std::size_t ph = 0; ph < kSpherePhases; ++ph) {
    if (!pl.phases[ph].present()) continue;
    double sec = 0.0;
    for (const auto& tb : pl.busy) sec += tb.seconds[ph];
    sec = used > 0.0 ? sec / used : 0.0;
    parts += sec;
    out.push_back({sphere_phase_name(static_cast<SpherePhase>(ph)), sec, st.calls});
  }
  out.push_back({"spheres_wait", std::max(0.0, st.seconds - parts), st.calls});
}

}  // namespace

const char* sphere_phase_name(SpherePhase p) {
  switch (p) {
    case SpherePhase::clear_forces: return "clear_forces";
    case SpherePhase::pair_forces: return "pair_forces";
    case SpherePhase::pair_gather: return "pair_gather";
    case SpherePhase::wall_forces: return "wall_forces";
    case SpherePhase::added_forces: return "added_forces";
    case SpherePhase::integrate_spheres: return "integrate_spheres";
    case SpherePhase::count: break;
  }
  return "?";
}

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
    std::array<double, kSpherePhases>& busy = pl.busy[static_cast<std::size_t>(t)].seconds;
    auto t0 = Clock::now();
    const auto run = [&](std::size_t phase, std::size_t b) {
      if (!pl.phases[phase].present()) return;
      pl.phases[phase].block(s, b, j_remote);
      const auto t1 = Clock::now();
      busy[phase] += std::chrono::duration<double>(t1 - t0).count();
      t0 = t1;
    };
    const auto kernel = [&](std::size_t b) {
      for (std::size_t phase = 0; phase < kFirstCompletingPhase; ++phase) run(phase, b);
    };
    const auto complete = [&](std::size_t b) {
      for (std::size_t phase = kFirstCompletingPhase; phase < kSpherePhases; ++phase) run(phase, b);
    };
    // Blocks whose pairs reach a later thread's spheres ("outgoing": they write its
    // cross slots and read its spheres) go through the kernel first; a flag then tells
    // the later threads. Blocks that an earlier thread's pairs reach ("incoming") are
    // completed last, after that thread's flag: by then it is long set. The two-part
    // sphere order (spatial_sort.cpp) makes both a thin layer at the cut.
    const auto outgoing = [&](std::size_t b) { return b >= reaches.size() || reaches[b] >= j_remote; };
    const auto incoming = [&](std::size_t b) { return b >= reached_from.size() || reached_from[b] < lo; };
    for (std::size_t b = bfirst; b < blast; ++b)
      if (outgoing(b)) kernel(b);
    pl.flags[static_cast<std::size_t>(t)].pairs.store(epoch, std::memory_order_release);
    bool any_incoming = false;
    for (std::size_t b = bfirst; b < blast; ++b) {
      if (!outgoing(b)) kernel(b);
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

void add_sphere_pipeline_stage(SimulationState& s, const SpherePipeline& phases) {
  SpherePipeline& pl = s.pipeline;
  pl.phases = phases.phases;
  pl[SpherePhase::clear_forces] = BlockPhase{nullptr, &clear_block, nullptr};
  pl.ensure_threads(s.threads);
  s.stages.add("spheres", &sphere_pipeline_stage, &pipeline_rows);
}

}  // namespace voidspan::dem
