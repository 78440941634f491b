// The rules a SceneDef must obey, in one place for every caller: the CLI's scene reader
// (which adds these problems to its own JSON-shape errors), build_simulation, and C++
// drivers (triaxial, calibration) that fill a SceneDef themselves. Each problem names
// the field by its pointer in a scene config (docs/config-scene.md), e.g.
// "/materials/0/viscous_damping/normal_ratio" or "/domain/max_m/2", so a message reads
// the same whether the SceneDef came from JSON or from C++.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem_fem/def/field_rules.h"
#include "dem_fem/def/scene_def.h"

namespace voidspan::dem {

/// Most threads a scene may ask for (`threads`, `simulate --threads`): far above any
/// machine's cores, and below the counts at which OpenMP itself fails (libgomp crashed
/// in GOMP_parallel at 1e5 threads; issue 15).
inline constexpr int kMaxThreads = 1024;

/// Every problem of `def` (empty = valid). Rules that need the built particles (the
/// stable time step, particle files, random placement, checkpoints) are checked when
/// the scene is built.
std::vector<FieldProblem> scene_problems(const SceneDef& def);

/// Throws SceneError listing scene_problems(def), one "<pointer>: <message>" per line.
void validate_scene(const SceneDef& def);

/// Index of the material named `name`.
std::optional<std::int32_t> find_material(const SceneDef& def, const std::string& name);

/// "<pointer>: unknown material \"<name>\" (did you mean ...)", for a name that
/// find_material does not know.
std::string unknown_material_message(const SceneDef& def, const std::string& pointer, const std::string& name);

}  // namespace voidspan::dem
