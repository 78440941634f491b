// Stage "domain": spheres outside the domain box are handled by the leave policy
// (error: SimulationFailure naming step and ids; warn: one warning per sphere;
// remove: the sphere, or the whole cluster it belongs to, is taken out of the stores).
// The integrators flag leaving in their own loops, so this stage costs nothing until a
// sphere actually leaves.
#pragma once

#include <cstddef>
#include <vector>

namespace voidspan::dem {

struct SimulationState;

void domain_check_stage(SimulationState& s);

/// Removes the listed spheres, and the whole clusters of listed members, from every
/// store; their gravity potential is banked (the work of gravity stays in the ledger).
void remove_spheres(SimulationState& s, const std::vector<std::size_t>& gone);

}  // namespace voidspan::dem
