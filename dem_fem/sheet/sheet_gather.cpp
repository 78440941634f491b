#include "dem_fem/sheet/sheet_gather.h"

namespace voidspan::dem {

SheetGather build_sheet_gather(const SheetStore& s, int threads) {
  SheetGather g;
  g.threads = std::max(1, threads);
  const std::size_t nn = s.node_count(), ne = s.element_count();
  g.node_first.assign(nn + 1, 0);
  const std::vector<std::int32_t>* corner[3] = {&s.n0, &s.n1, &s.n2};
  for (std::size_t e = 0; e < ne; ++e)
    for (int c = 0; c < 3; ++c) ++g.node_first[(*corner[c])[e] + 1];
  for (std::size_t i = 0; i < nn; ++i) g.node_first[i + 1] += g.node_first[i];
  g.node_slot.resize(3 * ne);
  std::vector<std::int32_t> fill(g.node_first.begin(), g.node_first.end() - 1);
  // Slots visited in ascending order, so each node's list is ascending.
  for (std::size_t e = 0; e < ne; ++e)
    for (int c = 0; c < 3; ++c) g.node_slot[fill[(*corner[c])[e]]++] = static_cast<std::int32_t>(3 * e + c);
  for (auto* v : {&g.sx, &g.sy, &g.sz}) v->assign(3 * ne, 0.0);
  for (auto* v : {&g.px, &g.py, &g.pz}) v->assign(ne, 0.0);
  g.block_sums.assign(kSheetBlockTerms * sheet_block_count(std::max(nn, ne)), 0.0);
  return g;
}

}  // namespace voidspan::dem
