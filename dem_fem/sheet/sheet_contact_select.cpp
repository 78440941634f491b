#include "dem_fem/sheet/sheet_contact_select.h"

#include <algorithm>

namespace voidspan::dem {

using namespace scv;

namespace {

V3 old_point(const SheetContactStore& s, std::uint32_t o) { return {s.qx[o], s.qy[o], s.qz[o]}; }
V3 old_normal(const SheetContactStore& s, std::uint32_t o) { return {s.nx[o], s.ny[o], s.nz[o]}; }

/// Nearest unused previous slot of candidate c's sheet accepted by `ok`, or kNoSlot.
template <class Ok>
std::uint32_t nearest_slot(const SheetCandidate& c, const SheetContactStore& old, std::uint32_t o0, std::uint32_t o1,
                           const std::uint8_t* used, Ok&& ok) {
  std::uint32_t best = kNoSlot;
  double best_d2 = 0.0;
  for (std::uint32_t o = o0; o < o1; ++o) {
    if (used[o - o0] || old.sheet[o] != c.sheet || !ok(o)) continue;
    const double d2 = norm2(old_point(old, o) - c.q);
    if (best == kNoSlot || d2 < best_d2) {
      best = o;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace

std::uint32_t select_sheet_contacts(SheetCandidate* c, std::uint32_t m, double tol_rel) {
  if (m == 0) return 0;
  // 1. One candidate per feature: an edge or node found from several triangles is
  //    bitwise the same candidate (canonical evaluation), the lowest triangle is kept.
  std::sort(c, c + m, [](const SheetCandidate& a, const SheetCandidate& b) {
    if (a.feature != b.feature) return a.feature < b.feature;
    if (a.d != b.d) return a.d < b.d;
    return a.tri < b.tri;
  });
  std::uint32_t u = 1;
  for (std::uint32_t j = 1; j < m; ++j)
    if (c[j].feature != c[u - 1].feature) c[u++] = c[j];
  // 2. Nearest first, per sheet (feature ids are unique now: a total order).
  std::sort(c, c + u, [](const SheetCandidate& a, const SheetCandidate& b) {
    if (a.sheet != b.sheet) return a.sheet < b.sheet;
    if (a.d != b.d) return a.d < b.d;
    return a.feature < b.feature;
  });
  // 3. Shadow filter: Q_j on or behind the tangent plane of a kept contact i, as seen
  //    from the particle, is the same contact seen through a neighbour (flat sheet:
  //    equality; convex ridge: behind); a concave fold keeps both.
  std::uint32_t kept = 0, group = 0;
  for (std::uint32_t j = 0; j < u; ++j) {
    if (j > 0 && c[j].sheet != c[j - 1].sheet) group = kept;
    bool shadowed = false;
    for (std::uint32_t i = group; i < kept && !shadowed; ++i) {
      const double tol = tol_rel * (c[i].d + c[i].un);  // d + U_n = R + e/2
      shadowed = c[j].d * dot(c[i].n, c[j].n) >= c[i].d - tol;
    }
    if (!shadowed) c[kept++] = c[j];
  }
  return kept;
}

void match_sheet_slots(const SheetCandidate* c, std::uint32_t m, const SheetContactStore& old, std::uint32_t o0,
                       std::uint32_t o1, const SheetTopology& topo, double match_radius, std::uint32_t* match,
                       std::uint8_t* used, std::uint8_t* by_feature) {
  for (std::uint32_t j = 0; j < m; ++j) {
    match[j] = kNoSlot;
    by_feature[j] = 0;
  }
  if (o0 == o1) return;
  for (std::uint32_t j = 0; j < m; ++j)
    for (std::uint32_t o = o0; o < o1; ++o)
      if (!used[o - o0] && old.feature[o] == c[j].feature) {
        match[j] = o;
        used[o - o0] = 1;
        by_feature[j] = 1;
        break;
      }
  for (std::uint32_t j = 0; j < m; ++j) {
    if (match[j] != kNoSlot) continue;
    const std::uint32_t o =
        nearest_slot(c[j], old, o0, o1, used, [&](std::uint32_t k) { return topo.features_share_node(old.feature[k], c[j].feature); });
    if (o != kNoSlot) {
      match[j] = o;
      used[o - o0] = 1;
    }
  }
  const double r2 = match_radius * match_radius;
  for (std::uint32_t j = 0; j < m; ++j) {
    if (match[j] != kNoSlot) continue;
    const std::uint32_t o = nearest_slot(c[j], old, o0, o1, used, [](std::uint32_t) { return true; });
    if (o != kNoSlot && norm2(old_point(old, o) - c[j].q) < r2) {
      match[j] = o;
      used[o - o0] = 1;
    }
  }
}

int held_face_side(const SheetContactStore& old, std::uint32_t o0, std::uint32_t o1, const SheetTopology& topo,
                   std::uint32_t t, V3 nt, V3 centre) {
  const std::uint32_t f = topo.face_feature(t), sheet = topo.tri_sheet[t];
  std::uint32_t best = kNoSlot;
  double best_d2 = 0.0;
  for (std::uint32_t o = o0; o < o1; ++o) {
    if (old.feature[o] == f) return dot(old_normal(old, o), nt) >= 0.0 ? 1 : -1;
    if (old.sheet[o] != sheet || !topo.features_share_node(old.feature[o], f)) continue;
    const double d2 = norm2(old_point(old, o) - centre);
    if (best == kNoSlot || d2 < best_d2) {
      best = o;
      best_d2 = d2;
    }
  }
  if (best == kNoSlot) return 0;
  return dot(old_normal(old, best), nt) >= 0.0 ? 1 : -1;
}

}  // namespace voidspan::dem
