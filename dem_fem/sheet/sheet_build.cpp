#include "dem_fem/sheet/sheet_build.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "dem_fem/sheet/sheet_error.h"

namespace voidspan::dem {

namespace {

/// |fibre_axis projected on a triangle| / |fibre_axis| below this: the fibre direction
/// of that triangle is undefined (triangle nearly perpendicular to the axis).
constexpr double kMinProjectedAxis = 1e-6;

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void require_positive(double v, const std::string& f, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) throw SheetError(f, num(v) + ": must be > 0 and finite [" + unit + "]");
}

/// (cos, sin) of an orientation in [0, 180) deg, exact at 0 and 90 deg so that families
/// along the axes do not pick up a 1e-17 component of the other axis.
std::pair<double, double> cos_sin_deg(double deg) {
  if (deg == 0.0) return {1.0, 0.0};
  if (deg == 90.0) return {0.0, 1.0};
  const double r = deg * (std::numbers::pi / 180.0);
  return {std::cos(r), std::sin(r)};
}

void check_def(const SheetDef& d, const std::string& c) {
  require_positive(d.areal_mass_kg_per_m2, c + ".areal_mass_kg_per_m2", "kg/m^2");
  require_positive(d.thickness_m, c + ".thickness_m", "m");
  require_positive(d.mass_scaling, c + ".mass_scaling", "-");
  const double na = svec::norm(d.fibre_axis), nn = svec::norm(d.reference_normal);
  if (!(na > 0.0) || !std::isfinite(na)) throw SheetError(c + ".fibre_axis", "must be a non-zero finite vector");
  if (!(nn > 0.0) || !std::isfinite(nn)) throw SheetError(c + ".reference_normal", "must be a non-zero finite vector");
  if (svec::norm(svec::cross(d.fibre_axis, d.reference_normal)) <= kMinProjectedAxis * na * nn)
    throw SheetError(c + ".fibre_axis",
                     "must not be parallel to reference_normal (it gives the in-plane 0 deg direction)");
  for (double v : d.loads.dead_load_Pa)
    if (!std::isfinite(v)) throw SheetError(c + ".loads.dead_load_Pa", "must be finite");
  if (!std::isfinite(d.loads.follower_pressure_Pa))
    throw SheetError(c + ".loads.follower_pressure_Pa", "must be finite");
  if (!(d.duplicate_tolerance_m >= 0.0)) throw SheetError(c + ".duplicate_tolerance_m", "must be >= 0");
}

/// Reference data of one triangle: A0 and c_ik for every family (fem-dem §1.1), in the
/// triangle's own orthonormal frame (a = fibre_axis projected on its plane, b = n x a).
void reference_data(const SheetVec3 p[3], const SheetDef& d, const std::vector<FibreFamily>& fams, double& a0,
                    SheetStore& s, const SheetInfo& info, std::size_t e, const std::string& f) {
  const SheetVec3 n2 = svec::cross(svec::sub(p[1], p[0]), svec::sub(p[2], p[0]));
  const SheetVec3 n = svec::scale(n2, 1.0 / svec::norm(n2));
  const SheetVec3 ap = svec::sub(d.fibre_axis, svec::scale(n, svec::dot(d.fibre_axis, n)));
  const double la = svec::norm(ap);
  if (!(la > kMinProjectedAxis * svec::norm(d.fibre_axis)))
    throw SheetError(f, "is perpendicular to the sheet's fibre_axis: its 0 deg fibre direction is undefined");
  const SheetVec3 a = svec::scale(ap, 1.0 / la);
  const SheetVec3 b = svec::cross(n, a);
  double X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    const SheetVec3 r = svec::sub(p[i], p[0]);
    X[i] = svec::dot(r, a);
    Y[i] = svec::dot(r, b);
  }
  const double two_a = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  a0 = 0.5 * two_a;
  const double g[3][2] = {{(Y[1] - Y[2]) / two_a, (X[2] - X[1]) / two_a},
                          {(Y[2] - Y[0]) / two_a, (X[0] - X[2]) / two_a},
                          {(Y[0] - Y[1]) / two_a, (X[1] - X[0]) / two_a}};
  for (std::size_t k = 0; k < fams.size(); ++k) {
    const auto [cs, sn] = cos_sin_deg(fams[k].orientation_deg);
    const std::size_t ef = element_family_index(info, e, k);
    s.c0[ef] = g[0][0] * cs + g[0][1] * sn;
    s.c1[ef] = g[1][0] * cs + g[1][1] * sn;
    s.c2[ef] = g[2][0] * cs + g[2][1] * sn;
    s.stretch[ef] = 1.0;
  }
}

template <class V>
void grow(V& v, std::size_t n, typename V::value_type fill) {
  v.resize(v.size() + n, fill);
}

}  // namespace

int add_sheet(SheetStore& s, const SheetMesh& mesh, const SheetDef& d, const std::string& c) {
  check_def(d, c);
  MeshCheckDef mc;
  mc.reference_normal = d.reference_normal;
  mc.duplicate_tolerance_m = d.duplicate_tolerance_m;
  check_sheet_mesh(mesh, mc, c + ".mesh");
  const std::vector<FibreFamily> fams = resolve_fibre_families(d.fibres, c + ".fibres");
  constexpr auto kMax = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 3);
  if (s.node_count() + mesh.nodes.size() > kMax || s.element_count() + mesh.triangles.size() > kMax)
    throw SheetError(c + ".mesh", "too large for 32-bit indices");

  SheetInfo info;
  info.name = d.name;
  info.node_first = static_cast<std::int32_t>(s.node_count());
  info.node_count = static_cast<std::int32_t>(mesh.nodes.size());
  info.element_first = static_cast<std::int32_t>(s.element_count());
  info.element_count = static_cast<std::int32_t>(mesh.triangles.size());
  info.family_first = static_cast<std::int32_t>(s.families.size());
  info.family_count = static_cast<std::int32_t>(fams.size());
  info.ef_first = s.element_family_count();
  info.areal_mass_kg_per_m2 = d.areal_mass_kg_per_m2;
  info.thickness_m = d.thickness_m;
  info.mass_scaling = d.mass_scaling;
  info.loads = d.loads;
  const auto sheet = static_cast<std::int32_t>(s.sheets.size());

  const std::size_t nn = mesh.nodes.size(), ne = mesh.triangles.size(), nf = fams.size();
  s.for_each_node_array([&](auto& v) { grow(v, nn, 0); });
  s.for_each_element_array([&](auto& v) { grow(v, ne, 0); });
  s.for_each_element_family_array([&](auto& v) { grow(v, ne * nf, 0); });
  for (std::size_t i = 0; i < nn; ++i) {
    const std::size_t g = info.node_first + i;
    s.x[g] = s.x_ref[g] = mesh.nodes[i][0];
    s.y[g] = s.y_ref[g] = mesh.nodes[i][1];
    s.z[g] = s.z_ref[g] = mesh.nodes[i][2];
    s.node_sheet[g] = sheet;
  }
  for (std::size_t t = 0; t < ne; ++t) {
    const std::size_t e = info.element_first + t;
    const auto& tr = mesh.triangles[t];
    s.n0[e] = info.node_first + tr[0];
    s.n1[e] = info.node_first + tr[1];
    s.n2[e] = info.node_first + tr[2];
    s.element_sheet[e] = sheet;
    const SheetVec3 p[3] = {mesh.nodes[tr[0]], mesh.nodes[tr[1]], mesh.nodes[tr[2]]};
    reference_data(p, d, fams, s.area0[e], s, info, e, c + ".mesh.triangles[" + std::to_string(t) + "]");
    for (std::int32_t i : tr) s.area[info.node_first + i] += s.area0[e] / 3.0;
  }
  s.sheets.push_back(info);
  s.families.insert(s.families.end(), fams.begin(), fams.end());
  set_mass_scaling(s, sheet, d.mass_scaling);
  return sheet;
}

void set_mass_scaling(SheetStore& s, int sheet, double mass_scaling) {
  require_positive(mass_scaling, "mass_scaling", "-");
  SheetInfo& info = s.sheets.at(static_cast<std::size_t>(sheet));
  info.mass_scaling = mass_scaling;
  for (std::int32_t i = info.node_first; i < info.node_first + info.node_count; ++i)
    s.mass[i] = mass_scaling * info.areal_mass_kg_per_m2 * s.area[i];
  update_inverse_masses(s, sheet);
}

void update_inverse_masses(SheetStore& s, int sheet) {
  const SheetInfo& info = s.sheets.at(static_cast<std::size_t>(sheet));
  constexpr auto kFree = static_cast<std::uint8_t>(Motion::free);
  for (std::int32_t i = info.node_first; i < info.node_first + info.node_count; ++i) {
    const bool any_free = s.motion_x[i] == kFree || s.motion_y[i] == kFree || s.motion_z[i] == kFree;
    s.inv_mass[i] = any_free ? 1.0 / s.mass[i] : 0.0;
  }
}

}  // namespace voidspan::dem
