// Energies and equilibrium measures of the sheets, evaluated on demand (deterministic sums).
// Balance (fem-dem §3.11 item 13, §4.12), over a run from a state "start":
//   W_ext + W_supports = (K - K_start) + (E_el - E_el,start) + D_damping + E_broken
// to O(dt^2) (the leapfrog changes K by exactly the time-centred work; E_el is taken at
// x^{n+1/2}, where that work reaches, as E(x^n) + SheetLedger::elastic_lag_J). A start
// state taken right after a force evaluation has no lag: exact when it is at rest,
// otherwise offset by (dt/2) f_int . v^{n-1/2}, once.
#pragma once

#include "dem_fem/sheet/sheet_gather.h"
#include "dem_fem/sheet/sheet_store.h"

namespace voidspan::dem {

struct SheetEnergy {
  double kinetic_J = 0.0;  ///< sum 1/2 m |v^{n-1/2}|^2 with the (scaled) nodal masses
  double elastic_J = 0.0;  ///< at x^{n+1/2}: E(x^n) of the last force evaluation + the lag
  SheetLedger ledger;

  /// W_ext + W_sup - dK - dE_el - D - E_broken since `start` [J].
  double balance_residual(const SheetEnergy& start) const {
    const SheetLedger& a = ledger;
    const SheetLedger& b = start.ledger;
    return (a.work_external_J - b.work_external_J) + (a.work_supports_J - b.work_supports_J) -
           (kinetic_J - start.kinetic_J) - (elastic_J - start.elastic_J) - (a.damping_J - b.damping_J) -
           (a.broken_J - b.broken_J);
  }
};

double sheet_kinetic_energy(const SheetStore& store, SheetGather& gather);
SheetEnergy sheet_energy(const SheetStore& store, SheetGather& gather);

/// Out-of-balance force of the free DOFs, F = f - f_int (quasi-static convergence).
struct SheetResidual {
  double max_abs_N = 0.0;  ///< max |F| over free DOFs
  /// sum |F| / sum |f_int| over free DOFs (yade's unbalanced-force ratio for a sheet;
  /// 0 when there is no internal force).
  double ratio = 0.0;
};
SheetResidual sheet_unbalanced_force(const SheetStore& store, SheetGather& gather);

}  // namespace voidspan::dem
