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
/// Stage "walls_move" (present when a wall is not fixed): stress-controlled walls first
/// set their velocity from the last step's force (servo_walls), then every wall moves
/// by velocity * dt.
void walls_move_stage(SimulationState& s);
/// Measured normal stress of every wall (WallStore::stress) and, for stress control,
/// the velocity along the normal that closes `gain` of the force error per step: the
/// wall's contacts' summed k_n is the stiffness it is assumed to push against, which
/// bounds the step from above (the packing behind them is softer), so the stress
/// approaches the target from one side. Capped at max_speed; a wall without contact
/// closes in at the cap. Stress is -F.n / A, compression positive.
void servo_walls(SimulationState& s);

}  // namespace voidspan::dem
