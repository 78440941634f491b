// JSON scene config ("kind": "scene") -> dem::SceneDef.
//
// All quantities are SI with the unit in the key name where it could be ambiguous
// (density_kg_per_m3, normal_stiffness_N_per_m, dt_s, ...). Reading is strict. This
// reader checks the JSON shape (types, unknown keys with a "did you mean", required
// keys, enum names, null = absent, paths); every value and cross-field rule (ranges,
// material names, boxes, generator requests) is the engine's (dem::scene_problems),
// whose problems it adds to its own: all are thrown together as one InputError, each
// with its JSON pointer, value, unit and rule, and a C++ caller of the engine gets the
// same lines. Relative file paths inside the scene resolve against the scene file's
// directory.
//
// Keys (defaults in brackets; `voidspan check SCENE.json` prints them all resolved):
//   kind "scene", description, threads [1], restart_from [null], gravity_m_per_s2 [0,0,-9.81]
//   materials[]: name, density_kg_per_m3, normal_stiffness_N_per_m,
//       tangential_stiffness_N_per_m, friction_coefficient, viscous_damping {mode: none |
//       ratio (normal_ratio, tangential_ratio) | restitution (restitution_coefficient) |
//       rate (normal_rate_per_s, tangential_rate_per_s)}
//   sources[]: kind file (path) | random_cloud (seed, count, box_min_m, box_max_m,
//       diameter_min_m, diameter_max_m, max_attempts_per_particle) | lattice (origin_m,
//       counts, spacing_m, diameter_m; clusters: orientation [aligned] | random, seed,
//       max_attempts_per_particle) | list (items[]: position_m, diameter_m,
//       velocity_m_per_s, angular_velocity_rad_per_s, axis); material [first], mobility
//       [free], shape [sphere] | cluster (cluster_shape {offsets_D, radii_D}),
//       elastic_support {modulus_Pa, thickness_m, tributary_area_m2 [lattice spacing^2]}
//   walls[]: kind plane (point_m, normal) | box (min_m, max_m); name, material, velocity_m_per_s
//   time_step {dt_s | safety_factor [0.2]}, damping {local_alpha [0]}
//   run {exactly one of steps, time_s, unbalanced_force_ratio, rest {unbalanced_force_ratio,
//       max_particle_speed_m_per_s, max_sheet_speed_m_per_s, check_every_steps [100],
//       hold_checks [3]}; max_steps [1e7]}
//   stages[] (instead of run): name, actions[] (kind remove_particles: region {kind box
//       (min_m, max_m) | vertical_cylinder (centre_m, radius_m)}, material; kind
//       set_friction: material, friction_coefficient), damping {local_alpha},
//       reference_positions [false], run; start_stage (with restart_from)
//   domain {min_m, max_m [automatic], leave_policy [error] | warn | remove}
//   neighbors {skin_m [0 = automatic], sort_every_rebuilds [50], inner_skin_fraction [0.1]}
//   output {directory, vtu_every_steps, csv_every_steps, checkpoint_every_steps [0 = none],
//       contacts_in_vtu [true]}
#pragma once

#include <string>

#include "config_reader.h"
#include "dem_fem/def/scene_def.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::cli {

struct SceneConfig {
  dem::SceneDef def;
  Json resolved;  ///< the config with every default filled in and paths resolved
};

/// `source` is the scene file's path (messages name it; relative paths resolve
/// against its directory). Throws InputError listing every problem.
SceneConfig read_scene_config(const Json& doc, const std::string& source);

/// Builds the engine for a read scene. The engine's own checks (stable time step,
/// particle file contents, random cloud placement, checkpoint) fail as InputError
/// naming `source` and the field, like the reader's.
dem::Simulation build_scene(const dem::SceneDef& def, const std::string& source);

}  // namespace voidspan::cli
