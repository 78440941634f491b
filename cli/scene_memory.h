// The memory check before a scene is built (issue 15 finding 4): the engine's estimate
// (dem_fem/scene/memory_estimate.h) against what this machine has, and a notice on
// stderr while a large scene is being built.
#pragma once

#include <string>

#include "dem_fem/def/scene_def.h"

namespace voidspan::cli {

/// Spheres above which building a scene takes long enough to say so on stderr.
inline constexpr double kLargeSceneSpheres = 1e6;

/// Bytes this process may still use: /proc/meminfo's MemAvailable, lowered to the
/// address-space limit (ulimit -v) when one is set; infinity when neither is known.
double available_memory_bytes();

/// Throws InputError (exit 2) with the estimate and the available memory when the
/// scene (times `copies`, scenes built side by side) cannot fit. Returns the estimated
/// sphere count of one copy.
double check_scene_memory(const dem::SceneDef& def, const std::string& source, int copies = 1);

/// This process's peak resident memory so far (getrusage), bytes.
double peak_rss_bytes();

}  // namespace voidspan::cli
