// Plain-text sheet mesh format (version 1), for meshes made by other tools:
//
//   # comment: everything after '#' on a line is ignored, as are blank lines
//   nodes <N>
//   x y z            N lines, reference position of node 0, 1, ... [m]
//   triangles <M>
//   i j k            M lines, 0-based node indices, counter-clockwise seen from the
//                    side the sheet's reference normal points to
//
// Keywords are lower case, the nodes section comes first, numbers are separated by
// blanks. Reading checks the syntax only (errors name the file and line); the geometry
// is checked by check_sheet_mesh when the sheet is built.
#pragma once

#include <iosfwd>
#include <string>

#include "dem_fem/sheet/sheet_mesh.h"

namespace voidspan::dem {

/// `source` names the input in messages ("mesh file 'a.txt'").
SheetMesh read_sheet_mesh(std::istream& in, const std::string& source);
SheetMesh read_sheet_mesh_file(const std::string& path);
/// Writes the format above (17 significant digits: a read-back is bitwise the same).
void write_sheet_mesh(std::ostream& out, const SheetMesh& mesh);

}  // namespace voidspan::dem
