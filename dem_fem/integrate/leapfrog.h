// Centred-difference (leapfrog) integration of free spheres (fem-dem §3.3):
//   v^{n+1/2} = v^{n-1/2} + dt (F^n / m + g),  x^{n+1} = x^n + dt v^{n+1/2},
// with Cundall local damping F_i <- F_i - alpha |F_i| sign(v_i) per component (§3.4)
// and, for spheres, w^{n+1/2} = w^{n-1/2} + dt T / I. Each mobility range has its own
// loop (blocked DOFs are not integrated at all, fixed spheres are not visited).
// The same loop tracks the largest displacement since the Verlet build and whether a
// sphere left the domain, so neither needs a pass of its own.
#pragma once

#include "dem_fem/core/block_phase.h"
#include "dem_fem/core/stage_list.h"

namespace voidspan::dem {

/// The sphere-integration phase of the fused sphere stage (core/sphere_pipeline.h).
BlockPhase select_sphere_integrate_phase(bool local_damping, bool ledger);

/// Stage "check_finite": fails the step (NonFiniteFailure naming step and sphere ids)
/// when a force or torque was NaN/Inf. The spheres were integrated with it already (the
/// fused sphere stage integrates each block as soon as its forces are complete), so the
/// stores hold a broken state: run() rewinds to the step before (scene/run.cpp).
void check_finite_stage(SimulationState& s);

}  // namespace voidspan::dem
