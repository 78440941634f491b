#include "dem_fem/sheet/sheet_mesh_generate.h"

#include <cmath>
#include <numbers>

#include "dem_fem/sheet/sheet_error.h"

namespace voidspan::dem {

namespace {

/// Meshes are generated once: a loose tolerance on the user's axes is enough.
constexpr double kAxisTolerance = 1e-9;

void check_axes(const SheetVec3& u, const SheetVec3& v, const std::string& c) {
  if (std::fabs(svec::norm(u) - 1.0) > kAxisTolerance) throw SheetError(c + ".axis_u", "must be a unit vector");
  if (std::fabs(svec::norm(v) - 1.0) > kAxisTolerance) throw SheetError(c + ".axis_v", "must be a unit vector");
  if (std::fabs(svec::dot(u, v)) > kAxisTolerance) throw SheetError(c + ".axis_v", "must be orthogonal to axis_u");
}

SheetVec3 point(const SheetVec3& o, const SheetVec3& u, const SheetVec3& v, double a, double b) {
  return {o[0] + a * u[0] + b * v[0], o[1] + a * u[1] + b * v[1], o[2] + a * u[2] + b * v[2]};
}

int cell_count(int given, double length, double h, const std::string& f) {
  if (given > 0) return given;
  if (given < 0) throw SheetError(f, std::to_string(given) + ": must be >= 1 (or 0 with element_size_m)");
  if (!(h > 0.0)) throw SheetError(f, "is 0: give it, or element_size_m > 0");
  return std::max(1, static_cast<int>(std::ceil(length / h - 1e-9)));
}

}  // namespace

SheetMesh rectangular_sheet_mesh(const RectangularMeshDef& d, const std::string& c) {
  check_axes(d.axis_u, d.axis_v, c);
  if (!(d.length_u_m > 0.0) || !std::isfinite(d.length_u_m)) throw SheetError(c + ".length_u_m", "must be > 0");
  if (!(d.length_v_m > 0.0) || !std::isfinite(d.length_v_m)) throw SheetError(c + ".length_v_m", "must be > 0");
  const int nu = cell_count(d.cells_u, d.length_u_m, d.element_size_m, c + ".cells_u");
  const int nv = cell_count(d.cells_v, d.length_v_m, d.element_size_m, c + ".cells_v");
  const double du = d.length_u_m / nu, dv = d.length_v_m / nv;
  SheetMesh m;
  // i * du, not a running sum: the far edge lands exactly on length (supports select it).
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      m.nodes.push_back(
          point(d.origin, d.axis_u, d.axis_v, i == nu ? d.length_u_m : i * du, j == nv ? d.length_v_m : j * dv));
  const auto id = [nu](int i, int j) { return static_cast<std::int32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const std::int32_t a = id(i, j), b = id(i + 1, j), e = id(i + 1, j + 1), f = id(i, j + 1);
      if (d.pattern == DiagonalPattern::crossed) {
        const auto centre = static_cast<std::int32_t>(m.nodes.size());
        m.nodes.push_back(point(d.origin, d.axis_u, d.axis_v, (i + 0.5) * du, (j + 0.5) * dv));
        m.triangles.push_back({a, b, centre});
        m.triangles.push_back({b, e, centre});
        m.triangles.push_back({e, f, centre});
        m.triangles.push_back({f, a, centre});
      } else if (d.pattern == DiagonalPattern::uniform || (i + j) % 2 == 0) {
        m.triangles.push_back({a, b, e});  // diagonal a-e
        m.triangles.push_back({a, e, f});
      } else {
        m.triangles.push_back({a, b, f});  // diagonal b-f
        m.triangles.push_back({b, e, f});
      }
    }
  return m;
}

SheetMesh disc_sheet_mesh(const DiscMeshDef& d, const std::string& c) {
  check_axes(d.axis_u, d.axis_v, c);
  if (!(d.radius_m > 0.0) || !std::isfinite(d.radius_m)) throw SheetError(c + ".radius_m", "must be > 0");
  if (d.rings < 1) throw SheetError(c + ".rings", std::to_string(d.rings) + ": must be >= 1");
  SheetMesh m;
  m.nodes.push_back(d.centre);
  const auto first = [](int j) { return j == 0 ? 0 : 1 + 3 * j * (j - 1); };  // first node of ring j
  const auto count = [](int j) { return j == 0 ? 1 : 6 * j; };
  for (int j = 1; j <= d.rings; ++j) {
    const double r = j == d.rings ? d.radius_m : d.radius_m * j / d.rings;
    for (int k = 0; k < count(j); ++k) {
      const double phi = 2.0 * std::numbers::pi * k / count(j);
      m.nodes.push_back(point(d.centre, d.axis_u, d.axis_v, r * std::cos(phi), r * std::sin(phi)));
    }
  }
  // Band between ring j-1 and ring j: walk both rings counter-clockwise, always
  // advancing the ring whose next node comes first in angle (k / count as the angle
  // fraction, compared exactly in integers: ka+1 / ni < kb+1 / no).
  for (int j = 1; j <= d.rings; ++j) {
    const int ni = count(j - 1), no = count(j), fi = first(j - 1), fo = first(j);
    const auto in = [&](int k) { return static_cast<std::int32_t>(fi + (ni == 1 ? 0 : k % ni)); };
    const auto out = [&](int k) { return static_cast<std::int32_t>(fo + k % no); };
    int ka = 0, kb = 0;
    while (ka < (ni == 1 ? 0 : ni) || kb < no) {
      const bool advance_inner =
          ni > 1 && ka < ni && (kb == no || static_cast<long>(ka + 1) * no < static_cast<long>(kb + 1) * ni);
      if (advance_inner) {
        m.triangles.push_back({in(ka), out(kb), in(ka + 1)});
        ++ka;
      } else {
        m.triangles.push_back({in(ka), out(kb), out(kb + 1)});
        ++kb;
      }
    }
  }
  return m;
}

}  // namespace voidspan::dem
