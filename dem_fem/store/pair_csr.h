// CSR offsets of the pair store, derived from the (i, j) lists: i_begin (pairs sorted
// by i), the cross-block slots and the j-side gather list (each j's slots in pair order).
#pragma once

#include <cstddef>

#include "dem_fem/store/pair_store.h"
#include "dem_fem/store/particle_store.h"

namespace voidspan::dem {

void build_i_offsets(PairStore& ps, std::size_t spheres);
/// part_cut: the two-part cut of the sphere order (NeighborState::part_cut, 0 if none).
void build_j_side(PairStore& ps, std::size_t spheres, std::uint32_t part_cut);
/// Everything derived from the (i, j) lists: both CSRs and the cross-block slots.
void build_pair_derived(PairStore& ps, const ParticleStore& p, std::uint32_t part_cut);

}  // namespace voidspan::dem
