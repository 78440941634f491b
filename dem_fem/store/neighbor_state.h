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
  std::vector<double> x0, y0, z0;  // sphere centres at the start of the active epoch
  double max_disp2 = 0.0;          // largest squared sphere displacement since then
  bool rebuild_requested = true;
  std::int64_t builds = 0;
  std::int64_t sort_every_builds = 50;  // 0 = never sort
  /// First sphere of the high part of the two-part order (spatial_sort.cpp), a scatter
  /// block boundary; 0 when the order has none. A 2-thread run splits there.
  std::uint32_t part_cut = 0;
  /// Active pair sublist (active_pairs.h): its skin (0 = none); the epochs since the
  /// Verlet build, each starting at x0: the sum of the closed epochs' largest
  /// displacements (so a sphere has moved at most travel + sqrt(max_disp2) since the
  /// build), the step the open epoch started, and whether the kernels test the whole
  /// list until the next build (an epoch too short to pay for its sublist).
  double inner_skin = 0.0;
  double travel = 0.0;
  /// Largest radius growth since the open epoch's start (scale_particle_sizes): it
  /// shrinks gaps like a displacement, so both criteria count it with max_disp2.
  double growth = 0.0;
  std::int64_t epoch_step = 0;
  bool active_all = false;
  std::int64_t epochs = 0;          // epochs ended since the start (diagnostic)
  bool active_keep_every_pair = false;  // tests: the same epochs, but no pair left out
  /// The per-sphere arrays and the scalars that a checkpoint must carry so that a
  /// restart rebuilds the lists at the same steps (the scratch below is not state).
  template <class F>
  void for_each_array(F&& f) {
    f(x0);
    f(y0);
    f(z0);
  }
  template <class F>
  void for_each_value(F&& f) {
    f(max_disp2);
    f(builds);
    f(part_cut);
    f(rebuild_requested);
    f(travel);
    f(growth);
    f(epoch_step);
    f(active_all);
    f(epochs);
    f(skin);
    f(max_radius);
  }
  // Scratch kept between builds so a rebuild allocates nothing in the steady state.
  std::vector<std::uint32_t> cell_of, cell_start, cell_items, counts, order;
};

}  // namespace voidspan::dem
