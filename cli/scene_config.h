// JSON scene config ("kind": "scene") -> dem::SceneDef.
//
// All quantities are SI with the unit in the key name where it could be ambiguous
// (density_kg_per_m3, normal_stiffness_N_per_m, dt_s, ...). Reading is strict: every
// error (unknown key with a "did you mean", out-of-range value, dangling material
// name, inverted box, impossible generator request) is collected with its JSON
// pointer, value, unit and rule, and all are thrown together as one InputError.
// Relative file paths inside the scene resolve against the scene file's directory.
#pragma once

#include <string>

#include "config_reader.h"
#include "dem_fem/scene/scene_def.h"

namespace voidspan::cli {

struct SceneConfig {
  dem::SceneDef def;
  Json resolved;  ///< the config with every default filled in and paths resolved
};

/// `source` is the scene file's path (messages name it; relative paths resolve
/// against its directory). Throws InputError listing every problem.
SceneConfig read_scene_config(const Json& doc, const std::string& source);

}  // namespace voidspan::cli
