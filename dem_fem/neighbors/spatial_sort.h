// Periodic spatial sort (fem-dem §3.10): free/fixed sphere ranges are re-ordered by
// cell, cells in Morton order, so that neighbours are close in memory; every
// per-particle array and the contact history (pair and wall stores) are permuted
// consistently. Cluster members keep their place (their ranges are owned by the
// cluster store).
#pragma once

#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct SimulationState;

void spatial_sort(SimulationState& s);

/// Applies `order` (new index -> old index; may drop spheres) to the sphere stores
/// and remaps the pair and wall-contact histories; pairs of dropped spheres vanish.
/// `order` must leave cluster members in place. Ranges are not touched.
void apply_sphere_order(SimulationState& s, const std::vector<std::uint32_t>& order);

}  // namespace voidspan::dem
