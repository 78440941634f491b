// What a split of the scatter blocks between nt threads costs, counted from the state
// (no timing, so any machine can compute it for any nt): per thread its work (blocks,
// spheres, listed / tested / touching pairs) and the layers it shares with other
// threads (pairs across threads, the other threads' spheres and cache lines its pair
// kernel reads, the cross-slot lines it shares, the outgoing / incoming blocks the
// fused sphere stage orders with its flags, core/sphere_pipeline.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dem_fem/core/block_partition.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::bench {

using dem::kScatterBlock;

/// Scatter blocks [first, last) of thread t of nt.
using BlockSplit = std::function<std::pair<std::size_t, std::size_t>(int t, int nt)>;

/// The engine's split (thread_blocks) of this state.
inline BlockSplit engine_split(const dem::SimulationState& s) {
  return [&s](int t, int nt) {
    const std::size_t n = s.p.size();
    return dem::thread_blocks(s.pairs.i_begin.data(), n, (n + kScatterBlock - 1) / kScatterBlock, t, nt,
                              s.neighbors.part_cut);
  };
}

struct ThreadRow {
  std::size_t blocks = 0, spheres = 0, listed = 0, tested = 0, touching = 0;
  /// Blocks whose pairs reach a later thread's spheres / that an earlier thread's pairs reach.
  std::size_t out_blocks = 0, in_blocks = 0;
  /// Touching pairs of the thread's blocks that are outgoing or incoming (their order is
  /// set by the flags, and their lines move between cores).
  std::size_t layer_touching = 0;
  /// Tested pairs from this thread's spheres to another thread's / from another's to this one's.
  std::size_t pairs_out = 0, pairs_in = 0, touching_out = 0;
  /// Distinct spheres of other threads the pair kernel reads, and the 64-byte lines of
  /// one per-sphere double array they occupy (each of the ~11 arrays the kernel reads).
  std::size_t remote_spheres = 0, remote_lines = 0;
  /// Lines of the cross slots (48 B each) that this thread and another one both touch.
  std::size_t shared_slot_lines = 0;
};

inline std::vector<ThreadRow> thread_split(const dem::SimulationState& s, int nt, const BlockSplit& split) {
  const dem::PairStore& ps = s.pairs;
  const std::size_t n = s.p.size();
  std::vector<ThreadRow> rows(static_cast<std::size_t>(nt));
  std::vector<int> owner(n, 0);
  std::vector<std::size_t> lo(rows.size()), hi(rows.size());
  for (int t = 0; t < nt; ++t) {
    const auto [b0, b1] = split(t, nt);
    const auto u = static_cast<std::size_t>(t);
    lo[u] = std::min(n, b0 * kScatterBlock);
    hi[u] = std::min(n, b1 * kScatterBlock);
    rows[u].blocks = b1 - b0;
    rows[u].spheres = hi[u] - lo[u];
    rows[u].listed = ps.i_begin[hi[u]] - ps.i_begin[lo[u]];
    std::fill(owner.begin() + static_cast<long>(lo[u]), owner.begin() + static_cast<long>(hi[u]), t);
    for (std::size_t b = b0; b < b1; ++b) {
      const bool out = ps.block_max_j[b] >= hi[u], in = ps.block_min_i[b] < lo[u];
      rows[u].out_blocks += out;
      rows[u].in_blocks += in;
      const std::size_t k0 = ps.i_begin[std::min(n, b * kScatterBlock)], k1 = ps.i_begin[std::min(n, (b + 1) * kScatterBlock)];
      std::size_t touching = 0;
      for (std::size_t k = k0; k < k1; ++k) touching += ps.state[k] != 0;
      rows[u].touching += touching;
      if (out || in) rows[u].layer_touching += touching;
    }
  }
  std::vector<std::set<std::uint32_t>> remote(rows.size()), remote_line(rows.size());
  std::vector<std::uint32_t> slot_mask((ps.cross_js.size() * sizeof(dem::JSide) + 63) / 64, 0);
  for (const std::uint32_t k : ps.active) {
    const std::uint32_t i = ps.i[k], j = ps.j[k];
    const auto ti = static_cast<std::size_t>(owner[i]), tj = static_cast<std::size_t>(owner[j]);
    ++rows[ti].tested;
    if (ps.slot[k] != dem::kInBlock) slot_mask[ps.slot[k] * sizeof(dem::JSide) / 64] |= (1u << ti) | (1u << tj);
    if (ti == tj) continue;
    ++rows[ti].pairs_out;
    ++rows[tj].pairs_in;
    rows[ti].touching_out += ps.state[k] != 0;
    remote[ti].insert(j);
    remote_line[ti].insert(j / 8);
  }
  for (const std::uint32_t m : slot_mask)
    if (m & (m - 1))
      for (std::size_t t = 0; t < rows.size(); ++t) rows[t].shared_slot_lines += (m >> t) & 1u;
  for (std::size_t t = 0; t < rows.size(); ++t) {
    rows[t].remote_spheres = remote[t].size();
    rows[t].remote_lines = remote_line[t].size();
  }
  return rows;
}

inline double max_over_mean(const std::vector<ThreadRow>& rows, std::size_t ThreadRow::*field) {
  std::size_t sum = 0, most = 0;
  for (const ThreadRow& r : rows) {
    sum += r.*field;
    most = std::max(most, r.*field);
  }
  return sum == 0 ? 1.0 : static_cast<double>(most) * static_cast<double>(rows.size()) / static_cast<double>(sum);
}

inline std::size_t total(const std::vector<ThreadRow>& rows, std::size_t ThreadRow::*field) {
  std::size_t sum = 0;
  for (const ThreadRow& r : rows) sum += r.*field;
  return sum;
}

inline std::size_t most(const std::vector<ThreadRow>& rows, std::size_t ThreadRow::*field) {
  std::size_t m = 0;
  for (const ThreadRow& r : rows) m = std::max(m, r.*field);
  return m;
}

/// One markdown row per nt: imbalance (max / mean) of touching pairs and spheres, the
/// share of the touching pairs that cross threads and of those in layer blocks, and the
/// largest per-thread layer sizes.
inline void print_summary_header() {
  std::printf("| bed | split | nt | blocks/thread | touching max/mean | spheres max/mean | touching across threads |"
              " touching in layer blocks | remote spheres (sum, max) | remote lines (sum, max) |"
              " shared slot lines (sum) | out / in blocks (sum) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

inline void print_summary_row(const std::string& bed, const std::string& split, int nt, const std::vector<ThreadRow>& rows) {
  const double touching = static_cast<double>(std::max<std::size_t>(1, total(rows, &ThreadRow::touching)));
  std::size_t bmin = ~std::size_t{0}, bmax = 0;
  for (const ThreadRow& r : rows) {
    bmin = std::min(bmin, r.blocks);
    bmax = std::max(bmax, r.blocks);
  }
  std::printf("| %s | %s | %d | %zu-%zu | %.3f | %.3f | %.1f %% | %.1f %% | %zu, %zu | %zu, %zu | %zu | %zu / %zu |\n",
              bed.c_str(), split.c_str(), nt, bmin, bmax, max_over_mean(rows, &ThreadRow::touching),
              max_over_mean(rows, &ThreadRow::spheres), 100.0 * static_cast<double>(total(rows, &ThreadRow::touching_out)) / touching,
              100.0 * static_cast<double>(total(rows, &ThreadRow::layer_touching)) / touching,
              total(rows, &ThreadRow::remote_spheres), most(rows, &ThreadRow::remote_spheres),
              total(rows, &ThreadRow::remote_lines), most(rows, &ThreadRow::remote_lines),
              total(rows, &ThreadRow::shared_slot_lines), total(rows, &ThreadRow::out_blocks),
              total(rows, &ThreadRow::in_blocks));
}

inline void print_thread_rows(const std::vector<ThreadRow>& rows) {
  std::printf("| t | blocks | spheres | listed | tested | touching | out / in blocks | touching in layer blocks |"
              " pairs out / in | remote spheres | remote lines | shared slot lines |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t t = 0; t < rows.size(); ++t) {
    const ThreadRow& r = rows[t];
    std::printf("| %zu | %zu | %zu | %zu | %zu | %zu | %zu / %zu | %zu | %zu / %zu | %zu | %zu | %zu |\n", t, r.blocks,
                r.spheres, r.listed, r.tested, r.touching, r.out_blocks, r.in_blocks, r.layer_touching, r.pairs_out,
                r.pairs_in, r.remote_spheres, r.remote_lines, r.shared_slot_lines);
  }
}

}  // namespace voidspan::bench
