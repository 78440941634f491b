// Building the store: reference data of every element (fem-dem §1.1), lumped masses
// (§1.7), fibre families; all DOFs free until supports are applied (sheet_supports.h).
#pragma once

#include <string>

#include "dem_fem/sheet/sheet_def.h"
#include "dem_fem/sheet/sheet_mesh.h"
#include "dem_fem/sheet/sheet_store.h"

namespace voidspan::dem {

/// Checks the mesh (check_sheet_mesh with the sheet's reference normal) and the def
/// (SheetError naming "<context>.<field>"), appends the sheet to the store and returns
/// its index. The reference configuration is the mesh; the sheet starts there, at rest,
/// tension-free. Rebuild the gather (build_sheet_gather) after adding sheets.
int add_sheet(SheetStore& store, const SheetMesh& mesh, const SheetDef& def, const std::string& context = "sheet");

/// Sets the sheet's mass scaling (> 0) and recomputes its nodal masses
/// m_i = scaling rho_s sum_e A0_e / 3 and inverse masses.
void set_mass_scaling(SheetStore& store, int sheet, double mass_scaling);

/// inv_mass = 1 / mass for nodes with a free DOF, 0 otherwise (after motion changes).
void update_inverse_masses(SheetStore& store, int sheet);

}  // namespace voidspan::dem
