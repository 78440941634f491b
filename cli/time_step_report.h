// What set the time step, for the run summaries (simulate --json, compare's numerical
// block) and `voidspan check` of a compare config: each part's limit and the one in use.
#pragma once

#include <string>

#include "config_reader.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::cli {

/// {"dt_s", "limited_by", "safety_factor", "particles_s", "particle_body", "sheet_s",
///  "sheet_contact_s"}; an absent part's limit is null.
Json time_step_json(const dem::Simulation& sim);

/// One line: "time step 4.4e-05 s, limited by particles (cluster id 7, material "fill",
/// rotation); limits: particles 4.4e-05 s, sheet ..., sheet contact ... s".
std::string time_step_text(const dem::Simulation& sim);

}  // namespace voidspan::cli
