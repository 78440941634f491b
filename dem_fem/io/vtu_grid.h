// The pieces every .vtu writer shares: one unstructured grid of same-type cells with
// named point and cell arrays, written ASCII through write_file_atomically. Used by
// vtu_writer.cpp and by the post-processing writers above io/ (strain/strain_vtu.cpp).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem::io::vtu {

// VTK cell type codes (vtkCellType.h).
constexpr int kVertex = 1;
constexpr int kLine = 3;
constexpr int kTriangle = 5;
constexpr int kPolygon = 7;
constexpr int kTetra = 10;

/// Shortest round-trip form of a double; integers as they are.
void put(std::ostream& os, double v);
void put(std::ostream& os, std::int64_t v);

/// One <DataArray>: `value(i, c)` gives component c of tuple i.
struct Array {
  std::string name;
  std::string type;  // "Float64", "Int64" or "UInt8" (cell types, as VTK writes them)
  int components = 1;
  std::function<void(std::ostream&, std::size_t, int)> value;
};

/// An unstructured grid whose cells all have the same type; `cell_points(i)` lists cell i's
/// point indices (cells are contiguous ranges when `cell_sizes` is uniform).
struct Grid {
  std::size_t points = 0;
  std::function<Vec3d(std::size_t)> point;
  std::vector<std::int64_t> cell_sizes;    // points per cell; cells use consecutive points ...
  std::vector<std::int64_t> connectivity;  // ... unless this lists them (shared points: a mesh)
  int cell_type = kVertex;
  std::vector<Array> point_data, cell_data;
};

/// Writes `g` to `path` (write-then-rename); std::runtime_error naming the file on failure.
void write_grid(const std::string& path, const Grid& g);

}  // namespace voidspan::dem::io::vtu
