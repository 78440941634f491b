// User input of one sheet: material, fibre families, reference frame, loads. The mesh
// and the supports are given separately (sheet_mesh*.h, sheet_supports.h).
#pragma once

#include <string>
#include <vector>

#include "dem_fem/sheet/fibre_families.h"
#include "dem_fem/sheet/sheet_store.h"

namespace voidspan::dem {

struct SheetDef {
  std::string name;                   ///< for messages and output
  std::vector<FibreGroupDef> fibres;  ///< at least one group (fibre_families.h)
  double areal_mass_kg_per_m2 = 0.5;  ///< rho_s > 0 (geotextiles 0.2-1 kg/m^2)
  double thickness_m = 0.005;         ///< e > 0: the contact body only (no bending)
  /// Nodal masses are mass_scaling rho_s A / 3 (> 0; > 1 for quasi-static runs whose
  /// step is set by the particles, physics.md decision 6; see sheet_time_step.h).
  /// Gravity always uses the physical rho_s.
  double mass_scaling = 1.0;
  /// Fibre angle 0 direction in the reference configuration: projected onto each
  /// triangle's plane (for a flat sheet in the plane, it is used as is). Must not be
  /// parallel to reference_normal.
  SheetVec3 fibre_axis{1.0, 0.0, 0.0};
  /// Triangles must face this way; fibre angles turn counter-clockwise about it
  /// (from fibre_axis towards reference_normal x fibre_axis).
  SheetVec3 reference_normal{0.0, 0.0, 1.0};
  SheetLoads loads;
  /// Nodes closer than this are duplicates [m]; 0 = 1e-9 x the mesh bounding-box diagonal.
  double duplicate_tolerance_m = 0.0;
};

}  // namespace voidspan::dem
