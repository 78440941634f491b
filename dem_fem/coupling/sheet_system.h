// The sheets inside the engine (docs/sheet.md, "In the engine"): the membrane store and
// its contact with the particles, held by SimulationState::sheets, and the two stages
// that run them:
//   "sheet_contacts", before the fused sphere stage: positions x^n and velocities
//       v^{n-1/2} of both sides, as the pair kernels see them. Refreshes the broad phase,
//       runs the contact step, puts the sphere side in a SphereForceInbox (added by the
//       fused stage's added_forces phase) and the node side in the sheet's f;
//   "sheet", after the cluster integration (cluster members' velocities are set by
//       then, not that the sheet reads them): internal forces, loads and the node
//       integration, which books the contact reactions' centring term like the sphere
//       integrators do for their side (sheet_contact_law.h, diagnostics/energy.h).
// A scene without sheets builds neither, registers no inbox and no section.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dem_fem/core/simulation_state.h"
#include "dem_fem/sheet/sheet_contact_step.h"
#include "dem_fem/sheet/sheet_gather.h"
#include "dem_fem/sheet/sheet_store.h"
#include "dem_fem/sheet/sheet_time_step.h"

namespace voidspan::dem {

/// The sheets' share of the time step (physics.md decision 6), for reports.
struct SheetStepLimits {
  double sheet_s = 0.0;          ///< membrane limit with the damping factor (sheet_time_step.h)
  double sheet_undamped_s = 0.0; ///< the same without damping (a stage may change the damping)
  std::int32_t sheet_node = -1;  ///< its limiting node (store index)
  double contact_s = 0.0;        ///< one particle on one node, stiffest pair (sheet_contact_dt_single)
  std::vector<double> mass_scaling;  ///< per sheet, as used (1 = physical)
};

struct SheetSystem {
  SheetStore store;
  SheetGather gather;
  SheetTopology topo;
  SheetBroadPhase bp;
  SheetContactStore slots;
  SheetContactWork work;
  SheetContactResult result;
  std::vector<SheetProps> props;  ///< per sheet
  SheetContactParams params;
  std::vector<std::string> pointer;  ///< per sheet, its JSON pointer ("/sheets/0")
  std::size_t inbox = 0;             ///< its SphereForceInbox, when the scene has spheres
  bool contacts = false;             ///< the scene has spheres: the contact stage runs
  SheetStepLimits limits;
  // Ledger terms of the coupling, cumulative (checkpointed).
  double contact_friction = 0.0;      ///< Coulomb slip + springs released [J]
  double contact_centring = 0.0;      ///< law + normal by parts + node integrator centring [J]
  double contact_work_on_sheet = 0.0; ///< work of the reactions on the nodes, through vbar [J]
  /// Scratch of the sheet stage: v^{n-1/2} of the nodes receiving a reaction (3 per entry).
  std::vector<double> v_before;
  std::size_t breaks_reported = 0;  ///< breaks already turned into warnings
};

/// Builds the sheets of s.def.sheets into s.sheets (SceneError naming the JSON pointer
/// on bad input), registers their inbox, checkpoint section and sphere remap. Call after
/// the particle stores are filled, before the stage list is built.
void build_sheet_system(SimulationState& s, bool check_initial_overlap);

/// The sheets' stable-step limits for the current state; with `rescale`, first scales
/// the mass of each sheet that asks for auto mass scaling so that its damped limit is
/// target_dt_s / margin (margin: the safety factor when the target is the particles'
/// default step, 1 for a given dt_s). Returns the smallest limit times the scene's
/// safety factor (the sheets' default step).
double choose_sheet_time_step(SimulationState& s, double target_dt_s, double margin, bool rescale);

/// Throws SceneError when dt is above the sheets' limits (naming the sheet and node).
void check_sheet_time_step(const SimulationState& s, double dt);
/// SceneError naming the stage's field when a stage's damping puts the sheets' limit
/// below the step in use (it shrinks by 1/sqrt(1 + alpha); the step is chosen with the
/// scene's damping). Checked when the scene is built, not hours into its stages.
void check_stage_sheet_damping(const SimulationState& s);

/// Appends the two stages (nothing when the scene has no sheets).
void add_sheet_contact_stage(SimulationState& s);
void add_sheet_stage(SimulationState& s);

/// Sheet element index (store) that a contact feature belongs to, for reports.
std::int32_t sheet_feature_element(const SheetTopology& topo, std::uint32_t feature);

/// The JSON pointer of a SheetError field raised for the sheet at `pointer`:
/// "sheets[0].fibres[1].stiffness_N_per_m" -> "/sheets/0/fibres/1/stiffness_N_per_m".
std::string sheet_field_pointer(const std::string& field);

}  // namespace voidspan::dem
