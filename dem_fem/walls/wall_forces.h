// Wall stages: "walls_move" advances prescribed-velocity planes, "wall_forces" applies
// the Cundall-Strack law between planes and spheres (the plane is side a, the sphere
// side b; m_eff = m of the sphere, as LAMMPS wall/gran) and sums the reaction per wall
// in contact order (deterministic).
#pragma once

#include "dem_fem/scene/stage_list.h"

namespace voidspan::dem {

struct MaterialTable;

StageFn select_wall_forces_stage(const MaterialTable& m, bool ledger);
void walls_move_stage(SimulationState& s);

}  // namespace voidspan::dem
