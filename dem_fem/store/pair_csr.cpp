#include "dem_fem/store/pair_csr.h"

#include <algorithm>

namespace voidspan::dem {

void build_i_offsets(PairStore& ps, std::size_t n) {
  ps.i_begin.assign(n + 1, 0);
  for (std::size_t k = 0; k < ps.size(); ++k) ++ps.i_begin[ps.i[k] + 1];
  for (std::size_t i = 0; i < n; ++i) ps.i_begin[i + 1] += ps.i_begin[i];
}

void build_j_side(PairStore& ps, std::size_t n, std::uint32_t part_cut) {
  ps.slot.assign(ps.size(), kInBlock);
  ps.j_begin.assign(n + 1, 0);
  // Slots in pair order (the kernel writes them sequentially), except that the pairs
  // across the two-part cut come last: on 2 threads those are the slots one thread
  // writes and the other reads, so they fill lines of their own instead of sharing them
  // with slots that stay in one core. The gather sums in pair order (j_slots), so the
  // numbering changes no result.
  const auto across = [&](std::size_t k) { return part_cut > 0 && ps.i[k] < part_cut && ps.j[k] >= part_cut; };
  std::uint32_t cross = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t k = 0; k < ps.size(); ++k) {
      if (ps.i[k] / kScatterBlock == ps.j[k] / kScatterBlock || across(k) != (pass == 1)) continue;
      ps.slot[k] = cross++;
      ++ps.j_begin[ps.j[k] + 1];
    }
  for (std::size_t i = 0; i < n; ++i) ps.j_begin[i + 1] += ps.j_begin[i];
  std::vector<std::uint32_t> fill(ps.j_begin.begin(), ps.j_begin.end() - 1);
  ps.j_slots.resize(ps.j_begin[n]);
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (ps.slot[k] != kInBlock) ps.j_slots[fill[ps.j[k]]++] = ps.slot[k];
  ps.cross_js.assign(cross, JSide{});
  ps.block_min_i.assign((n + kScatterBlock - 1) / kScatterBlock, kInBlock);
  ps.block_max_j.assign(ps.block_min_i.size(), 0);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    std::uint32_t& lo = ps.block_min_i[ps.j[k] / kScatterBlock];
    lo = std::min(lo, ps.i[k]);
    std::uint32_t& hi = ps.block_max_j[ps.i[k] / kScatterBlock];
    hi = std::max(hi, ps.j[k]);
  }
}

void build_pair_derived(PairStore& ps, const ParticleStore& p, std::uint32_t part_cut) {
  build_i_offsets(ps, p.size());
  build_j_side(ps, p.size(), part_cut);
  ps.active_valid = false;
}

}  // namespace voidspan::dem
