// Broad phase of the particle-sheet contact (fem-dem §2.2): a Verlet-style list of
// (sphere, triangle) candidate pairs, found through a uniform cell grid over the
// triangle boxes (no all-pairs loop), and kept until the motion since the build could
// let an unlisted pair touch.
//
// Listing rule: (s, t) is a candidate iff the distance from c_s to the triangle is at most
// R_s + e/2 + skin (tested after the cheaper necessary test: the sphere (c_s, R_s)
// overlaps the axis-aligned box of t's nodes inflated by e/2 + skin). An unlisted pair is
// therefore farther apart than R_s + e/2 + skin. The box alone lists more pairs (the box
// of a flat triangle spans R_s + e/2 + skin to the side, the exact rule only about
// sqrt(2 R_s skin) around a resting contact), and the narrow phase tests every listed
// pair at every step: on the paper's scene the contact stage took a third less time.
// Rebuild criterion: the list stays valid while
//     max_s (|c_s - c_s,build| + max(0, R_s - R_s,build)) + max_i |x_i - x_i,build| <= skin,
// because the distance from a sphere to a triangle drops by at most its own displacement
// plus the largest node displacement (a triangle point is a convex combination of its
// nodes), and a radius growth eats into the margin directly. This is the usual "each
// moved less than half the skin" rule without its factor of two when only one side moves.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dem_fem/sheet/sheet_contact_views.h"
#include "dem_fem/sheet/sheet_topology.h"

namespace voidspan::dem {

struct SheetBroadPhase {
  double skin = 0.0;     ///< [m]
  bool built = false;
  std::uint64_t builds = 0;
  /// The candidate list: spheres with at least one candidate (ascending) and, for
  /// sphere[k], the triangles tri[begin[k] .. begin[k + 1]] (ascending).
  std::vector<std::uint32_t> sphere, begin, tri;
  /// State at the build, for the rebuild criterion.
  std::vector<double> sx0, sy0, sz0, sr0, nx0, ny0, nz0;
  /// Grid scratch (kept to avoid reallocation).
  std::vector<double> box;  ///< 6 per triangle: lo x, y, z, hi x, y, z
  std::vector<std::uint32_t> cell_start, cell_tri, count;
  double lo[3] = {0, 0, 0};
  double inv_h = 1.0;
  int n[3] = {1, 1, 1};

  std::size_t n_pairs() const { return tri.size(); }
};

/// Box of triangle t's nodes inflated by e/2 + skin (the sphere radius is added by the test).
void sheet_triangle_box(const SheetTopology& topo, const SheetNodesView& nodes, std::span<const SheetProps> sheets,
                        std::uint32_t t, double skin, double box[6]);

/// The listing rule: the ball (c, r) overlaps the box (Euclidean distance to it <= r).
inline bool sphere_in_sheet_box(const double box[6], scv::V3 c, double r) {
  const double p[3] = {c.x, c.y, c.z};
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double e = p[a] < box[a] ? box[a] - p[a] : (p[a] > box[3 + a] ? p[a] - box[3 + a] : 0.0);
    d2 += e * e;
  }
  return d2 <= r * r;
}

/// Builds the list (OpenMP over spheres; the result does not depend on the thread count).
void build_sheet_broad_phase(SheetBroadPhase& bp, const SheetTopology& topo, const SheetNodesView& nodes,
                             std::span<const SheetProps> sheets, const SheetSpheresView& spheres, double skin);

/// True while the rebuild criterion above holds (and the counts match the build).
bool sheet_broad_phase_valid(const SheetBroadPhase& bp, const SheetNodesView& nodes, const SheetSpheresView& spheres);

/// Rebuilds when not built or no longer valid, or when `skin` changed; returns true if it did.
bool refresh_sheet_broad_phase(SheetBroadPhase& bp, const SheetTopology& topo, const SheetNodesView& nodes,
                               std::span<const SheetProps> sheets, const SheetSpheresView& spheres, double skin);

}  // namespace voidspan::dem
