// From the candidates of one sphere to its contacts (fem-dem §2.3) and from its
// contacts to its previous slots (§2.6). Both work in place on the sphere's own range
// of the candidate buffer, so they run in parallel over spheres without allocation.
#pragma once

#include <cstdint>

#include "dem_fem/sheet/sheet_contact_geometry.h"
#include "dem_fem/sheet/sheet_contact_store.h"
#include "dem_fem/sheet/sheet_topology.h"

namespace voidspan::dem {

inline constexpr std::uint32_t kNoSlot = 0xffffffffu;

/// §2.3 on candidates c[0 .. m) (all with U_n > 0): keeps one candidate per feature id
/// (smallest d, then lowest triangle), sorts by (sheet, d, feature) and applies the
/// shadow filter per sheet: j is dropped if an already kept i of the same sheet has
/// d_j (n_i.n_j) >= d_i - tol, tol = tol_rel (R + e/2). Returns the number kept, which
/// are moved to the front in that order (the slot order of the sphere).
std::uint32_t select_sheet_contacts(SheetCandidate* c, std::uint32_t m, double tol_rel);

/// §2.6 matching of the kept candidates c[0 .. m) to the sphere's previous slots
/// [o0, o1) of `old`, in three passes so that a weaker rule never takes a slot a
/// stronger one wants: (a) same feature; (b) an adjacent feature (shares a node), the
/// nearest previous contact point first; (c) the nearest previous contact point within
/// match_radius. Only slots of the candidate's own sheet qualify. match[j] receives the
/// old slot index or kNoSlot; used[o - o0] is set for every matched slot (it must be 0
/// on entry). by_feature[j] is set when the match is by the same feature.
void match_sheet_slots(const SheetCandidate* c, std::uint32_t m, const SheetContactStore& old, std::uint32_t o0,
                       std::uint32_t o1, const SheetTopology& topo, double match_radius, std::uint32_t* match,
                       std::uint8_t* used, std::uint8_t* by_feature);

/// §2.8 side held by a live contact for a face candidate of triangle t with unit normal
/// nt: the side of nt relative to the stored normal of the previous slot on this face,
/// else of the nearest previous slot of the same sheet on a feature sharing a node with
/// it (a consistent winding then gives the same side); 0 if there is none. Using the
/// stored normal rather than a stored sign also handles a sphere that legitimately went
/// round a free border: its edge contact's normal has turned with it.
int held_face_side(const SheetContactStore& old, std::uint32_t o0, std::uint32_t o1, const SheetTopology& topo,
                   std::uint32_t t, scv::V3 nt, scv::V3 centre);

}  // namespace voidspan::dem
