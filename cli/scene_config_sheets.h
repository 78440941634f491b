// The scene's "sheets" array (docs/config-scene.md, "sheets[]") -> dem::SheetSceneDef.
// Read with the same strictness as the rest of the scene; the mesh is generated (or
// read from its file) here, so its errors name the config; the engine's own checks of
// mesh, fibres and supports come back as SceneErrors naming the same JSON pointers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "config_reader.h"
#include "dem_fem/def/scene_def.h"

namespace voidspan::cli::scene_detail {

/// Reads root["sheets"] (optional; an empty array is allowed) into `out`.
void read_sheets(ObjectReader& root, const std::string& base_dir,
                 std::vector<std::shared_ptr<const dem::SheetSceneDef>>& out);

}  // namespace voidspan::cli::scene_detail
