// Sphere-sphere contact phases of the fused sphere stage (core/sphere_pipeline.h):
// "pair_forces" evaluates the pairs of the Verlet half list of one scatter block
// (pair_store.h): j-side results are added directly when j is in the same block and
// left in the pair's cross slot otherwise; "pair_gather" adds the cross-block results
// to each sphere of a block in ascending pair order. Together they give bitwise the
// same forces for any thread count.
#pragma once

#include "dem_fem/core/block_phase.h"

namespace voidspan::dem {

struct MaterialTable;

/// Picks the pair-force kernel instantiation for the scene, once, at build time.
BlockPhase select_pair_phase(const MaterialTable& m, bool ledger);
BlockPhase pair_gather_phase();

}  // namespace voidspan::dem
