// Uniform cell grid over the bounding box of the spheres, binned by a counting sort
// (items of a cell are in ascending index order, so everything built from it is
// deterministic).
#pragma once

#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct CellGrid {
  double lo[3] = {0, 0, 0};
  double inv_h = 1.0;
  int n[3] = {1, 1, 1};
  std::vector<std::uint32_t>* cell_of = nullptr;     // per item
  std::vector<std::uint32_t>* cell_start = nullptr;  // n cells + 1
  std::vector<std::uint32_t>* cell_items = nullptr;  // items grouped by cell

  int coord(double v, int axis) const {
    int c = static_cast<int>((v - lo[axis]) * inv_h);
    return c < 0 ? 0 : (c >= n[axis] ? n[axis] - 1 : c);
  }
  std::uint32_t index(int ix, int iy, int iz) const {
    return static_cast<std::uint32_t>((ix * n[1] + iy) * n[2] + iz);
  }
};

/// Bins `count` points into cells of size >= h (h is enlarged if the grid would have
/// more than ~4 cells per item). Uses the scratch vectors given.
CellGrid bin_points(const double* x, const double* y, const double* z, std::size_t count, double h,
                    std::vector<std::uint32_t>& cell_of, std::vector<std::uint32_t>& cell_start,
                    std::vector<std::uint32_t>& cell_items);

}  // namespace voidspan::dem
