// Verlet-list bookkeeping (fem-dem §3.10): skin, reference positions of the last
// build, the largest displacement since (updated by the integrators), and the
// spatial-sort period.
#pragma once

#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct NeighborState {
  double skin = 0.0;
  double max_radius = 0.0;
  std::vector<double> x0, y0, z0;  // sphere centres at the last build
  double max_disp2 = 0.0;          // largest squared sphere displacement since the build
  bool rebuild_requested = true;
  std::int64_t builds = 0;
  std::int64_t sort_every_builds = 50;  // 0 = never sort
  /// First sphere of the high part of the two-part order (spatial_sort.cpp), a scatter
  /// block boundary; 0 when the order has none. A 2-thread run splits there.
  std::uint32_t part_cut = 0;
  // Scratch kept between builds so a rebuild allocates nothing in the steady state.
  std::vector<std::uint32_t> cell_of, cell_start, cell_items, counts, order;
};

}  // namespace voidspan::dem
