// Stage "domain": spheres outside the domain box are handled by the leave policy
// (error: SimulationFailure naming step and ids; warn: one warning per sphere;
// remove: the sphere, or the whole cluster it belongs to, is taken out of the stores).
// The integrators flag leaving in their own loops, so this stage costs nothing until a
// sphere actually leaves.
#pragma once

namespace voidspan::dem {

struct SimulationState;

void domain_check_stage(SimulationState& s);

}  // namespace voidspan::dem
