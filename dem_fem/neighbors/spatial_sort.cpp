#include "dem_fem/neighbors/spatial_sort.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "dem_fem/model/cell_grid.h"
#include "dem_fem/model/permute.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {


/// Spreads the low 21 bits of v to every third bit (Morton interleave).
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

/// Re-keys pairs to new indices (i < j kept by swapping; the history is the
/// displacement of j relative to i, so a swap negates it) and re-sorts them.
void remap_pairs(PairStore& ps, const std::vector<std::uint32_t>& inv) {
  const std::size_t n = ps.size();
  std::vector<std::uint64_t> key(n);
  std::vector<std::uint32_t> idx;
  idx.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::uint32_t a = inv[ps.i[k]], b = inv[ps.j[k]];
    if (a == kDroppedSphere || b == kDroppedSphere) continue;
    if (a > b) {
      std::swap(a, b);
      ps.xix[k] = -ps.xix[k];
      ps.xiy[k] = -ps.xiy[k];
      ps.xiz[k] = -ps.xiz[k];
    }
    ps.i[k] = a;
    ps.j[k] = b;
    key[k] = (static_cast<std::uint64_t>(a) << 32) | b;
    idx.push_back(static_cast<std::uint32_t>(k));
  }
  std::sort(idx.begin(), idx.end(), [&](std::uint32_t u, std::uint32_t v) { return key[u] < key[v]; });
  PairStore out;
  out.resize(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const std::uint32_t o = idx[k];
    out.i[k] = ps.i[o];
    out.j[k] = ps.j[o];
    out.xix[k] = ps.xix[o];
    out.xiy[k] = ps.xiy[o];
    out.xiz[k] = ps.xiz[o];
    out.state[k] = ps.state[o];
  }
  out.i_begin.swap(ps.i_begin);
  out.j_begin.swap(ps.j_begin);
  ps = std::move(out);
}

void remap_wall_contacts(WallContactStore& wc, const std::vector<std::uint32_t>& inv) {
  std::vector<std::uint32_t> idx;
  for (std::size_t k = 0; k < wc.size(); ++k) {
    if (inv[wc.p[k]] == kDroppedSphere) continue;
    wc.p[k] = inv[wc.p[k]];
    idx.push_back(static_cast<std::uint32_t>(k));
  }
  std::sort(idx.begin(), idx.end(), [&](std::uint32_t u, std::uint32_t v) {
    return wc.p[u] != wc.p[v] ? wc.p[u] < wc.p[v] : wc.w[u] < wc.w[v];
  });
  WallContactStore out;
  out.resize(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const std::uint32_t o = idx[k];
    out.p[k] = wc.p[o];
    out.w[k] = wc.w[o];
    out.xix[k] = wc.xix[o];
    out.xiy[k] = wc.xiy[o];
    out.xiz[k] = wc.xiz[o];
    out.state[k] = wc.state[o];
  }
  wc = std::move(out);
}

/// Re-orders a Morton-sorted run of spheres starting at global index `first` into two
/// parts split by a plane: the low side first, ending with its spheres within reach of
/// the plane, then the high side with its spheres within reach leading; each piece keeps
/// Morton order. Reach: `reach`, plus the item's own radius when `radius` is given. The part boundary
/// is a scatter-block boundary near the middle, where a 2-thread run splits when the
/// pair density is even (block_partition.h). Then the spheres one thread reads from the
/// other (the pair kernel's j side, always the higher index) are the leading layer: a
/// few contiguous cache lines per array instead of one in three lines of the other
/// thread's range, which a Morton cut scatters them over (on the 2-core VM a line moves
/// between cores in ~220 ns, and every such line is pulled back by the owner's next
/// integration). The order does not depend on the thread count, so results do not.
/// The items are spheres, or clusters of `per_item` member spheres each (positions:
/// their centroids); `first` is the global index of the range's first sphere, and the
/// cut must fall between two items.
std::uint32_t split_in_two(std::vector<std::uint32_t>& idx, std::size_t first, std::size_t per_item,
                           const std::array<const std::vector<double>*, 3>& coord, double reach,
                           const std::vector<double>* radius = nullptr) {
  const std::size_t m = idx.size() * per_item;
  if (m < 4 * kScatterBlock) return 0;
  // The low part's thread also evaluates the pairs across the cut and waits on the
  // other core's lines for them: it gets the block boundary at or below the middle.
  const std::size_t cut_global = (first + m / 2) / kScatterBlock * kScatterBlock;
  if (cut_global <= first || cut_global >= first + m || (cut_global - first) % per_item != 0) return 0;
  const std::size_t n_low = (cut_global - first) / per_item;
  // Cut across the longest extent: the smallest interface.
  int axis = 0;
  double best = -1.0;
  for (int a = 0; a < 3; ++a) {
    const auto [lo, hi] = std::minmax_element(idx.begin(), idx.end(), [&](std::uint32_t u, std::uint32_t v) {
      return (*coord[a])[u] < (*coord[a])[v];
    });
    const double ext = (*coord[a])[*hi] - (*coord[a])[*lo];
    if (ext > best) {
      best = ext;
      axis = a;
    }
  }
  const std::vector<double>& c = *coord[static_cast<std::size_t>(axis)];
  // The n_low-th smallest coordinate, ties broken by index: a strict, stable order.
  std::vector<std::uint32_t> by_c(idx);
  const auto less = [&](std::uint32_t u, std::uint32_t v) { return c[u] != c[v] ? c[u] < c[v] : u < v; };
  std::nth_element(by_c.begin(), by_c.begin() + static_cast<long>(n_low), by_c.end(), less);
  const std::uint32_t pivot = by_c[n_low];  // first sphere of the high side
  const double plane = c[pivot];
  // Low part: the rest, then its layer within reach of the plane; high part: its layer,
  // then the rest. The pairs across the cut join the two layers, so the low thread's
  // kernel reaches the other part from its last blocks only (sphere_pipeline.cpp runs
  // those first and the other thread never waits for it).
  std::vector<std::uint32_t> low, low_layer, layer, rest;
  low.reserve(n_low);
  for (std::uint32_t u : idx) {
    const double r = reach + (radius ? (*radius)[u] : 0.0);
    if (less(u, pivot)) (c[u] > plane - r ? low_layer : low).push_back(u);
    else if (c[u] < plane + r) layer.push_back(u);
    else rest.push_back(u);
  }
  idx = std::move(low);
  for (const auto* part : {&low_layer, &layer, &rest}) idx.insert(idx.end(), part->begin(), part->end());
  return static_cast<std::uint32_t>(cut_global);
}

}  // namespace

void register_core_sphere_keyed(SimulationState& s) {
  s.sphere_keyed.push_back({"particles", [](SimulationState& st, const std::vector<std::uint32_t>& order,
                                            const std::vector<std::uint32_t>&) {
                              gather_store(st.p, order);
                              gather_store(st.cold, order);
                            }});
  s.sphere_keyed.push_back({"pairs", [](SimulationState& st, const std::vector<std::uint32_t>&,
                                        const std::vector<std::uint32_t>& inv) { remap_pairs(st.pairs, inv); }});
  s.sphere_keyed.push_back({"wall_contacts", [](SimulationState& st, const std::vector<std::uint32_t>&,
                                                const std::vector<std::uint32_t>& inv) {
                              remap_wall_contacts(st.wall_contacts, inv);
                            }});
}

void apply_sphere_order(SimulationState& s, const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> inv(s.p.size(), kDroppedSphere);
  for (std::size_t k = 0; k < order.size(); ++k) inv[order[k]] = static_cast<std::uint32_t>(k);
  for (const SphereKeyedStore& k : s.sphere_keyed) k.remap(s, order, inv);
  // The Verlet reference positions x0 are per sphere too: the rebuild resets them.
  s.neighbors.rebuild_requested = true;
  s.neighbors.part_cut = 0;  // a new order has no cut unless the sort sets one
}

void apply_body_order(SimulationState& s, const std::array<std::vector<std::uint32_t>, SphereRanges::kMembers>& spheres,
                      const std::vector<std::uint32_t>& clusters) {
  std::vector<std::uint32_t> order;
  std::array<std::size_t, SphereRanges::kCount + 1> begin{};
  for (int r = 0; r < SphereRanges::kMembers; ++r) {
    begin[static_cast<std::size_t>(r)] = order.size();
    order.insert(order.end(), spheres[static_cast<std::size_t>(r)].begin(), spheres[static_cast<std::size_t>(r)].end());
  }
  begin[SphereRanges::kMembers] = order.size();
  ClusterStore& cs = s.clusters;
  if (cs.size() > 0) {
    std::vector<double> ox, oy, oz;
    std::vector<std::uint32_t> mb{static_cast<std::uint32_t>(order.size())};
    const std::size_t base = cs.member_begin[0];
    for (std::uint32_t c : clusters) {
      for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) {
        order.push_back(static_cast<std::uint32_t>(m));
        ox.push_back(cs.ox[m - base]);
        oy.push_back(cs.oy[m - base]);
        oz.push_back(cs.oz[m - base]);
      }
      mb.push_back(static_cast<std::uint32_t>(order.size()));
    }
    gather_store(cs, clusters);
    cs.ox.swap(ox);
    cs.oy.swap(oy);
    cs.oz.swap(oz);
    cs.member_begin.swap(mb);
  }
  begin[SphereRanges::kCount] = order.size();
  apply_sphere_order(s, order);
  for (std::size_t c = 0; c < cs.size(); ++c)
    for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) s.p.cluster[m] = static_cast<std::int32_t>(c);
  s.ranges.begin = begin;
}

void spatial_sort(SimulationState& s) {
  const std::size_t n = s.p.size();
  if (n < 2) return;
  auto& nb = s.neighbors;
  const CellGrid g = bin_points(s.p.x.data(), s.p.y.data(), s.p.z.data(), n, 2.0 * nb.max_radius + nb.skin,
                                nb.cell_of, nb.cell_start, nb.cell_items);
  // Cells in Morton (Z-curve) order: a run of consecutive indices is a compact blob
  // rather than a slab, so a scatter block of the pair kernel has ~2.3x fewer pairs
  // crossing to another block (12.7 % instead of 29.8 % on the 10k bed) and the j
  // spheres of a pair are mostly in cache. Clusters are sorted by their centroid and
  // their members follow them.
  const auto key = [&](double x, double y, double z) {
    const auto c = [&](double v, int a) { return static_cast<std::uint64_t>(g.coord(v, a)); };
    return spread3(c(x, 0)) | spread3(c(y, 1)) << 1 | spread3(c(z, 2)) << 2;
  };
  const auto sorted = [](std::size_t first, std::size_t last, const std::vector<std::uint64_t>& k) {
    std::vector<std::uint32_t> idx(last - first);
    std::iota(idx.begin(), idx.end(), static_cast<std::uint32_t>(first));
    std::stable_sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return k[a] < k[b]; });
    return idx;
  };
  std::vector<std::uint64_t> sphere_key(s.ranges.spheres_end());
  for (std::size_t k = 0; k < sphere_key.size(); ++k) sphere_key[k] = key(s.p.x[k], s.p.y[k], s.p.z[k]);
  std::array<std::vector<std::uint32_t>, SphereRanges::kMembers> spheres;
  for (int r = SphereRanges::kFree; r < SphereRanges::kMembers; ++r)
    spheres[static_cast<std::size_t>(r)] = sorted(s.ranges.first(r), s.ranges.last(r), sphere_key);
  // The free spheres, the bulk of a scene and the start of the index range, in two
  // parts (split_in_two); a pair (distance < R_i + R_j + skin) reaches a sphere of
  // radius R at most R + r_max + skin across the plane.
  std::uint32_t cut = split_in_two(spheres[SphereRanges::kFree], s.ranges.first(SphereRanges::kFree), 1,
                                   {&s.p.x, &s.p.y, &s.p.z}, nb.max_radius + nb.skin, &s.p.radius);
  const ClusterStore& cs = s.clusters;
  std::vector<std::uint64_t> cluster_key(cs.size());
  for (std::size_t c = 0; c < cs.size(); ++c) cluster_key[c] = key(cs.x[c], cs.y[c], cs.z[c]);
  std::vector<std::uint32_t> clusters = sorted(0, cs.size(), cluster_key);
  // A scene that is mostly clusters of one shape is cut between clusters instead: a
  // member reaches at most `extent` from its centroid, so a pair across the plane joins
  // centroids at most 2 extent + 2 r_max + skin apart.
  if (cut == 0 && cs.size() > 0 && 2 * cs.ox.size() >= s.p.size()) {
    const std::size_t per = cs.member_begin[1] - cs.member_begin[0];
    bool uniform = true;
    for (std::size_t c = 0; c < cs.size() && uniform; ++c) uniform = cs.member_begin[c + 1] - cs.member_begin[c] == per;
    double extent = 0.0;
    for (std::size_t k = 0; k < cs.ox.size(); ++k)
      extent = std::max(extent, std::sqrt(cs.ox[k] * cs.ox[k] + cs.oy[k] * cs.oy[k] + cs.oz[k] * cs.oz[k]));
    if (uniform)
      cut = split_in_two(clusters, s.ranges.first(SphereRanges::kMembers), per, {&cs.x, &cs.y, &cs.z},
                         2.0 * extent + 2.0 * nb.max_radius + nb.skin);
  }
  apply_body_order(s, spheres, clusters);
  nb.part_cut = cut;
}

}  // namespace voidspan::dem
