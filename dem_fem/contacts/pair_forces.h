// Sphere-sphere contact stages: "pair_forces" evaluates every pair of the Verlet half
// list (parallel over i, i-side sums kept in registers and written once, j-side results
// stored per pair) and "pair_gather" adds the j-side results to each sphere in the fixed
// j_pairs order. Together they give bitwise the same forces for any thread count.
#pragma once

#include "dem_fem/scene/stage_list.h"

namespace voidspan::dem {

struct MaterialTable;

/// Picks the pair-force kernel instantiation for the scene, once, at build time.
StageFn select_pair_forces_stage(const MaterialTable& m, bool ledger);
void pair_gather_stage(SimulationState& s);

}  // namespace voidspan::dem
