#include "dem_fem/neighbors/active_pairs.h"

#include <algorithm>
#include <cmath>

#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

/// Pairs of each scatter block, in list order: all of them, or those closer than
/// R_i + R_j + inner skin at the epoch's start (x0) or in contact (state != 0: a contact
/// that opens is still seen by the kernel).
void build_active(SimulationState& s, bool all) {
  PairStore& ps = s.pairs;
  const NeighborState& nb = s.neighbors;
  const std::size_t n = s.p.size();
  const std::size_t nblocks = (n + kScatterBlock - 1) / kScatterBlock;
  const double skin = nb.inner_skin;
  const std::vector<double>& r = s.p.radius;
  ps.active.clear();
  ps.active_begin.assign(nblocks + 1, 0);
  for (std::size_t b = 0; b < nblocks; ++b) {
    ps.active_begin[b] = static_cast<std::uint32_t>(ps.active.size());
    const std::uint32_t k0 = ps.i_begin[b * kScatterBlock], k1 = ps.i_begin[std::min(n, (b + 1) * kScatterBlock)];
    for (std::uint32_t k = k0; k < k1; ++k) {
      const std::uint32_t i = ps.i[k], j = ps.j[k];
      const double dx = nb.x0[j] - nb.x0[i], dy = nb.y0[j] - nb.y0[i], dz = nb.z0[j] - nb.z0[i];
      const double reach = r[i] + r[j] + skin;
      if (all || ps.state[k] != 0 || dx * dx + dy * dy + dz * dz < reach * reach) ps.active.push_back(k);
    }
  }
  ps.active_begin[nblocks] = static_cast<std::uint32_t>(ps.active.size());
  ps.active_valid = true;
}

}  // namespace

void refresh_active_pairs(SimulationState& s) {
  NeighborState& nb = s.neighbors;
  const double moved = std::sqrt(nb.max_disp2) + nb.growth;
  if (nb.inner_skin > 0.0 && !nb.active_all && moved >= 0.5 * nb.inner_skin) {
    // A pair left out was at least the inner skin apart at x0, and each of its spheres
    // may now have moved half of it: the epoch ends. A new one starts here, unless this
    // one was too short to pay for the pass over the list.
    if (s.step - nb.epoch_step < kMinActiveSteps) {
      nb.active_all = true;
    } else {
      nb.travel += moved;
      nb.x0 = s.p.x;
      nb.y0 = s.p.y;
      nb.z0 = s.p.z;
      nb.max_disp2 = 0.0;
      nb.growth = 0.0;
      nb.epoch_step = s.step;
    }
    ++nb.epochs;
    s.pairs.active_valid = false;
  }
  if (!s.pairs.active_valid) build_active(s, nb.inner_skin <= 0.0 || nb.active_all || nb.active_keep_every_pair);
}

}  // namespace voidspan::dem
