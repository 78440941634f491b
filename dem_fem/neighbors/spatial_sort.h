// Periodic spatial sort (fem-dem §3.10): free/fixed sphere ranges are re-ordered by
// cell, cells in Morton order, so that neighbours are close in memory; every
// per-particle array and the contact history (pair and wall stores) are permuted
// consistently. Clusters are sorted by centroid and their members move with them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dem_fem/store/particle_store.h"

namespace voidspan::dem {

struct SimulationState;

void spatial_sort(SimulationState& s);

/// Registers the remaps of the core sphere-keyed stores (particles, pairs, wall
/// contacts), at build; a body type whose store refers to spheres adds its own.
void register_core_sphere_keyed(SimulationState& s);

/// Applies `order` (new index -> old index; may drop spheres) to every sphere-keyed
/// store (SimulationState::sphere_keyed); pairs and contacts of dropped spheres vanish.
/// `order` must leave cluster members in place. Ranges are not touched.
void apply_sphere_order(SimulationState& s, const std::vector<std::uint32_t>& order);

/// New body order: `spheres[r]` lists the old indices of the non-member spheres that
/// form range r, in their new order; `clusters` the old cluster indices in their new
/// order. Either may drop bodies (a dropped cluster takes its members along). Member
/// spheres follow their clusters; the cluster store, the ranges and every history are
/// re-indexed.
void apply_body_order(SimulationState& s, const std::array<std::vector<std::uint32_t>, SphereRanges::kMembers>& spheres,
                      const std::vector<std::uint32_t>& clusters);

}  // namespace voidspan::dem
