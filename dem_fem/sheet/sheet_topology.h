// Topology of the sheet triangles for the particle-sheet contact (fem-dem §2.3, §2.6):
// global edges (sorted node pairs) with their adjacent triangles, node -> triangle
// adjacency, and one global id per contact feature (face, edge cylinder, node sphere).
// Built once per mesh (the connectivity of a membrane never changes).
//
// Feature ids are dense: faces [0, T), edges [T, T + E), nodes [T + E, T + E + N).
// Two features are adjacent for the matching of §2.6 when they share at least one node
// (face A -> shared edge -> face B, face -> node -> any face around the node): that test
// on the <= 3 nodes of each feature *is* the feature adjacency, so no table is stored.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace voidspan::dem {

inline constexpr std::uint32_t kNoTriangle = 0xffffffffu;

enum class SheetFeatureKind : std::uint8_t { kFace = 0, kEdge = 1, kNode = 2 };

struct SheetTopology {
  std::uint32_t n_nodes = 0;
  /// Node indices per triangle; the winding (x1 - x0) x (x2 - x0) gives the reference
  /// normal +n, whose side is the sheet's upper face (delta_upper).
  std::vector<std::array<std::uint32_t, 3>> tri;
  std::vector<std::uint32_t> tri_sheet;                   ///< sheet index per triangle
  std::vector<std::array<std::uint32_t, 2>> edge_nodes;   ///< node pair, [0] < [1]
  std::vector<std::array<std::uint32_t, 2>> edge_tri;     ///< adjacent triangles, [1] = kNoTriangle on a border
  std::vector<std::array<std::uint32_t, 3>> tri_edge;     ///< edge k joins tri nodes k and (k + 1) % 3
  std::vector<std::uint32_t> node_tri_begin, node_tri;    ///< triangles of node v (ascending): CSR
  std::vector<std::uint32_t> node_sheet;                  ///< sheet of each node

  std::uint32_t n_tris() const { return static_cast<std::uint32_t>(tri.size()); }
  std::uint32_t n_edges() const { return static_cast<std::uint32_t>(edge_nodes.size()); }
  std::uint32_t n_features() const { return n_tris() + n_edges() + n_nodes; }

  std::uint32_t face_feature(std::uint32_t t) const { return t; }
  std::uint32_t edge_feature(std::uint32_t e) const { return n_tris() + e; }
  std::uint32_t node_feature(std::uint32_t v) const { return n_tris() + n_edges() + v; }

  SheetFeatureKind kind(std::uint32_t f) const {
    return f < n_tris() ? SheetFeatureKind::kFace
                        : (f < n_tris() + n_edges() ? SheetFeatureKind::kEdge : SheetFeatureKind::kNode);
  }
  /// Triangle, edge or node index of feature f.
  std::uint32_t index(std::uint32_t f) const {
    return f < n_tris() ? f : (f < n_tris() + n_edges() ? f - n_tris() : f - n_tris() - n_edges());
  }

  /// The nodes of feature f in their canonical order (face: triangle order; edge: the
  /// sorted pair; node: itself), which is also the order of the stored contact weights.
  /// Returns their number (3, 2 or 1).
  int feature_nodes(std::uint32_t f, std::uint32_t out[3]) const {
    if (f < n_tris()) {
      out[0] = tri[f][0];
      out[1] = tri[f][1];
      out[2] = tri[f][2];
      return 3;
    }
    if (f < n_tris() + n_edges()) {
      out[0] = edge_nodes[f - n_tris()][0];
      out[1] = edge_nodes[f - n_tris()][1];
      return 2;
    }
    out[0] = f - n_tris() - n_edges();
    return 1;
  }

  /// §2.6 adjacency: f and g share at least one node (true for f == g).
  bool features_share_node(std::uint32_t f, std::uint32_t g) const {
    std::uint32_t a[3], b[3];
    const int na = feature_nodes(f, a), nb = feature_nodes(g, b);
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j)
        if (a[i] == b[j]) return true;
    return false;
  }

  std::uint32_t feature_sheet(std::uint32_t f) const {
    if (f < n_tris()) return tri_sheet[f];
    if (f < n_tris() + n_edges()) return tri_sheet[edge_tri[f - n_tris()][0]];
    return node_sheet[f - n_tris() - n_edges()];
  }
};

/// Builds the topology. Throws std::invalid_argument on an index out of range, a
/// triangle with a repeated node, an edge shared by more than two triangles, or a node
/// used by triangles of two different sheets (sheets are separate bodies for contact:
/// §2.6 keys the history by sheet). Unreferenced nodes are allowed (their node feature
/// simply never occurs).
SheetTopology build_sheet_topology(std::span<const std::array<std::uint32_t, 3>> tri,
                                   std::span<const std::uint32_t> tri_sheet, std::uint32_t n_nodes);

}  // namespace voidspan::dem
