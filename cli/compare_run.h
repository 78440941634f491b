// The staged FEM-DEM run of a compare: every stage of the derived scene in order, with
// the references the comparison needs taken when the collapse stage starts (the sheet's
// node displacements and the fill's body positions), and the wall time of the
// preparation (the stages before the collapse) and of the collapse apart.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dem_fem/scene/simulation.h"
#include "dem_fem/strain/body_centres.h"

namespace voidspan::cli {

struct CompareStageTime {
  std::string name;
  std::int64_t steps = 0;
  double wall_s = 0, simulated_s = 0;
  std::string stop_reason;
  std::int64_t removed_particles = 0;
};

struct CompareRun {
  std::vector<CompareStageTime> stages;
  double preparation_wall_s = 0, collapse_wall_s = 0;
  std::vector<dem::Vec3d> sheet_reference;             ///< node displacements at the collapse start
  std::map<std::int64_t, dem::Vec3d> fill_reference;   ///< fill bodies at the collapse start
  dem::strain::BodyCentres fill_centres;               ///< the same, for the Delaunay strain
  std::vector<std::string> warnings;
};

/// Runs `def`'s stages; `collapse_stage` names the first stage of the collapse: its
/// start is the reference, where `at_collapse` (if given) measures the state too, and
/// it and the stages after it count as the collapse's wall time.
/// Throws dem::SimulationFailure (exit 1, the observer writes the last good state) and
/// dem::SceneError as simulate does.
CompareRun run_compare_stages(dem::Simulation& sim, const dem::SceneDef& def, const std::string& collapse_stage,
                              std::int32_t fill_material, dem::Observer& observer,
                              const std::function<void(const dem::Simulation&)>& at_collapse = {});

}  // namespace voidspan::cli
