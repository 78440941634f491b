// Scene definition: the typed, SI input of the DEM engine (no JSON here; the CLI's
// scene reader fills these structs from a config, C++ drivers fill them directly, and
// def/validate_scene.h checks them for both). A field with a documented config default
// (docs/config-scene.md) has that default here. A field the config requires has none:
// it is NaN (kNotSet), so a caller who forgets it gets "not set" from validate_scene
// rather than a plausible made-up value.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace voidspan::dem {

using Vec3d = std::array<double, 3>;

/// The value of a required field nobody set (validate_scene reports it).
inline constexpr double kNotSet = std::numeric_limits<double>::quiet_NaN();
inline constexpr Vec3d kNotSet3{kNotSet, kNotSet, kNotSet};

/// Viscous contact damping. LAMMPS gran/hooke uses a mass-proportional rate:
/// F = -m_eff * gamma * v, so `rate_per_s` reproduces it exactly; `ratio` gives
/// c = 2 zeta sqrt(m_eff k); `restitution` is converted to zeta = -ln e / sqrt(pi^2 + ln^2 e).
struct ViscousDampingDef {
  enum class Mode { none, ratio, restitution, rate };
  Mode mode = Mode::none;
  double normal = kNotSet;      ///< zeta_n, e_n or gamma_n [1/s] depending on mode (unused with none)
  double tangential = kNotSet;  ///< zeta_t or gamma_t [1/s]; unused with none and restitution (tangential zeta = normal zeta)
};

struct MaterialDef {
  /// Sources and walls name their material; "default" is what they name when not told
  /// otherwise, so a one-material C++ scene needs no names (the config reader always
  /// writes the real names).
  std::string name = "default";
  double density_kg_per_m3 = kNotSet;            ///< > 0
  double normal_stiffness_N_per_m = kNotSet;      ///< k_n > 0 (per contact, constant)
  double tangential_stiffness_N_per_m = kNotSet;  ///< k_t >= 0
  double friction_coefficient = kNotSet;          ///< mu >= 0 (Coulomb)
  ViscousDampingDef viscous;                      ///< optional contact dashpots
};

/// Degrees of freedom a particle group may lose (kept outside the integrated ranges).
enum class Mobility {
  free,           ///< translation + rotation
  no_rotation,    ///< translation only
  vertical_only,  ///< z translation only, no rotation (the paper's subsoil spheres)
  fixed           ///< does not move at all
};

/// A vertical linear spring under each sphere of a source, to the sphere's initial
/// height: F_z = -k_s (z - z_0), k_s = modulus * area / thickness (fem-dem §3.8: the
/// constrained modulus of a 1-D soil column of height `thickness` under the sphere's
/// tributary area). Only for vertical_only spheres (the paper's subsoil).
struct ElasticSupportDef {
  double modulus_Pa = kNotSet;        ///< E > 0 (constrained modulus of the subsoil)
  double thickness_m = kNotSet;       ///< H > 0 (height of the column)
  /// A_trib > 0; absent = spacing_m^2 of a lattice source (required for other kinds).
  std::optional<double> tributary_area_m2;
};

/// Shape of a rigid cluster in its body frame: member sphere offsets and radii,
/// expressed for a cluster of nominal size 1 (diameter of the member spheres = 1
/// when scale = D). Default: two spheres of radius R with centre distance d = R
/// (cluster length 1.5 D).
struct ClusterShapeDef {
  std::vector<Vec3d> offsets = {{0.0, 0.0, -0.25}, {0.0, 0.0, 0.25}};  ///< in units of D
  std::vector<double> radii = {0.5, 0.5};                               ///< in units of D
};

/// Where particles come from.
struct ParticleSourceDef {
  enum class Kind { file, random_cloud, lattice, list };
  Kind kind = Kind::file;
  std::string material = "default";
  Mobility mobility = Mobility::free;
  bool clusters = false;  ///< true: each item is a rigid cluster of `cluster_shape`
  ClusterShapeDef cluster_shape;

  // file: "# N lx ly lz" header then "x y z r" per line (SI). With clusters, r is D/2.
  std::string path;
  /// file: "x y z r cluster_id" per line instead (the form other DEM codes export clumps
  /// in; '#' lines are comments, no header): member spheres grouped into rigid clusters
  /// by id, each with the mass and inertia of its union. The ids must run without a gap
  /// from the smallest; a one-member id is a free sphere.
  bool cluster_id_column = false;
  /// cluster_id_column: members of different clusters may overlap by at most this share
  /// of the smaller radius (a packing at rest under a small stress overlaps ~1e-3).
  double max_overlap_ratio = 0.05;

  // random_cloud: seeded, non-overlapping, in an axis-aligned box.
  std::uint64_t seed = 1;
  std::int64_t count = 0;
  Vec3d box_min = kNotSet3, box_max = kNotSet3;
  double diameter_min_m = kNotSet, diameter_max_m = kNotSet;  ///< uniform in [min, max]
  int max_attempts_per_particle = 1000;                 ///< then the request is an input error

  // lattice: simple cubic, `spacing_m` apart, `counts` per axis starting at `origin`.
  Vec3d origin = kNotSet3;
  std::array<int, 3> counts{0, 0, 0};
  double spacing_m = kNotSet;
  double diameter_m = kNotSet;
  /// Lattice clusters: seeded random axes (`seed`, `max_attempts_per_particle`), each
  /// redrawn until it misses the clusters placed before, so the spacing may go below
  /// the cluster length (denser start). false = every axis along z.
  bool random_orientation = false;

  // list: explicit particles (tests, small scenes): centre, diameter, velocity, spin.
  struct Item {
    Vec3d position = kNotSet3;
    double diameter_m = kNotSet;
    Vec3d velocity{0, 0, 0};
    Vec3d angular_velocity{0, 0, 0};
    Vec3d axis{0, 0, 1};  ///< cluster body z-axis direction in the world frame
  };
  std::vector<Item> items;

  /// Each sphere of the source on its own vertical spring (mobility vertical_only).
  std::optional<ElasticSupportDef> elastic_support;
};

/// How a wall moves (fem-dem §3.6). The wall stage that moves walls exists when any
/// wall is not fixed; a fixed wall cannot be set in motion later.
struct WallControlDef {
  enum class Mode { fixed, velocity, stress };
  Mode mode = Mode::fixed;
  /// velocity: the prescribed translation velocity (may be changed during the run).
  Vec3d velocity_m_per_s{0, 0, 0};
  /// stress: the wall moves along its normal so that the normal stress the particles
  /// exert on it, -F.n / A (compression positive), reaches this target.
  double stress_Pa = 0.0;
  /// stress: share of the force error closed per step, assuming the wall's contacts'
  /// summed k_n as the stiffness it moves against, in (0, 1]. The packing behind the
  /// contacts is softer than them, so the stress approaches the target from one side.
  double gain = 0.5;
  /// stress: the speed cap; absent = 1 % of the smallest sphere radius per step.
  std::optional<double> max_speed_m_per_s;
  /// stress: the wall's area [m^2]; absent for a face of a box = from the current
  /// positions of the box's four neighbouring faces (required for a plane).
  std::optional<double> area_m2;
};

struct WallDef {
  enum class Kind { plane, box };
  Kind kind = Kind::plane;
  std::string name;
  std::string material = "default";
  // plane: a point and the unit normal pointing into the domain (towards particles).
  Vec3d point = kNotSet3;
  Vec3d normal = kNotSet3;
  // box: six inward planes of [box_min, box_max], named name.xmin ... name.zmax.
  Vec3d box_min = kNotSet3, box_max = kNotSet3;
  Vec3d velocity_m_per_s{0, 0, 0};  ///< prescribed translation velocity; nonzero = velocity control
  /// plane: its control. A nonzero velocity_m_per_s with mode fixed means mode velocity.
  WallControlDef control;
  /// box: per face (xmin, xmax, ymin, ymax, zmin, zmax); a face left fixed moves with
  /// velocity_m_per_s when that is nonzero.
  std::array<WallControlDef, 6> face_control{};
};

/// "At rest": every limit given holds at `hold_checks` consecutive checks, one every
/// `check_every_steps` steps. An absent limit is not checked.
struct RestDef {
  std::optional<double> unbalanced_force_ratio;      ///< below this (and contacts exist)
  std::optional<double> max_particle_speed_m_per_s;  ///< every sphere's |v| below this
  std::optional<double> max_sheet_speed_m_per_s;     ///< every sheet node's |v| below this
  /// The sheet's lowest node height changes by less than this per second between two
  /// checks (the first check has no rate and does not hold): the sag at rest, which a
  /// ringing of micrometres at the nodes' highest frequencies does not reach once the
  /// checks are some periods apart, unlike the instantaneous node speed.
  std::optional<double> max_sheet_sag_rate_m_per_s;
  std::int64_t check_every_steps = 100;
  std::int64_t hold_checks = 3;
};

struct RunDef {
  std::optional<std::int64_t> steps;               ///< run length in steps, or
  std::optional<double> time_s;                    ///< in simulated time, or
  std::optional<double> unbalanced_force_ratio;    ///< until the ratio falls below this, or
  std::optional<RestDef> rest;                     ///< until the scene is at rest
  std::int64_t max_steps = 10'000'000;             ///< guard for the ratio and rest criteria
  /// The guard in simulated time instead (replaces max_steps when set): a limit that
  /// does not move with dt, so the time-step safety factor stays an accuracy setting.
  std::optional<double> max_time_s;
  /// The guard in steps for a step of dt_s.
  std::int64_t guard_steps(double dt_s) const {
    return max_time_s ? std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(*max_time_s / dt_s - 1e-9))) : max_steps;
  }
};

/// A region of space for stage actions (a sphere is in it when its centre is).
struct RegionDef {
  enum class Kind { box, vertical_cylinder };
  Kind kind = Kind::box;
  Vec3d min = kNotSet3, max = kNotSet3;  ///< box: [min, max]
  std::array<double, 2> centre{kNotSet, kNotSet};  ///< vertical_cylinder: axis (x, y)
  double radius_m = kNotSet;                       ///< vertical_cylinder: > 0
  bool contains(double x, double y, double z) const {
    if (kind == Kind::box)
      return x >= min[0] && x <= max[0] && y >= min[1] && y <= max[1] && z >= min[2] && z <= max[2];
    const double dx = x - centre[0], dy = y - centre[1];
    return dx * dx + dy * dy <= radius_m * radius_m;
  }
};

/// What a stage does at its start, before its run (in order).
struct StageActionDef {
  enum class Kind { remove_particles, set_friction, lower_support };
  Kind kind = Kind::remove_particles;
  RegionDef region;              ///< remove_particles, lower_support
  /// remove_particles, lower_support: only this material (filter); set_friction: required
  std::optional<std::string> material;
  double friction_coefficient = kNotSet;  ///< set_friction
  /// lower_support: the elastic supports of the spheres in the region move their rest
  /// height down at this speed from the stage's start (a trapdoor lowered at a controlled
  /// rate) until depth_m below it; the motion goes on across later stages.
  double speed_m_per_s = kNotSet;
  double depth_m = kNotSet;
};

/// One stage of a staged scene (docs/config-scene.md "stages").
struct StageDef {
  std::string name;  ///< unique, [a-z0-9_]+ (names the stage checkpoint)
  std::vector<StageActionDef> actions;
  std::optional<double> local_alpha;  ///< local damping from this stage on
  /// The sheet nodes' own local damping from this stage on (DampingDef::sheet_local_alpha).
  std::optional<double> sheet_local_alpha;
  bool reference_positions = false;   ///< displacements are measured from this stage's start
  RunDef run;
};

struct TimeStepDef {
  std::optional<double> dt_s;  ///< user dt; above the stable limit = input error
  double safety_factor = 0.2;  ///< dt = safety * sqrt(min m / max k) when dt_s absent
};

struct DampingDef {
  double local_alpha = 0.0;  ///< Cundall local non-viscous damping, [0, 1)
  /// The sheet nodes' local damping when it differs from the particles' (unset: they
  /// follow local_alpha). Damps the ringing of light, mass-scaled nodes without
  /// touching the particles' dynamics (docs/compare.md "The sheet's own damping").
  std::optional<double> sheet_local_alpha;
};

struct DomainDef {
  enum class LeavePolicy { error, warn, remove };
  std::optional<Vec3d> min, max;  ///< absent = bounding box of walls / particles, enlarged
  LeavePolicy leave_policy = LeavePolicy::error;
};

struct NeighborDef {
  double skin_m = 0.0;          ///< 0 = automatic (0.2 * min radius)
  int sort_every_rebuilds = 50; ///< spatial sort period
  /// Inner skin of the active pair sublist, as a fraction of skin_m (0 = the kernels test
  /// every listed pair; neighbors/active_pairs.h).
  double inner_skin_fraction = 0.1;
};

struct OutputDef {
  std::string directory;             ///< empty = no files
  std::int64_t vtu_every_steps = 0;  ///< 0 = none
  std::int64_t csv_every_steps = 0;  ///< 0 = none
  std::int64_t checkpoint_every_steps = 0;
  bool contacts_in_vtu = true;
  /// Track the energy ledger (friction, damping, gravity and wall work) every step.
  /// Off saves ~5-10 % of the step in contact-heavy scenes (benchmarks).
  bool energy_ledger = true;
};

/// A sheet of the scene (dem_fem/sheet/sheet_scene_def.h). Held by a pointer because
/// the sheet's types live in a kernel folder above def/ (tests/unit/dem/layering_test.cpp);
/// shared and const, so copying a SceneDef stays cheap and the mesh is not duplicated.
struct SheetSceneDef;

struct SceneDef {
  std::vector<MaterialDef> materials{MaterialDef{}};
  std::vector<ParticleSourceDef> sources;
  std::vector<WallDef> walls;
  Vec3d gravity_m_per_s2{0.0, 0.0, -9.81};
  TimeStepDef time_step;
  DampingDef damping;
  RunDef run;
  DomainDef domain;
  NeighborDef neighbors;
  OutputDef output;
  int threads = 1;
  std::optional<std::string> restart_from;  ///< checkpoint file to resume from
  /// Staged run (run_stages): replaces `run`; empty = the single `run`.
  std::vector<StageDef> stages;
  /// With restart_from: the stage to start at (its actions applied); empty = the first.
  std::optional<std::string> start_stage;
  std::vector<std::shared_ptr<const SheetSceneDef>> sheets;  ///< fibre-membrane sheets (may be empty)
};

}  // namespace voidspan::dem
