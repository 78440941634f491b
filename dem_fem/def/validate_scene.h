// Range checks of a SceneDef that the engine relies on (the CLI reader checks types and
// unknown keys). All problems are collected and thrown together as one SceneError, each
// line naming the field, the value and the rule.
#pragma once

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem {

void validate_scene(const SceneDef& def);

}  // namespace voidspan::dem
