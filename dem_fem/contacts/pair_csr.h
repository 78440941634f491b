// CSR offsets of the pair store, derived from the (i, j) lists: i_begin (pairs sorted
// by i) and the j-side gather list (pair indices ascending within each j).
#pragma once

#include <cstddef>

#include "dem_fem/contacts/pair_store.h"

namespace voidspan::dem {

void build_i_offsets(PairStore& ps, std::size_t spheres);
void build_j_side(PairStore& ps, std::size_t spheres);

}  // namespace voidspan::dem
