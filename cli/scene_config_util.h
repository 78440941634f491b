// What the scene reader's two files (scene_config.cpp, scene_config_sources.cpp) share.
#pragma once

#include <string>
#include <vector>

#include "config_reader.h"
#include "dem_fem/def/scene_def.h"

namespace voidspan::cli::scene_detail {

/// Reads the optional "material" key: the name of a material (the engine checks that
/// one has it); the default is the first material's name.
std::string material_ref(ObjectReader& r, const std::vector<std::string>& names);

/// Reads the "sources" array into `out` (scene_config_sources.cpp): one entry per
/// element, so that the engine's problems name the config's indices.
void read_sources(ObjectReader& root, const std::vector<std::string>& material_names,
                  const std::string& base_dir, bool required, std::vector<dem::ParticleSourceDef>& out);

/// Reads a "run" object (steps | time_s | unbalanced_force_ratio | rest; max_steps).
void read_run(ObjectReader r, dem::RunDef& run);

/// Reads "stages" and "start_stage" (scene_config_stages.cpp); nothing when absent.
void read_stages(ObjectReader& root, dem::SceneDef& def);

}  // namespace voidspan::cli::scene_detail
