// Deterministic assembly of per-element contributions onto nodes, without atomics:
// every element writes its three nodal forces into its own slots (3e + corner), then
// every node sums its slots over a node -> slot CSR in ascending slot order. Each sum
// has a fixed order whatever the thread count, so forces are bitwise reproducible.
// The same holds for the scalar sums (energies, ledger): fixed blocks of
// kSheetBlock items, each summed in order, then the block sums in order.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem_fem/sheet/sheet_store.h"

namespace voidspan::dem {

/// Items per block of a deterministic sum; fixed, so sums do not depend on threads.
inline constexpr std::size_t kSheetBlock = 512;
/// Scalar terms a block may carry (the integrator's ledger has 5).
inline constexpr std::size_t kSheetBlockTerms = 5;

struct SheetGather {
  std::vector<std::int32_t> node_first;  ///< node i's slots: node_slot[node_first[i] .. node_first[i+1])
  std::vector<std::int32_t> node_slot;   ///< 3 e + corner, ascending per node
  std::vector<double> sx, sy, sz;        ///< per slot: the element's internal force on that node [N]
  std::vector<double> px, py, pz;        ///< per element: follower-pressure force on each of its nodes [N]
  std::vector<double> block_sums;        ///< scratch of the blocked sums (kSheetBlockTerms per block)
  int threads = 1;                       ///< OpenMP threads of the sheet loops
  std::size_t parallel_min = 2048;       ///< loops over fewer items run on one thread
};

/// Builds the CSR and sizes the scratch for the store's current elements and nodes.
SheetGather build_sheet_gather(const SheetStore& store, int threads = 1);

/// Calls body(first, last) on ranges covering [0, n): one range per thread, or all of
/// it on the calling thread when `items` (the loop's work in nodes or elements) is below
/// parallel_min. The serial case opens no OpenMP region at all: even an if(false) region
/// sets up a team, which costs more than a small sheet's whole loop. Item i must not
/// depend on which range holds it.
template <class Body>
void sheet_parallel_ranges(const SheetGather& g, std::size_t n, std::size_t items, Body&& body) {
  if (g.threads <= 1 || items < g.parallel_min) {
    body(std::size_t{0}, n);
    return;
  }
#pragma omp parallel num_threads(g.threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    body(n * t / nt, n * (t + 1) / nt);
  }
}

/// Calls body(b, first, last) for the fixed blocks of [0, n); block b must write only
/// its own results.
template <class Body>
void for_each_sheet_block(const SheetGather& g, std::size_t n, Body&& body) {
  sheet_parallel_ranges(g, (n + kSheetBlock - 1) / kSheetBlock, n, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) body(b, b * kSheetBlock, std::min(n, (b + 1) * kSheetBlock));
  });
}

/// Sum of term `t` over the first `blocks` blocks of g.block_sums, in block order.
inline double sum_sheet_blocks(const SheetGather& g, std::size_t blocks, std::size_t t) {
  double s = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) s += g.block_sums[b * kSheetBlockTerms + t];
  return s;
}

inline std::size_t sheet_block_count(std::size_t n) { return (n + kSheetBlock - 1) / kSheetBlock; }

}  // namespace voidspan::dem
