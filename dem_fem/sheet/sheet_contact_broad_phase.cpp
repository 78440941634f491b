#include "dem_fem/sheet/sheet_contact_broad_phase.h"

#include "dem_fem/sheet/sheet_contact_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace voidspan::dem {

using namespace scv;

namespace {

/// Below this many items a loop runs on one thread: a parallel region costs more than the
/// work (and on a loaded machine a descheduled team member stalls it for a time slice).
constexpr std::size_t kParallelMin = 4096;

int cell_coord(const SheetBroadPhase& bp, double v, int a) {
  const double f = std::floor((v - bp.lo[a]) * bp.inv_h);
  return f < 0.0 ? 0 : (f >= bp.n[a] ? bp.n[a] - 1 : static_cast<int>(f));
}

std::size_t cell_index(const SheetBroadPhase& bp, int ix, int iy, int iz) {
  return (static_cast<std::size_t>(ix) * static_cast<std::size_t>(bp.n[1]) + static_cast<std::size_t>(iy)) *
             static_cast<std::size_t>(bp.n[2]) +
         static_cast<std::size_t>(iz);
}

/// Calls f(cell) for every cell the box (inflated by r) overlaps.
template <class F>
void for_cells_of_box(const SheetBroadPhase& bp, const double* box, double r, F&& f) {
  int c0[3], c1[3];
  for (int a = 0; a < 3; ++a) {
    c0[a] = cell_coord(bp, box[a] - r, a);
    c1[a] = cell_coord(bp, box[3 + a] + r, a);
  }
  for (int ix = c0[0]; ix <= c1[0]; ++ix)
    for (int iy = c0[1]; iy <= c1[1]; ++iy)
      for (int iz = c0[2]; iz <= c1[2]; ++iz) f(cell_index(bp, ix, iy, iz));
}

/// Sets the grid over the triangle boxes inflated by r_max: cell size the mean box
/// extent, enlarged until there are at most ~4 cells per triangle (a thin sheet spans one
/// or two cells across its thickness).
void set_grid(SheetBroadPhase& bp, std::size_t nt, double r_max) {
  double lo[3], hi[3], mean = 0.0;
  for (int a = 0; a < 3; ++a) {
    lo[a] = bp.box[a] - r_max;
    hi[a] = bp.box[3 + a] + r_max;
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const double* b = &bp.box[6 * t];
    double ext = 0.0;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], b[a] - r_max);
      hi[a] = std::max(hi[a], b[3 + a] + r_max);
      ext = std::max(ext, b[3 + a] - b[a] + 2.0 * r_max);
    }
    mean += ext;
  }
  double h = mean / static_cast<double>(nt);
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("sheet broad phase: degenerate or non-finite sheet boxes");
  const double max_cells = 4.0 * static_cast<double>(nt) + 64.0;
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= std::max(1.0, std::ceil((hi[a] - lo[a]) / h));
    if (cells <= max_cells) break;
    h *= 1.25;
  }
  for (int a = 0; a < 3; ++a) {
    bp.lo[a] = lo[a];
    bp.n[a] = static_cast<int>(std::max(1.0, std::ceil((hi[a] - lo[a]) / h)));
  }
  bp.inv_h = 1.0 / h;
}

}  // namespace

void sheet_triangle_box(const SheetTopology& topo, const SheetNodesView& nodes, std::span<const SheetProps> sheets,
                        std::uint32_t t, double skin, double box[6]) {
  const auto& tv = topo.tri[t];
  const double pad = 0.5 * sheets[topo.tri_sheet[t]].thickness + skin;
  const V3 a = nodes.pos(tv[0]), b = nodes.pos(tv[1]), c = nodes.pos(tv[2]);
  box[0] = std::min({a.x, b.x, c.x}) - pad;
  box[1] = std::min({a.y, b.y, c.y}) - pad;
  box[2] = std::min({a.z, b.z, c.z}) - pad;
  box[3] = std::max({a.x, b.x, c.x}) + pad;
  box[4] = std::max({a.y, b.y, c.y}) + pad;
  box[5] = std::max({a.z, b.z, c.z}) + pad;
}

namespace {

/// The listing rule (header): the box test first (cheap, and the exact rule implies it),
/// then the exact distance from the centre to the triangle.
bool listed(const SheetBroadPhase& bp, const SheetTopology& topo, const SheetNodesView& nodes,
            std::span<const SheetProps> sheets, std::uint32_t t, V3 c, double r) {
  if (!sphere_in_sheet_box(&bp.box[6 * t], c, r)) return false;
  const auto& tv = topo.tri[t];
  const TriangleClosestPoint cp = closest_point_on_triangle(nodes.pos(tv[0]), nodes.pos(tv[1]), nodes.pos(tv[2]), c);
  const double reach = r + 0.5 * sheets[topo.tri_sheet[t]].thickness + bp.skin;
  return norm2(c - cp.q) <= reach * reach;
}

}  // namespace

void build_sheet_broad_phase(SheetBroadPhase& bp, const SheetTopology& topo, const SheetNodesView& nodes,
                             std::span<const SheetProps> sheets, const SheetSpheresView& spheres, double skin) {
  if (!(skin >= 0.0)) throw std::invalid_argument("sheet broad phase: skin must be >= 0");
  const std::size_t nt = topo.n_tris(), ns = spheres.size();
  bp.skin = skin;
  bp.built = true;
  ++bp.builds;
  bp.sx0.assign(spheres.x.begin(), spheres.x.end());
  bp.sy0.assign(spheres.y.begin(), spheres.y.end());
  bp.sz0.assign(spheres.z.begin(), spheres.z.end());
  bp.sr0.assign(spheres.radius.begin(), spheres.radius.end());
  bp.nx0.assign(nodes.x.begin(), nodes.x.end());
  bp.ny0.assign(nodes.y.begin(), nodes.y.end());
  bp.nz0.assign(nodes.z.begin(), nodes.z.end());
  bp.sphere.clear();
  bp.begin.assign(1, 0);
  bp.tri.clear();
  if (nt == 0 || ns == 0) return;

  double r_max = 0.0;
  for (double r : spheres.radius) r_max = std::max(r_max, r);
  bp.box.resize(6 * nt);
#pragma omp parallel for schedule(static) if (nt > kParallelMin)
  for (std::size_t t = 0; t < nt; ++t)
    sheet_triangle_box(topo, nodes, sheets, static_cast<std::uint32_t>(t), skin, &bp.box[6 * t]);
  set_grid(bp, nt, r_max);

  // Counting sort of the triangles into the cells their box + r_max overlaps; triangles
  // are visited in ascending order, so every cell lists them ascending.
  const std::size_t ncell = static_cast<std::size_t>(bp.n[0]) * static_cast<std::size_t>(bp.n[1]) *
                            static_cast<std::size_t>(bp.n[2]);
  bp.cell_start.assign(ncell + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) for_cells_of_box(bp, &bp.box[6 * t], r_max, [&](std::size_t c) { ++bp.cell_start[c + 1]; });
  for (std::size_t c = 0; c < ncell; ++c) bp.cell_start[c + 1] += bp.cell_start[c];
  bp.cell_tri.resize(bp.cell_start[ncell]);
  bp.count.assign(bp.cell_start.begin(), bp.cell_start.end() - 1);  // fill cursors
  for (std::size_t t = 0; t < nt; ++t)
    for_cells_of_box(bp, &bp.box[6 * t], r_max,
                     [&](std::size_t c) { bp.cell_tri[bp.count[c]++] = static_cast<std::uint32_t>(t); });

  // A sphere sees the triangles of the cell of its centre (each listed once there).
  auto cell_of = [&](std::size_t s, std::size_t& cell) {
    const V3 c = spheres.pos(s);
    const double p[3] = {c.x, c.y, c.z};
    for (int a = 0; a < 3; ++a) {
      const double f = (p[a] - bp.lo[a]) * bp.inv_h;
      if (!(f >= 0.0 && f < bp.n[a])) return false;  // outside every box + r_max (or NaN)
    }
    cell = cell_index(bp, cell_coord(bp, c.x, 0), cell_coord(bp, c.y, 1), cell_coord(bp, c.z, 2));
    return true;
  };
  bp.count.assign(ns, 0);
#pragma omp parallel for schedule(dynamic, 256) if (ns > kParallelMin)
  for (std::size_t s = 0; s < ns; ++s) {
    std::size_t cell = 0;
    if (!cell_of(s, cell)) continue;
    const V3 c = spheres.pos(s);
    std::uint32_t m = 0;
    for (std::uint32_t k = bp.cell_start[cell]; k < bp.cell_start[cell + 1]; ++k)
      m += listed(bp, topo, nodes, sheets, bp.cell_tri[k], c, spheres.radius[s]) ? 1u : 0u;
    bp.count[s] = m;
  }
  std::size_t total = 0;
  for (std::size_t s = 0; s < ns; ++s)
    if (bp.count[s] > 0) {
      bp.sphere.push_back(static_cast<std::uint32_t>(s));
      total += bp.count[s];
      if (total >= 0xffffffffu) throw std::length_error("sheet broad phase: more than 2^32 candidate pairs");
      bp.begin.push_back(static_cast<std::uint32_t>(total));
    }
  bp.tri.resize(total);
  const std::size_t nw = bp.sphere.size();
#pragma omp parallel for schedule(dynamic, 64) if (nw > kParallelMin / 8)
  for (std::size_t k = 0; k < nw; ++k) {
    const std::size_t s = bp.sphere[k];
    std::size_t cell = 0;
    cell_of(s, cell);
    const V3 c = spheres.pos(s);
    std::uint32_t out = bp.begin[k];
    for (std::uint32_t j = bp.cell_start[cell]; j < bp.cell_start[cell + 1]; ++j)
      if (listed(bp, topo, nodes, sheets, bp.cell_tri[j], c, spheres.radius[s])) bp.tri[out++] = bp.cell_tri[j];
  }
}

bool sheet_broad_phase_valid(const SheetBroadPhase& bp, const SheetNodesView& nodes, const SheetSpheresView& spheres) {
  if (!bp.built || bp.sx0.size() != spheres.size() || bp.nx0.size() != nodes.size()) return false;
  const std::size_t ns = spheres.size(), nn = nodes.size();
  double ds = 0.0, dn2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : ds) if (ns > kParallelMin)
  for (std::size_t s = 0; s < ns; ++s) {
    const double dx = spheres.x[s] - bp.sx0[s], dy = spheres.y[s] - bp.sy0[s], dz = spheres.z[s] - bp.sz0[s];
    const double m = std::sqrt(dx * dx + dy * dy + dz * dz) + std::max(0.0, spheres.radius[s] - bp.sr0[s]);
    ds = std::max(ds, m);
  }
#pragma omp parallel for schedule(static) reduction(max : dn2) if (nn > kParallelMin)
  for (std::size_t i = 0; i < nn; ++i) {
    const double dx = nodes.x[i] - bp.nx0[i], dy = nodes.y[i] - bp.ny0[i], dz = nodes.z[i] - bp.nz0[i];
    dn2 = std::max(dn2, dx * dx + dy * dy + dz * dz);
  }
  return ds + std::sqrt(dn2) <= bp.skin;
}

bool refresh_sheet_broad_phase(SheetBroadPhase& bp, const SheetTopology& topo, const SheetNodesView& nodes,
                               std::span<const SheetProps> sheets, const SheetSpheresView& spheres, double skin) {
  if (bp.built && bp.skin == skin && sheet_broad_phase_valid(bp, nodes, spheres)) return false;
  build_sheet_broad_phase(bp, topo, nodes, sheets, spheres, skin);
  return true;
}

}  // namespace voidspan::dem
