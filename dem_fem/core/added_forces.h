// The `added_forces` phase of the fused sphere stage: adds the inboxes' entries of a
// block (store/sphere_force_inbox.h) to its spheres. Present only when a stage of the
// scene registered an inbox (a scene without one pays nothing).
#pragma once

#include <cstddef>
#include <string>

#include "dem_fem/core/block_phase.h"

namespace voidspan::dem {

struct SimulationState;

BlockPhase added_forces_phase();

/// Registers an inbox for `producer` (build time) and returns its index in
/// SimulationState::inboxes.
std::size_t register_force_inbox(SimulationState& s, const std::string& producer);

}  // namespace voidspan::dem
