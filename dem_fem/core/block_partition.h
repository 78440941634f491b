// Which thread runs which scatter blocks (pair_store.h). The stages that walk the
// spheres use the same split, so a sphere's data stays in one core's caches from the
// pair kernel through the integration (moving it between cores costs more than the
// integration itself on the 2-core benchmark machine).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "dem_fem/store/pair_store.h"

namespace voidspan::dem {

/// Scatter blocks [first, last) of thread t of nt: contiguous runs of about equal pair
/// counts, so the threads finish together; 2 threads split at the sphere order's
/// two-part cut when it has one (NeighborState::part_cut: the spheres one thread reads
/// from the other are then a thin contiguous layer). Which thread runs a block does not
/// change any sum, so results stay independent of the thread count.
inline std::pair<std::size_t, std::size_t> thread_blocks(const std::uint32_t* ib, std::size_t n, std::size_t nblocks, int t,
                                                         int nt, std::uint32_t part_cut) {
  const auto start = [&](int u) -> std::size_t {
    if (u <= 0) return 0;
    if (u >= nt) return nblocks;
    if (nt == 2 && part_cut > 0 && part_cut < n) return part_cut / kScatterBlock;
    const double target = static_cast<double>(ib[n]) * u / nt;
    std::size_t lo = 0, hi = nblocks;  // first block whose pairs start at or after target
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (static_cast<double>(ib[mid * kScatterBlock]) < target) lo = mid + 1; else hi = mid;
    }
    return lo;
  };
  return {start(t), start(t + 1)};
}

/// Spheres [first, last) of thread t of nt under the same split (ib: the pair store's i_begin).
inline std::pair<std::size_t, std::size_t> thread_spheres(const std::uint32_t* ib, std::size_t n, int t, int nt,
                                                          std::uint32_t part_cut) {
  const std::size_t nblocks = (n + kScatterBlock - 1) / kScatterBlock;
  const auto [b0, b1] = thread_blocks(ib, n, nblocks, t, nt, part_cut);
  return {std::min(n, b0 * kScatterBlock), std::min(n, b1 * kScatterBlock)};
}

}  // namespace voidspan::dem
