// Explicit integration of the sheet nodes (fem-dem §3.3, §1.9), the same convention as
// the particles: v^{n+1/2} = v^{n-1/2} + dt F^n / m, x^{n+1} = x^n + dt v^{n+1/2}, with
// F = f - f_int and Cundall local damping per component, F <- F - alpha |F| sign(v^{n-1/2}).
// Fixed and prescribed DOFs take their prescribed velocity (0 when fixed). The ledger
// (SheetLedger) books every force's work through vbar = (v^{n-1/2} + v^{n+1/2}) / 2.
#pragma once

#include <cstddef>

#include "dem_fem/sheet/sheet_forces.h"
#include "dem_fem/sheet/sheet_gather.h"
#include "dem_fem/sheet/sheet_store.h"

namespace voidspan::dem {

struct SheetIntegrateDef {
  double dt_s = 0.0;           ///< > 0 (check it against sheet_critical_time_step)
  double local_damping = 0.0;  ///< Cundall alpha in [0, 1)
  bool ledger = true;          ///< book the energy terms in store.ledger
  /// The velocity kick of this step; 0 = dt_s. The engine passes its kick_dt(): dt/2 at
  /// the first step, so a given velocity is the one at t = 0 (SimulationState::dt_previous).
  double kick_s = 0.0;
};

/// f = 0 on every node (start of a step, before contact forces are added).
void clear_sheet_forces(SheetStore& store);

/// Advances every node by one step with the forces of the step (f, f_int).
void integrate_sheet(SheetStore& store, SheetGather& gather, const SheetIntegrateDef& def);

/// A sheet-only step: clear f, loads and internal forces (compute_sheet_forces), integrate.
/// Returns the number of fibre breaks of the step.
std::size_t sheet_step(SheetStore& store, SheetGather& gather, const SheetForceStep& step,
                       const SheetIntegrateDef& def);

}  // namespace voidspan::dem
