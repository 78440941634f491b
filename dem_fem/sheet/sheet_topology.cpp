#include "dem_fem/sheet/sheet_topology.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace voidspan::dem {

SheetTopology build_sheet_topology(std::span<const std::array<std::uint32_t, 3>> tri,
                                   std::span<const std::uint32_t> tri_sheet, std::uint32_t n_nodes) {
  if (tri.size() != tri_sheet.size())
    throw std::invalid_argument("sheet topology: " + std::to_string(tri.size()) + " triangles but " +
                                std::to_string(tri_sheet.size()) + " sheet indices");
  if (tri.size() >= kNoTriangle) throw std::invalid_argument("sheet topology: too many triangles");
  SheetTopology t;
  t.n_nodes = n_nodes;
  t.tri.assign(tri.begin(), tri.end());
  t.tri_sheet.assign(tri_sheet.begin(), tri_sheet.end());
  const std::size_t nt = tri.size();
  for (std::size_t k = 0; k < nt; ++k) {
    const auto& v = tri[k];
    for (int i = 0; i < 3; ++i)
      if (v[i] >= n_nodes)
        throw std::invalid_argument("sheet topology: triangle " + std::to_string(k) + " has node " +
                                    std::to_string(v[i]) + " >= " + std::to_string(n_nodes));
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      throw std::invalid_argument("sheet topology: triangle " + std::to_string(k) + " repeats a node");
  }

  // Edges: sort the 3 T half-edges by (sorted node pair, triangle, local edge); equal
  // pairs are one global edge, numbered in ascending pair order (deterministic).
  struct Half {
    std::uint64_t key;
    std::uint32_t tri, local;
  };
  std::vector<Half> h(3 * nt);
  for (std::size_t k = 0; k < nt; ++k)
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t a = tri[k][i], b = tri[k][(i + 1) % 3];
      const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
      h[3 * k + i] = {lo << 32 | hi, static_cast<std::uint32_t>(k), i};
    }
  std::sort(h.begin(), h.end(), [](const Half& a, const Half& b) {
    return a.key != b.key ? a.key < b.key : (a.tri != b.tri ? a.tri < b.tri : a.local < b.local);
  });
  t.tri_edge.assign(nt, {0, 0, 0});
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i;
    while (j < h.size() && h[j].key == h[i].key) ++j;
    if (j - i > 2)
      throw std::invalid_argument("sheet topology: edge (" + std::to_string(h[i].key >> 32) + ", " +
                                  std::to_string(h[i].key & 0xffffffffu) + ") is shared by " +
                                  std::to_string(j - i) + " triangles (non-manifold)");
    const auto e = static_cast<std::uint32_t>(t.edge_nodes.size());
    t.edge_nodes.push_back({static_cast<std::uint32_t>(h[i].key >> 32), static_cast<std::uint32_t>(h[i].key)});
    t.edge_tri.push_back({h[i].tri, j - i == 2 ? h[i + 1].tri : kNoTriangle});
    for (std::size_t k = i; k < j; ++k) t.tri_edge[h[k].tri][h[k].local] = e;
    if (j - i == 2 && tri_sheet[h[i].tri] != tri_sheet[h[i + 1].tri])
      throw std::invalid_argument("sheet topology: triangles " + std::to_string(h[i].tri) + " and " +
                                  std::to_string(h[i + 1].tri) + " of different sheets share an edge");
    i = j;
  }

  // Node -> triangles (counting sort, ascending triangles) and the node's sheet.
  t.node_tri_begin.assign(std::size_t{n_nodes} + 1, 0);
  for (const auto& v : tri)
    for (std::uint32_t n : v) ++t.node_tri_begin[n + 1];
  for (std::uint32_t v = 0; v < n_nodes; ++v) t.node_tri_begin[v + 1] += t.node_tri_begin[v];
  t.node_tri.resize(3 * nt);
  std::vector<std::uint32_t> fill(t.node_tri_begin.begin(), t.node_tri_begin.end() - 1);
  for (std::size_t k = 0; k < nt; ++k)
    for (std::uint32_t n : tri[k]) t.node_tri[fill[n]++] = static_cast<std::uint32_t>(k);
  t.node_sheet.assign(n_nodes, 0);
  for (std::uint32_t v = 0; v < n_nodes; ++v) {
    const std::uint32_t b = t.node_tri_begin[v], e = t.node_tri_begin[v + 1];
    if (b == e) continue;
    t.node_sheet[v] = tri_sheet[t.node_tri[b]];
    for (std::uint32_t k = b + 1; k < e; ++k)
      if (tri_sheet[t.node_tri[k]] != t.node_sheet[v])
        throw std::invalid_argument("sheet topology: node " + std::to_string(v) +
                                    " belongs to triangles of two sheets");
  }
  return t;
}

}  // namespace voidspan::dem
