// Helpers shared by the scene reader's two files (scene_config.cpp and
// scene_config_sources.cpp): 3-vectors, material look-ups and scene-relative paths.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "config_reader.h"
#include "dem_fem/scene/scene_def.h"

namespace voidspan::cli::scene_detail {

/// max_attempts_per_particle: a guard against a cloud that does not fit, so it must stay
/// a guard: 1e5 attempts per particle already take seconds on a jammed cloud.
inline const NumberRule kMaxAttemptsRule = NumberRule::count(1, 100000);

/// A position, m. Within 1e6 m of the origin a double still resolves 1e-10 m; beyond,
/// a 10 mm grain is lost in rounding (at 1e19 m one ulp is 2 km) and the engine's cell
/// indices overflow (dem_fem's overlap grid did, at 1e19 m).
inline const NumberRule kCoordinate = NumberRule::closed(-1e6, 1e6);

/// Reads `key` as an array of three numbers obeying `rule` (unit shown in messages).
/// Absent or null: `fallback`, or a "required" error when there is none.
std::optional<dem::Vec3d> vec3(ObjectReader& r, const std::string& key, const std::string& unit,
                               const NumberRule& rule, std::optional<dem::Vec3d> fallback);

/// Reads `key` as an array of objects, calling `read` with a reader for each element
/// (whose resolved copy lands in the same array of the resolved config). Non-object
/// elements are reported; `empty_rule` (when not empty) reports an empty array.
void for_each_object(ObjectReader& parent, const std::string& key, bool required,
                     const std::string& empty_rule,
                     const std::function<void(ObjectReader&, std::size_t)>& read);

/// Reports `pointer` unless every component of min is strictly below max.
bool check_box(ConfigErrors& errors, const std::string& pointer, const dem::Vec3d& min,
               const dem::Vec3d& max);

/// Reads an optional material reference; the default is the first material. An unknown
/// name is reported with a "did you mean" among `names`.
std::string material_ref(ObjectReader& r, const std::vector<std::string>& names);

/// A path written in the scene, resolved against the scene file's directory; with
/// `must_exist`, a missing file is reported at `pointer`.
std::string scene_path(ConfigErrors& errors, const std::string& pointer, const std::string& base_dir,
                       const std::string& path, bool must_exist);

/// Reads the "sources" array into `out` (scene_config_sources.cpp).
void read_sources(ObjectReader& root, const std::vector<std::string>& material_names,
                  const std::string& base_dir, bool allow_empty,
                  std::vector<dem::ParticleSourceDef>& out);

}  // namespace voidspan::cli::scene_detail
