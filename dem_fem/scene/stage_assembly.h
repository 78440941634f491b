// The stage list of a built scene (build_simulation.cpp), for the controls that change
// which stages exist (set_local_damping switches the damped integrators in or out).
#pragma once

namespace voidspan::dem {

struct SimulationState;

/// Appends the scene's stages to s.stages (clear it first to rebuild).
void build_stages(SimulationState& s);

/// Registers the sphere remap of the stage reference positions (once).
void register_reference_remap(SimulationState& s);
/// Registers the "stages" checkpoint section (next stage, reference positions, removed
/// energy) and the reference remap, for a scene with stages (run_stages.cpp).
void register_stage_state(SimulationState& s);

}  // namespace voidspan::dem
