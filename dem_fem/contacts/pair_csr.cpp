#include "dem_fem/contacts/pair_csr.h"

namespace voidspan::dem {

void build_i_offsets(PairStore& ps, std::size_t n) {
  ps.i_begin.assign(n + 1, 0);
  for (std::size_t k = 0; k < ps.size(); ++k) ++ps.i_begin[ps.i[k] + 1];
  for (std::size_t i = 0; i < n; ++i) ps.i_begin[i + 1] += ps.i_begin[i];
}

void build_j_side(PairStore& ps, std::size_t n) {
  ps.slot.assign(ps.size(), kInBlock);
  ps.j_begin.assign(n + 1, 0);
  std::uint32_t cross = 0;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    if (ps.i[k] / kScatterBlock == ps.j[k] / kScatterBlock) continue;
    ps.slot[k] = cross++;  // slots in pair order: the kernel writes them sequentially
    ++ps.j_begin[ps.j[k] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) ps.j_begin[i + 1] += ps.j_begin[i];
  std::vector<std::uint32_t> fill(ps.j_begin.begin(), ps.j_begin.end() - 1);
  ps.j_slots.resize(ps.j_begin[n]);
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (ps.slot[k] != kInBlock) ps.j_slots[fill[ps.j[k]]++] = ps.slot[k];
  ps.cross_js.assign(cross, JSide{});
}

void build_pair_derived(PairStore& ps, const ParticleStore& p) {
  build_i_offsets(ps, p.size());
  build_j_side(ps, p.size());
}

}  // namespace voidspan::dem
