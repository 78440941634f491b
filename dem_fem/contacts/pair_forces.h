// Sphere-sphere contact stages: "pair_forces" evaluates every pair of the Verlet half
// list, parallel over fixed scatter blocks of spheres (pair_store.h): j-side results are
// added directly when j is in the same block and left in the pair's cross slot otherwise;
// "pair_gather" adds the cross-block results to each sphere in ascending pair order. Together they give bitwise the same forces for any thread count.
#pragma once

#include "dem_fem/scene/stage_list.h"

namespace voidspan::dem {

struct MaterialTable;

/// Picks the pair-force kernel instantiation for the scene, once, at build time.
StageFn select_pair_forces_stage(const MaterialTable& m, bool ledger);
void pair_gather_stage(SimulationState& s);

}  // namespace voidspan::dem
