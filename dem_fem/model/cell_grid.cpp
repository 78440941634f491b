#include "dem_fem/model/cell_grid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem_fem/def/errors.h"

namespace voidspan::dem {

CellGrid bin_points(const double* x, const double* y, const double* z, std::size_t count, double h,
                    std::vector<std::uint32_t>& cell_of, std::vector<std::uint32_t>& cell_start,
                    std::vector<std::uint32_t>& cell_items) {
  CellGrid g;
  double hi[3] = {0, 0, 0};
  if (count > 0) {
    g.lo[0] = hi[0] = x[0];
    g.lo[1] = hi[1] = y[0];
    g.lo[2] = hi[2] = z[0];
  }
  for (std::size_t k = 0; k < count; ++k) {
    const double c[3] = {x[k], y[k], z[k]};
    for (int a = 0; a < 3; ++a) {
      g.lo[a] = std::min(g.lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  // A cell size of 0/NaN/Inf or a non-finite extent can never give a bounded grid (the
  // enlargement below would loop forever): fail loudly instead of hanging.
  auto fail = [&](const char* why) {
    std::ostringstream os;
    os << "neighbour grid: " << why << " (cell size " << h << " m, extent [" << g.lo[0] << ", " << hi[0] << "] x ["
       << g.lo[1] << ", " << hi[1] << "] x [" << g.lo[2] << ", " << hi[2] << "] m, " << count << " points)";
    throw SimulationFailure(os.str());
  };
  if (!(h > 0.0) || !std::isfinite(h)) fail("cell size must be finite and > 0 (/neighbors/skin_m, particle radii)");
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(g.lo[a]) || !std::isfinite(hi[a]) || !std::isfinite(hi[a] - g.lo[a]))
      fail("particle positions are not finite");
  // Bound the cell count by ~4 per item so sparse scenes do not allocate huge grids.
  const double max_cells = 4.0 * static_cast<double>(count) + 64.0;
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= std::floor((hi[a] - g.lo[a]) / h) + 1.0;
    if (cells <= max_cells) break;
    if (!(cells > max_cells)) fail("cell count is not a number");
    h *= 1.26;
    if (!std::isfinite(h)) fail("no finite cell size bounds the cell count");
  }
  g.inv_h = 1.0 / h;
  for (int a = 0; a < 3; ++a) g.n[a] = static_cast<int>(std::floor((hi[a] - g.lo[a]) / h)) + 1;
  const std::size_t ncell = static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2];
  cell_of.resize(count);
  cell_start.assign(ncell + 1, 0);
  cell_items.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t c = g.index(g.coord(x[k], 0), g.coord(y[k], 1), g.coord(z[k], 2));
    cell_of[k] = c;
    ++cell_start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
  for (std::size_t k = 0; k < count; ++k) cell_items[fill[cell_of[k]]++] = static_cast<std::uint32_t>(k);
  g.cell_of = &cell_of;
  g.cell_start = &cell_start;
  g.cell_items = &cell_items;
  return g;
}

}  // namespace voidspan::dem
