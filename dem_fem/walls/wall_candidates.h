// Wall-sphere candidate list, rebuilt with the Verlet list: sphere p and plane w are
// candidates while the gap is below the skin. History is merged by (p, w).
#pragma once

namespace voidspan::dem {

struct SimulationState;

void build_wall_candidates(SimulationState& s);

}  // namespace voidspan::dem
