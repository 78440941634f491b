// Value types the engine's layers share with the public API (scene/simulation.h): the
// energy ledger and the time-step estimate. Plain data, no behaviour beyond sums.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace voidspan::dem {

/// Energy bookkeeping since the start of the run (or the checkpointed run) [J].
/// Balance (fem-dem §4.12): work_gravity + work_walls + work_size_change =
///   (kinetic - kinetic_initial) + (elastic - elastic_initial) + friction + viscous + local_damping.
struct EnergyLedger {
  double kinetic_translational = 0.0;
  double kinetic_rotational = 0.0;
  double elastic_contact = 0.0;        ///< normal + tangential spring energy now
  double friction_dissipation = 0.0;   ///< Coulomb slip, cumulative
  double viscous_dissipation = 0.0;    ///< contact dashpots, cumulative
  double local_damping_dissipation = 0.0;  ///< Cundall local damping, cumulative
  double work_gravity = 0.0;           ///< cumulative
  double work_walls = 0.0;             ///< work of moving walls and lowered supports on the particles, cumulative
  double work_size_change = 0.0;       ///< energy put in by changing the particle sizes, cumulative
  /// Time-centring of the contact work, cumulative (second-order ledger, see
  /// dem_fem/diagnostics/energy.h): the contact law books its heat with v^{n-1/2}, the
  /// leapfrog does the work with (v^{n-1/2} + v^{n+1/2})/2; counted with the dissipation.
  double contact_time_centring = 0.0;
  // The sheets' terms (0 without sheets; coupling/sheet_system.cpp, docs/sheet.md).
  double sheet_kinetic = 0.0;           ///< nodal kinetic energy, scaled masses
  double sheet_elastic = 0.0;           ///< fibre strain energy (at x^{n+1/2})
  double sheet_dissipation = 0.0;       ///< local damping of the nodes + energy of broken fibres, cumulative
  double work_sheet_loads = 0.0;        ///< gravity, loads and supports on the sheet, cumulative
  double sheet_contact_elastic = 0.0;   ///< particle-sheet contact springs now
  double sheet_contact_friction = 0.0;  ///< particle-sheet Coulomb slip + released springs, cumulative
  /// Elastic supports of spheres (0 without): spring energy now.
  double support_elastic = 0.0;
  /// Stored energy (kinetic + elastic) carried away by particles removed by a stage
  /// action (remove_particles), cumulative; counted with the dissipation.
  double removed_energy = 0.0;
  double initial_kinetic = 0.0;        ///< kinetic + ... at step 0 of the run
  double initial_elastic = 0.0;
  double kinetic() const { return kinetic_translational + kinetic_rotational; }
  /// The sheets' stored and dissipated energy (they start at rest, unstressed, free of
  /// contacts: no initial term); exactly 0 without sheets, so adding it changes no bit.
  double sheet_stored_and_lost() const {
    return sheet_kinetic + sheet_elastic + sheet_dissipation + sheet_contact_elastic + sheet_contact_friction;
  }
  /// Input - (stored change + dissipation); 0 for a perfect ledger.
  double residual() const;
  /// |residual| / max(|work_gravity| + |work_walls|, stored + dissipated), 0 if nothing happened.
  /// Second order in dt (residual / 4 when dt halves): 0.05 % on the bundled settling
  /// scene at the default dt (it was first order, 1.1 %, before the time-centring).
  double relative_residual() const;
};

/// Stability estimate for the current contact network (fem-dem §3.3, yade
/// GlobalStiffnessTimeStepper): dt_crit = sqrt(2) min_body sqrt(m/K) over translational
/// and rotational axes, with at least one contact of the body's own k_n assumed.
struct TimeStepEstimate {
  double critical_s = 0.0;          ///< stable limit
  double chosen_s = 0.0;            ///< time step in use
  std::int64_t limiting_id = -1;    ///< sphere or cluster id that sets critical_s
  bool limiting_is_cluster = false;
  std::string limiting_material;
  std::string limiting_dof;         ///< "translation" or "rotation"
};

/// Which part of the scene sets the step (physics.md decision 6): each part's stable
/// bound times the scene's safety factor; the step is the smallest, unless dt_s is given
/// (or a restart keeps its checkpoint's). An engineer reads here why a run is slow.
struct TimeStepLimits {
  double safety = 0.0;
  /// safety * min over bodies of sqrt(m / k_max) (and the rotation bound of clusters),
  /// k_max the stiffest pair k_n of the scene, + k_s on an elastic support (the default step)
  double particles_s = std::numeric_limits<double>::infinity();
  std::int64_t particle_id = -1;  ///< the body that sets it
  bool particle_is_cluster = false;
  std::string particle_material;
  std::string particle_term;  ///< "translation", "translation + elastic support" or "rotation"
  /// safety * the sheets' bound at their mass scaling, damped (sheet_time_step.h)
  double sheet_s = std::numeric_limits<double>::infinity();
  std::int32_t sheet_node = -1;
  /// safety * one particle on the lightest sheet node through the stiffest interface
  double sheet_contact_s = std::numeric_limits<double>::infinity();
  /// "particles", "sheet", "sheet_contact", "dt_s" (given) or "checkpoint" (a restart's step)
  std::string limited_by;
};

/// Wall-clock seconds of one stage (or one phase of the fused sphere stage) and its calls.
struct StageTiming {
  std::string name;
  double seconds = 0.0;
  std::int64_t calls = 0;
};

}  // namespace voidspan::dem
