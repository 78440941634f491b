// Experiment (docs/dem-engine.md, "More than two threads"): the two-part sphere order
// (neighbors/spatial_sort.cpp) generalised to k parts by recursive bisection, each cut
// a plane across the longest extent of its part at the scatter-block boundary at or
// below the proportional point. Inside part p the spheres within reach of a lower part
// lead (the layer lower threads read, completed last), those within reach only of a
// higher part close it (the layer run first), the rest keep their order between them.
// Applied to free-sphere beds only; the engine is not changed by it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "dem_fem/core/simulation_state.h"
#include "dem_fem/neighbors/active_pairs.h"
#include "dem_fem/neighbors/spatial_sort.h"
#include "dem_fem/neighbors/verlet_build.h"
#include "thread_split_stats.h"

namespace voidspan::bench {

struct Part {
  std::vector<std::uint32_t> idx;  // old sphere indices, in their present order
  std::array<double, 3> lo, hi;    // the region the cut planes leave it
};

inline void bisect(const dem::SimulationState& s, std::vector<std::uint32_t> idx, std::size_t first, int parts,
                   const Part& region, std::vector<Part>& out) {
  const std::array<const std::vector<double>*, 3> c{&s.p.x, &s.p.y, &s.p.z};
  const std::size_t m = idx.size();
  const std::size_t cut = (first + m * static_cast<std::size_t>(parts / 2) / static_cast<std::size_t>(parts)) /
                          dem::kScatterBlock * dem::kScatterBlock;
  if (parts == 1 || cut <= first || cut >= first + m) {
    out.push_back({std::move(idx), region.lo, region.hi});
    return;
  }
  std::size_t axis = 0;
  double best = -1.0;
  for (std::size_t a = 0; a < 3; ++a) {
    const auto [l, h] = std::minmax_element(idx.begin(), idx.end(), [&](std::uint32_t u, std::uint32_t v) {
      return (*c[a])[u] < (*c[a])[v];
    });
    if ((*c[a])[*h] - (*c[a])[*l] > best) {
      best = (*c[a])[*h] - (*c[a])[*l];
      axis = a;
    }
  }
  const std::vector<double>& x = *c[axis];
  const auto less = [&](std::uint32_t u, std::uint32_t v) { return x[u] != x[v] ? x[u] < x[v] : u < v; };
  std::vector<std::uint32_t> by_x(idx);
  std::nth_element(by_x.begin(), by_x.begin() + static_cast<long>(cut - first), by_x.end(), less);
  const std::uint32_t pivot = by_x[cut - first];
  std::vector<std::uint32_t> low, high;
  for (std::uint32_t u : idx) (less(u, pivot) ? low : high).push_back(u);
  Part lo_region = region, hi_region = region;
  lo_region.hi[axis] = hi_region.lo[axis] = x[pivot];
  bisect(s, std::move(low), first, parts / 2, lo_region, out);
  bisect(s, std::move(high), cut, parts - parts / 2, hi_region, out);
}

/// Re-orders the spheres of a free-sphere bed into k parts (see above) and rebuilds the
/// lists; returns the parts' first spheres (k + 1 entries, block boundaries).
inline std::vector<std::size_t> apply_kpart_order(dem::SimulationState& s, int k) {
  const std::size_t n = s.p.size();
  std::vector<std::uint32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0u);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<Part> parts;
  bisect(s, idx, 0, k, Part{{}, {-kInf, -kInf, -kInf}, {kInf, kInf, kInf}}, parts);
  const auto dist2 = [&](std::uint32_t u, const Part& q) {
    const std::array<double, 3> x{s.p.x[u], s.p.y[u], s.p.z[u]};
    double d2 = 0.0;
    for (std::size_t a = 0; a < 3; ++a) {
      const double d = std::max({q.lo[a] - x[a], 0.0, x[a] - q.hi[a]});
      d2 += d * d;
    }
    return d2;
  };
  std::vector<std::uint32_t> order;
  std::vector<std::size_t> first{0};
  for (std::size_t p = 0; p < parts.size(); ++p) {
    std::vector<std::uint32_t> in, rest, out;
    for (std::uint32_t u : parts[p].idx) {
      const double r = s.p.radius[u] + s.neighbors.max_radius + s.neighbors.skin;
      bool near_lower = false, near_higher = false;
      for (std::size_t q = 0; q < parts.size(); ++q)
        if (q != p && dist2(u, parts[q]) < r * r) (q < p ? near_lower : near_higher) = true;
      (near_lower ? in : near_higher ? out : rest).push_back(u);
    }
    for (const auto* piece : {&in, &rest, &out}) order.insert(order.end(), piece->begin(), piece->end());
    first.push_back(order.size());
  }
  dem::apply_sphere_order(s, order);
  s.neighbors.sort_every_builds = 0;  // keep this order for the statistics
  dem::rebuild_neighbors(s, false);
  dem::refresh_active_pairs(s);
  return first;
}

/// Thread t of nt takes parts [t k / nt, (t + 1) k / nt) of a k-part order.
inline BlockSplit part_split(const std::vector<std::size_t>& first) {
  return [first](int t, int nt) {
    const std::size_t k = first.size() - 1;
    const auto at = [&](int u) { return first[static_cast<std::size_t>(u) * k / static_cast<std::size_t>(nt)] / dem::kScatterBlock; };
    const std::size_t last = t + 1 == nt ? (first.back() + dem::kScatterBlock - 1) / dem::kScatterBlock : at(t + 1);
    return std::pair<std::size_t, std::size_t>{at(t), last};
  };
}

}  // namespace voidspan::bench
