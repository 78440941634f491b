#include "dem_fem/contacts/pair_csr.h"

namespace voidspan::dem {

void build_i_offsets(PairStore& ps, std::size_t n) {
  ps.i_begin.assign(n + 1, 0);
  for (std::size_t k = 0; k < ps.size(); ++k) ++ps.i_begin[ps.i[k] + 1];
  for (std::size_t i = 0; i < n; ++i) ps.i_begin[i + 1] += ps.i_begin[i];
}

void build_j_side(PairStore& ps, std::size_t n) {
  ps.j_begin.assign(n + 1, 0);
  for (std::size_t k = 0; k < ps.size(); ++k) ++ps.j_begin[ps.j[k] + 1];
  for (std::size_t i = 0; i < n; ++i) ps.j_begin[i + 1] += ps.j_begin[i];
  std::vector<std::uint32_t> fill(ps.j_begin.begin(), ps.j_begin.end() - 1);
  ps.j_pairs.resize(ps.size());
  for (std::size_t k = 0; k < ps.size(); ++k) ps.j_pairs[fill[ps.j[k]]++] = static_cast<std::uint32_t>(k);
}

}  // namespace voidspan::dem
