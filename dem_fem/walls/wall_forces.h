// Wall stages: "walls_move" advances prescribed-velocity planes, "wall_forces" applies
// the Cundall-Strack law between planes and spheres (the plane is side a, the sphere
// side b; m_eff = m of the sphere, as LAMMPS wall/gran) and sums the reaction per wall
// in contact order (deterministic).
#pragma once

#include "dem_fem/core/block_phase.h"
#include "dem_fem/core/stage_list.h"

namespace voidspan::dem {

struct MaterialTable;

/// The wall-contact phase of the fused sphere stage (core/sphere_pipeline.h).
BlockPhase select_wall_phase(const MaterialTable& m, bool ledger);
void walls_move_stage(SimulationState& s);

}  // namespace voidspan::dem
