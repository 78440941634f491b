// How much memory a scene will take, estimated from its SceneDef before anything is
// built (issue 15 finding 4: a random cloud of 1e8 spheres ran for minutes and
// gigabytes before anything was printed). The CLI compares it with what the machine
// has and refuses a scene that cannot fit (docs/config-scene.md, "Memory").
#pragma once

#include <cstdint>
#include <string>

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem {

struct SceneMemoryEstimate {
  double spheres = 0;          ///< every sphere, the members of clusters included
  double clusters = 0;         ///< rigid bodies of two or more spheres
  double neighbour_pairs = 0;  ///< pairs in the Verlet list of a settled bed (an upper bound)
  double sheet_nodes = 0;
  double sheet_triangles = 0;
  double bytes = 0;            ///< peak resident memory of the run, the program included
};

/// Per-item costs of the estimate, measured (docs/config-scene.md, "Memory"): the peak
/// RSS of `simulate --steps 10` on a loose cloud of 1e5 spheres (per sphere) and on
/// bench_packed_10000 (per pair), less the program's own RSS.
struct SceneMemoryCosts {
  double program_bytes = 8.5e6;    ///< `voidspan --version`: 8.2 MB
  double sphere_bytes = 710;       ///< state, forces, sorted copies, output buffers
  double cluster_bytes = 400;      ///< body state and member table
  double pair_bytes = 150;         ///< neighbour list, active sublist, contact history
  double sheet_node_bytes = 600;   ///< node state, mass, forces
  double sheet_triangle_bytes = 400;
};

/// The estimate for `def`. Particle counts come from the sources (a file source's from
/// its header line, and the mean radius of its first lines); a scene restarted from a
/// checkpoint without sources counts nothing for its particles. The neighbour pairs are
/// those of a settled bed (solid fraction 0.64) with the scene's skin: the peak of a
/// run that starts from a loose cloud, capped at every pair of the scene.
SceneMemoryEstimate estimate_scene_memory(const SceneDef& def, const SceneMemoryCosts& costs = {});

/// What the estimate counts: "1e+09 spheres, 3.85e+09 neighbour pairs".
std::string describe(const SceneMemoryEstimate& e);

/// "2.3 GB" (decimal units, two significant digits).
std::string format_bytes(double bytes);

}  // namespace voidspan::dem
