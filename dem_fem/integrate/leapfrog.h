// Centred-difference (leapfrog) integration of free spheres (fem-dem §3.3):
//   v^{n+1/2} = v^{n-1/2} + dt (F^n / m + g),  x^{n+1} = x^n + dt v^{n+1/2},
// with Cundall local damping F_i <- F_i - alpha |F_i| sign(v_i) per component (§3.4)
// and, for spheres, w^{n+1/2} = w^{n-1/2} + dt T / I. Each mobility range has its own
// loop (blocked DOFs are not integrated at all, fixed spheres are not visited).
// The same loop tracks the largest displacement since the Verlet build and whether a
// sphere left the domain, so neither needs a pass of its own.
#pragma once

#include "dem_fem/scene/stage_list.h"

namespace voidspan::dem {

StageFn select_sphere_integrate_stage(bool local_damping, bool ledger);

/// Stage "check_finite": fails the step (SimulationFailure naming step and sphere ids)
/// when a force or torque is NaN/Inf, before integration, so the stores still hold
/// the last good positions and velocities.
void check_finite_stage(SimulationState& s);

}  // namespace voidspan::dem
