// Public facade of the DEM engine (namespace voidspan::dem). Output code, the CLI and
// the calibrator use only this header; the stores behind it may change freely.
//
// How to use:
//   SceneDef def = ...;                              // filled by cli/scene_config
//   Simulation sim = build_simulation(def);          // SceneError (exit 2) on bad input;
//                                                    // loads def.restart_from if set
//   struct Writer : Observer {                       // attach VTU / CSV / progress writers
//     void on_step(const Simulation& s) override {
//       if (step_count(s) % 100 == 0) { ParticleView p = particles(s); ... }
//     }
//   } writer;
//   try {
//     RunSummary sum = run(sim, def.run, writer);    // or step(sim) in your own loop
//   } catch (const SimulationFailure& e) {           // NaN/Inf, particle left the domain:
//     // NaN/Inf: after run(), `sim` holds the exact state before the failing step
//     // (run() replays it from a snapshot); after step(), the failing step's state.
//     // Leaving the domain: the state after the step. Write it, exit 1.
//   }
//   std::cout << format_stage_table(stage_timings(sim));
//   // A staged scene (def.stages) instead: run_stages(sim, def, writer) runs each
//   // stage's actions and run, calling writer.on_stage_start / on_stage_end.
//
// Views (ParticleView, ClusterView) are spans into the live stores: valid until the next
// step/run/read_checkpoint call on the same Simulation. Order of entries is internal
// (particles are spatially re-sorted now and then); use the `id` columns to identify
// particles. Ids are assigned in scene order: sources in order, items in order, starting
// at 0; a cluster's member spheres get consecutive sphere ids, the cluster its own id.
// Units are SI throughout. Forces reported on walls are the forces particles exert on
// the wall (a wall pushing particles up reports a downward force).
// Threads: SceneDef::threads; results are bitwise identical for any thread count. On a
// shared/oversubscribed machine run with OMP_WAIT_POLICY=passive (spinning OpenMP
// barriers otherwise lose most of the time to the other processes).
#pragma once

#include <array>
#include <limits>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dem_fem/def/errors.h"
#include "dem_fem/def/scene_def.h"
#include "dem_fem/def/values.h"

namespace voidspan::dem {

struct SimulationState;  // internal: stores, stage list, ledger (simulation_state.h)

/// Owns every store of one run and the stage list built once from the scene.
/// Move-only; cheap to move.
class Simulation {
 public:
  Simulation();
  explicit Simulation(std::unique_ptr<SimulationState> state);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Engine-internal access (stages, tests of internals). Output code should not need it.
  SimulationState& state() { return *state_; }
  const SimulationState& state() const { return *state_; }

 private:
  std::unique_ptr<SimulationState> state_;
};

/// Builds the stores and the stage list from a validated scene. Throws SceneError naming
/// the field (e.g. "/sources/0/diameter_min_m") for input that cannot be run: zero
/// radius, negative stiffness, mu < 0, unknown material, unsatisfiable random cloud,
/// dt above the stable limit, unreadable particle file, bad checkpoint, no particles
/// ("/sources"), degenerate neighbour grid (skin/cell size 0, NaN or Inf). With
/// restart_from the sources may be empty: skin, largest radius, domain and dt come
/// from the checkpoint, the stage list and dt estimate from the restored state.
Simulation build_simulation(const SceneDef& def);

/// Advances one time step. Throws SimulationFailure on NaN/Inf (the spheres are already
/// advanced with the bad force: run() restores the state before the step) or a particle
/// leaving the domain under policy "error".
void step(Simulation& sim);

/// Per-sphere state (member spheres of clusters included, with `cluster` >= 0).
struct ParticleView {
  std::span<const double> x, y, z;     ///< centre [m]
  std::span<const double> vx, vy, vz;  ///< velocity [m/s] (at the last half step)
  std::span<const double> wx, wy, wz;  ///< angular velocity [rad/s]
  std::span<const double> fx, fy, fz;  ///< resultant contact + wall force of the last step [N]
  std::span<const double> radius;      ///< [m]
  std::span<const std::int64_t> id;    ///< stable sphere id
  std::span<const std::int32_t> cluster;   ///< index into ClusterView, or -1 for a free sphere
  std::span<const std::int32_t> material;  ///< index into SceneDef::materials
  /// Positions at the last set_reference_positions (a stage with reference_positions);
  /// empty before one.
  std::span<const double> x_ref, y_ref, z_ref;
  std::size_t size() const { return x.size(); }
};
ParticleView particles(const Simulation& sim);

/// Per-cluster (rigid body) state; empty when the scene has no clusters.
struct ClusterView {
  std::span<const double> x, y, z;         ///< centroid of the union volume [m]
  std::span<const double> vx, vy, vz;      ///< [m/s]
  std::span<const double> wx, wy, wz;      ///< world angular velocity [rad/s]
  std::span<const double> qw, qx, qy, qz;  ///< orientation, body -> world (unit quaternion)
  std::span<const double> mass;            ///< [kg], from the exact union volume
  std::span<const std::int64_t> id;        ///< stable cluster id
  std::size_t size() const { return x.size(); }
};
ClusterView clusters(const Simulation& sim);

/// What side b of a contact is. A new body type adds its kind here and its records to
/// contacts(); writers dispatch on it.
enum class ContactKind : std::uint8_t {
  particle_particle = 0,
  particle_wall = 1,
  particle_sheet = 2,
};
const char* contact_kind_name(ContactKind k);

/// One touching contact (copied out; call at output frequency, not every step).
struct ContactRecord {
  ContactKind kind = ContactKind::particle_particle;
  std::int64_t id_a = -1;    ///< sphere id of side a (always a sphere)
  std::int64_t id_b = -1;    ///< sphere id of side b for particle_particle, else -1
  std::int32_t body_b = -1;  ///< side b's index otherwise: the wall (see walls()), the sheet element
  Vec3d point{0, 0, 0};      ///< contact point [m]
  Vec3d normal{0, 0, 1};     ///< unit normal from a towards b (the sphere towards the wall or sheet)
  Vec3d force{0, 0, 0};      ///< force on b [N]; a gets -force
  double overlap_m = 0.0;
  bool sliding = false;      ///< Coulomb limit reached this step
};
std::vector<ContactRecord> contacts(const Simulation& sim);

/// The sheets (scenes with "sheets"; empty otherwise), copied out for outputs: call at
/// output frequency. Node and element indices are the engine's (stable for a run).
struct SheetBreakRecord {
  std::int32_t sheet = 0, element = 0, family = 0;
  std::int64_t step = 0;
  double time_s = 0.0, strain = 0.0, tension_N_per_m = 0.0;
};
struct SheetOutput {
  std::vector<std::string> names;                 ///< per sheet
  std::vector<double> mass_scaling;               ///< per sheet, as used (1 = physical)
  std::vector<Vec3d> position, displacement, velocity, contact_force;  ///< per node [m, m, m/s, N]
  std::vector<std::int32_t> node_sheet;
  std::vector<std::array<std::int32_t, 3>> triangles;  ///< per element: its nodes
  std::vector<std::int32_t> element_sheet;
  /// Per element and family slot k < families (element-major: e * families + k);
  /// NaN / 0 for slots beyond the element's sheet's own family count.
  std::size_t families = 0;
  std::vector<double> strain, tension_N_per_m;
  std::vector<std::uint8_t> broken;
  std::vector<SheetBreakRecord> breaks;  ///< in the order they happened
  double sheet_dt_limit_s = 0.0;         ///< the membrane's stable step (with the damping factor)
  double contact_dt_limit_s = 0.0;       ///< one particle on the lightest node, stiffest interface
  std::size_t contacts = 0;              ///< particle-sheet contacts now
  std::size_t size() const { return names.size(); }
};
SheetOutput sheets(const Simulation& sim);

/// Wall state; box walls appear as six planes named "<name>.xmin" ... "<name>.zmax".
struct WallState {
  std::string name;
  Vec3d point{0, 0, 0};     ///< current point on the plane [m]
  Vec3d normal{0, 0, 1};    ///< unit normal into the domain
  Vec3d velocity{0, 0, 0};  ///< prescribed velocity [m/s]
  Vec3d force{0, 0, 0};     ///< force exerted by the particles on the wall, last step [N]
  std::int64_t contact_count = 0;
  double stiffness_sum_N_per_m = 0.0;  ///< sum of k_n over its contacts (servo gain)
  WallControlDef::Mode control = WallControlDef::Mode::fixed;
  double area_m2 = -1.0;         ///< fixed area, or a box face's current one; < 0 = none
  double stress_Pa = 0.0;        ///< -force.normal / area (compression positive); 0 without area
  double target_stress_Pa = 0.0; ///< stress control's target
};
std::vector<WallState> walls(const Simulation& sim);
/// Velocity control of wall `index` from the next step on. SceneError for a wall the
/// scene declared fixed (no wall stage moves it).
void set_wall_velocity(Simulation& sim, std::size_t index, const Vec3d& velocity_m_per_s);
/// Stress control of wall `index` from the next step on (triaxial consolidation and
/// shear: the servo walls, WallControlDef). SceneError for a fixed wall or one without area.
void set_wall_stress_control(Simulation& sim, std::size_t index, double stress_Pa, double gain = 0.5);

/// Friction coefficient of `material` (and so of its pairs: min(mu_a, mu_b)) from the
/// next step on; sliding contacts are capped to it then. REDF lowers it during growth.
void set_friction(Simulation& sim, const std::string& material, double mu);
double friction(const Simulation& sim, const std::string& material);
/// Multiplies every sphere radius (cluster members and their offsets included) by
/// `factor`, keeping centres, velocities, angular velocities and the density: masses
/// scale by factor^3, inertias by factor^5. The neighbour lists count the growth, the
/// ledger books the energy jump as work_size_change. SceneError when shrinking would
/// make dt unstable. (REDF, fem-dem §3.5.)
void scale_particle_sizes(Simulation& sim, double factor);

/// Removes every sphere whose centre lies in `region` (of `material` only, if given),
/// each with its whole cluster (a cluster goes when any member is in), from the next
/// step on; fixed spheres too. Returns the number of spheres removed (members
/// included). The stored energy they carry away (kinetic, contacts, supports) is booked
/// as EnergyLedger::removed_energy, so the balance holds across the removal. SceneError
/// for an unknown material. (The trapdoor: the subsoil over the cavity, fem-dem §3.8.)
std::int64_t remove_particles(Simulation& sim, const RegionDef& region, const std::optional<std::string>& material = {});
/// Lowers the elastic supports (sources[].elastic_support) of the spheres whose centre
/// lies in `region` (of `material` only, if given): from the next step on their rest
/// height moves down at `speed_m_per_s` until `depth_m` below where it is now (a trapdoor
/// lowered at a controlled rate, the quasi-static alternative to remove_particles). The
/// work the moving supports do is booked with the walls' work. Returns the number of
/// supports set moving. SceneError for an unknown material or a speed or depth <= 0.
std::int64_t lower_supports(Simulation& sim, const RegionDef& region, const std::optional<std::string>& material,
                            double speed_m_per_s, double depth_m);
/// What still rests on the lowered supports' spheres (those a lower_supports set moving):
/// the sheets' push on them [N] and their touching contacts with bodies not on a support.
/// Contacts, not spring forces: the springs also carry the spheres' own oscillation.
struct LoweredSupportContact {
  double sheet_force_N = 0.0;
  std::int64_t particle_contacts = 0;
  std::int64_t spheres = 0;  ///< lowered spheres
};
LoweredSupportContact lowered_support_contact(const Simulation& sim);
/// Particle displacements are measured from the current positions from now on
/// (ParticleView::x_ref; the particle VTU's displacement_m).
void set_reference_positions(Simulation& sim);
/// Cundall local damping coefficient from the next step on (stage damping).
void set_local_damping(Simulation& sim, double alpha);
/// The sheet nodes' own damping from the next step on (unset: they follow local_alpha).
void set_sheet_damping(Simulation& sim, std::optional<double> alpha);
/// Largest |v| of a moving sphere [m/s] (0 without); of a sheet node (0 without sheets).
double max_particle_speed(const Simulation& sim);
double max_sheet_node_speed(const Simulation& sim);
/// The sheets' lowest node height z (m); NaN without a sheet node.
double lowest_sheet_node_z(const Simulation& sim);

EnergyLedger energies(const Simulation& sim);

/// yade's unbalancedForce: mean |resultant force (incl. gravity) on free bodies| /
/// mean |contact force| (fem-dem §3.4); 0 when there are no contacts.
double unbalanced_force_ratio(const Simulation& sim);
/// Whether the ratio means something: at least one contact end per free body (2 per
/// touching pair, 1 per wall or sheet contact), i.e. a mean coordination of 1. A cloud
/// in free fall with a few impacts has a tiny ratio (m g over a hard impact's force)
/// and must not pass for a packing at rest.
bool contact_network_formed(const Simulation& sim);
/// Z = 2 N_c / N_b over bodies (clusters count once, wall contacts excluded) (§3.7).
double coordination_number(const Simulation& sim);
std::int64_t contact_count(const Simulation& sim);  ///< touching particle-particle contacts

std::int64_t step_count(const Simulation& sim);
double time_s(const Simulation& sim);
double time_step_s(const Simulation& sim);

TimeStepEstimate time_step_estimate(const Simulation& sim);
/// Each part's limit on the step and the one that set it, as at build or restart.
TimeStepLimits time_step_limits(const Simulation& sim);
/// Changes dt. Above the stable limit: SceneError unless allow_unstable (stability tests).
void set_time_step(Simulation& sim, double dt_s, bool allow_unstable = false);

/// Wall-clock seconds per stage since build, in stage-list order.
std::vector<StageTiming> stage_timings(const Simulation& sim);
/// Names of the stages built for this scene, in execution order.
std::vector<std::string> stage_names(const Simulation& sim);
std::string format_stage_table(const std::vector<StageTiming>& timings);

/// `rest`: the RestDef limits held (RunDef::rest); `max_steps`: the guard stopped an
/// unbalanced-force or rest run before its criterion was met.
enum class StopReason { steps, time, unbalanced_force, max_steps, rest };
const char* stop_reason_name(StopReason r);

struct RunSummary {
  std::int64_t steps_run = 0;
  std::int64_t final_step = 0;
  double simulated_time_s = 0.0;
  double wall_seconds = 0.0;
  double particle_steps_per_s = 0.0;  ///< spheres x steps / wall seconds
  StopReason reason = StopReason::steps;
  double final_unbalanced_force_ratio = 0.0;
  /// A rest run with max_sheet_sag_rate_m_per_s: the rate at its last check (NaN before
  /// the second check, and for other runs).
  double sheet_sag_rate_m_per_s = std::numeric_limits<double>::quiet_NaN();
  EnergyLedger energies;
  std::vector<StageTiming> timings;
  std::vector<std::string> warnings;  ///< leave-domain warnings/removals, naming ids and step
};

struct StageSummary;

/// Callbacks of run(). on_step is called after every completed step (cheap to ignore).
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(const Simulation&) {}
  virtual void on_step(const Simulation&) {}
  /// Whether on_step after step `step` reads contact forces (contacts(), walls' reports
  /// excepted: those are always kept) or writes a checkpoint. The default, true, keeps
  /// them every step; an observer that outputs at intervals says which steps it needs.
  virtual bool needs_contact_forces(const Simulation&, std::int64_t /*step*/) const { return true; }
  virtual void on_warning(const Simulation&, const std::string& /*message*/) {}
  virtual void on_finish(const Simulation&, const RunSummary&) {}
  /// run_stages: before a stage's actions, and after its run (the stage's summary).
  virtual void on_stage_start(const Simulation&, const StageDef&) {}
  virtual void on_stage_end(const Simulation&, const StageSummary&) {}
};

/// Runs until the RunDef criterion (steps, time_s, or unbalanced force ratio with
/// max_steps as guard); with none given, runs 0 steps.
RunSummary run(Simulation& sim, const RunDef& def, Observer& observer);
RunSummary run(Simulation& sim, const RunDef& def);

/// One stage of run_stages.
struct StageSummary {
  std::string name;
  std::size_t index = 0;               ///< in SceneDef::stages
  std::int64_t steps = 0;              ///< steps run in this stage
  double simulated_time_s = 0.0;       ///< simulated time of this stage
  StopReason reason = StopReason::steps;
  bool criterion_met = true;           ///< false: the guard max_steps stopped it
  double final_unbalanced_force_ratio = 0.0;
  double max_particle_speed_m_per_s = 0.0;
  double max_sheet_speed_m_per_s = 0.0;
  double sheet_sag_rate_m_per_s = 0.0;  ///< RunSummary::sheet_sag_rate_m_per_s (NaN: not checked)
  std::int64_t removed_particles = 0;  ///< spheres removed by its actions
  double wall_seconds = 0.0;           ///< actions and run
  RunSummary run;                      ///< the run's own summary (energies at its end, timings)
};

/// A stage whose criterion was not met within its max_steps (exit 1): the message names
/// the stage and the values reached; `stages` holds the summaries up to it, included.
class StageFailure : public SimulationFailure {
 public:
  StageFailure(const std::string& message, std::vector<StageSummary> done)
      : SimulationFailure(message), stages(std::move(done)) {}
  std::vector<StageSummary> stages;
};

/// Runs the scene's stages (SceneDef::stages) in order from `start_stage` (empty: the
/// scene's start_stage, else after a restart the checkpoint's next stage, else the
/// first): per stage, on_stage_start, its actions (set_friction, remove_particles), its
/// damping, its reference positions, run(sim, stage.run, observer), on_stage_end. A
/// restart at stage k first re-applies the set_friction actions and the damping of the
/// stages before k (parameters, not state). Throws StageFailure when a stage's criterion
/// is not met, SceneError for an unknown start_stage.
std::vector<StageSummary> run_stages(Simulation& sim, const SceneDef& def, Observer& observer,
                                     const std::string& start_stage = "");

/// Binary checkpoint: magic, format version, full state incl. contact history and step
/// counter, FNV-1a checksum. Restart + N steps is bitwise identical to an uninterrupted run.
void write_checkpoint(const Simulation& sim, const std::string& path);
/// Restores a checkpoint into a simulation built from the same scene. SceneError on a
/// missing, truncated, foreign or mismatching file.
void read_checkpoint(Simulation& sim, const std::string& path);
/// The checkpoint payload in memory (no file, no checksum; `payload` is overwritten,
/// its capacity reused) and its restore into the same simulation: run() keeps one to
/// give back the exact pre-failure state.
void state_snapshot(const Simulation& sim, std::string& payload);
void restore_snapshot(Simulation& sim, const std::string& snapshot);

}  // namespace voidspan::dem
