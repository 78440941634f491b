// One sheet of a scene, as the scene reader resolves it (docs/config-scene.md,
// "sheets[]"): the sheet's own def, its reference mesh (generated or read by the
// reader), its supports in order, and the contact properties of its two faces.
#pragma once

#include <string>
#include <vector>

#include "dem_fem/sheet/sheet_contact_views.h"
#include "dem_fem/sheet/sheet_def.h"
#include "dem_fem/sheet/sheet_mesh.h"
#include "dem_fem/sheet/sheet_supports.h"

namespace voidspan::dem {

struct SheetSceneDef {
  /// JSON pointer of the sheet in the scene ("/sheets/0"): SheetErrors raised while the
  /// engine builds it are reported under it (sheet_field_pointer).
  std::string pointer = "/sheets/0";
  /// Where the mesh came from when it was read from a file (for messages), else empty.
  std::string mesh_file;
  SheetDef def;
  SheetMesh mesh;
  std::vector<SupportDef> supports;
  SheetProps contact;  ///< thickness is taken from def.thickness_m
  /// Scale the sheet's nodal masses up so that the sheet does not set the time step
  /// (physics.md decision 6); the factor is reported.
  bool auto_mass_scaling = false;
  /// A particle may start overlapping the sheet's contact body by at most this [m]
  /// (round-off of a generated packing); more is an input error.
  double initial_overlap_tolerance_m = 1e-6;
};

}  // namespace voidspan::dem
