// Cell grid + Verlet half list with a skin (fem-dem §3.10), the history-preserving
// merge of the new list with the old one, wall candidates, and the periodic spatial
// sort that keeps neighbours close in memory.
#pragma once

namespace voidspan::dem {

struct SimulationState;

/// Stage "neighbors": rebuilds the lists when requested or when the largest
/// displacement since the last build (spheres or walls) exceeds skin/2; every
/// `sort_every_builds` builds the spheres are first re-sorted by cell.
void refresh_neighbors_stage(SimulationState& s);

/// Unconditional rebuild (build time, after restart, after removals).
void rebuild_neighbors(SimulationState& s, bool allow_sort);

}  // namespace voidspan::dem
