#include "dem_fem/neighbors/verlet_build.h"

#include <algorithm>
#include <cmath>

#include "dem_fem/store/pair_csr.h"
#include "dem_fem/neighbors/active_pairs.h"
#include "dem_fem/model/cell_grid.h"
#include "dem_fem/neighbors/spatial_sort.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/walls/wall_candidates.h"

namespace voidspan::dem {

namespace {

/// Candidate partners j > i of sphere i within R_i + R_j + skin, excluding members of
/// the same cluster and pairs of two immobile spheres; written sorted into `out`.
template <class Sink>
void scan_partners(const SimulationState& s, const CellGrid& g, std::uint32_t i, Sink&& sink) {
  const ParticleStore& p = s.p;
  const double skin = s.neighbors.skin;
  const int cx = g.coord(p.x[i], 0), cy = g.coord(p.y[i], 1), cz = g.coord(p.z[i], 2);
  const std::int32_t ci = p.cluster[i];
  const bool immobile_i = p.inv_mass[i] == 0.0;
  for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, g.n[0] - 1); ++ix)
    for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, g.n[1] - 1); ++iy)
      for (int iz = std::max(cz - 1, 0); iz <= std::min(cz + 1, g.n[2] - 1); ++iz) {
        const std::uint32_t c = g.index(ix, iy, iz);
        for (std::uint32_t k = (*g.cell_start)[c]; k < (*g.cell_start)[c + 1]; ++k) {
          const std::uint32_t j = (*g.cell_items)[k];
          if (j <= i) continue;
          if (ci >= 0 && p.cluster[j] == ci) continue;
          if (immobile_i && p.inv_mass[j] == 0.0) continue;
          const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
          const double cut = p.radius[i] + p.radius[j] + skin;
          if (dx * dx + dy * dy + dz * dz < cut * cut) sink(j);
        }
      }
}

/// New half list in CSR form, history carried over from `old` by a per-i sorted merge
/// (both lists sorted by (i, j)) - pitfall §3.11.2.
void build_pairs(SimulationState& s, const CellGrid& g, PairStore& old) {
  const std::size_t n = s.p.size();
  PairStore& ps = s.pairs;
  std::vector<std::uint32_t>& counts = s.neighbors.counts;
  counts.assign(n + 1, 0);
  const long nn = static_cast<long>(n);
#pragma omp parallel for schedule(static) num_threads(s.threads) if (static_cast<std::size_t>(n) >= s.parallel_min)
  for (long i = 0; i < nn; ++i) {
    std::uint32_t c = 0;
    scan_partners(s, g, static_cast<std::uint32_t>(i), [&](std::uint32_t) { ++c; });
    counts[static_cast<std::size_t>(i) + 1] = c;
  }
  for (std::size_t i = 0; i < n; ++i) counts[i + 1] += counts[i];
  ps.resize(counts[n]);
  ps.i_begin = counts;

  // Old CSR recomputed from the (possibly remapped) old pairs.
  build_i_offsets(old, n);
  const std::vector<std::uint32_t>& old_begin = old.i_begin;

#pragma omp parallel for schedule(static) num_threads(s.threads) if (static_cast<std::size_t>(n) >= s.parallel_min)
  for (long il = 0; il < nn; ++il) {
    const auto i = static_cast<std::uint32_t>(il);
    std::uint32_t w = ps.i_begin[i];
    scan_partners(s, g, i, [&](std::uint32_t j) { ps.i[w] = i; ps.j[w++] = j; });
    std::sort(ps.j.begin() + ps.i_begin[i], ps.j.begin() + ps.i_begin[i + 1]);
    std::uint32_t o = old_begin[i];
    for (std::uint32_t k = ps.i_begin[i]; k < ps.i_begin[i + 1]; ++k) {
      while (o < old_begin[i + 1] && old.j[o] < ps.j[k]) ++o;
      if (o < old_begin[i + 1] && old.j[o] == ps.j[k]) {
        ps.xix[k] = old.xix[o];
        ps.xiy[k] = old.xiy[o];
        ps.xiz[k] = old.xiz[o];
        ps.state[k] = old.state[o];
      }
    }
  }

  build_pair_derived(ps, s.p, s.neighbors.part_cut);
}

}  // namespace

void rebuild_neighbors(SimulationState& s, bool allow_sort) {
  NeighborState& nb = s.neighbors;
  if (allow_sort && nb.sort_every_builds > 0 && nb.builds % nb.sort_every_builds == 0) spatial_sort(s);
  const std::size_t n = s.p.size();
  PairStore old = std::move(s.pairs);
  s.pairs = PairStore{};
  if (n > 0) {
    const CellGrid g = bin_points(s.p.x.data(), s.p.y.data(), s.p.z.data(), n, 2.0 * nb.max_radius + nb.skin,
                                  nb.cell_of, nb.cell_start, nb.cell_items);
    build_pairs(s, g, old);
  } else {
    s.pairs.i_begin.assign(1, 0);
    s.pairs.j_begin.assign(1, 0);
  }
  build_wall_candidates(s);
  nb.x0 = s.p.x;
  nb.y0 = s.p.y;
  nb.z0 = s.p.z;
  for (std::size_t w = 0; w < s.walls.size(); ++w) s.walls.point_at_rebuild[w] = s.walls.point[w];
  nb.max_disp2 = 0.0;
  nb.travel = 0.0;
  nb.growth = 0.0;
  nb.epoch_step = s.step;
  nb.active_all = false;
  nb.rebuild_requested = false;
  ++nb.builds;
}

void refresh_neighbors_stage(SimulationState& s) {
  NeighborState& nb = s.neighbors;
  double wall_disp = 0.0;
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = s.walls.point[w][a] - s.walls.point_at_rebuild[w][a];
      d2 += d * d;
    }
    wall_disp = std::max(wall_disp, std::sqrt(d2));
  }
  const double half = 0.5 * nb.skin;
  const double moved = nb.travel + (std::sqrt(nb.max_disp2) + nb.growth);  // bound since the build (active_pairs.h)
  if (nb.rebuild_requested || moved > half || wall_disp > half) rebuild_neighbors(s, true);
  refresh_active_pairs(s);
}

}  // namespace voidspan::dem
