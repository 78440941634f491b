#include "dem_fem/strain/strain_field.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace voidspan::dem::strain {

namespace {

/// det(I + D) - 1 as the sum of the invariants of D (tr, principal 2x2 minors, det): no
/// cancellation for small strains, unlike det(I + D) - 1 evaluated directly.
double det_identity_plus_minus_one(const std::array<double, 9>& d) {
  const double i1 = d[0] + d[4] + d[8];
  const double i2 = d[0] * d[4] - d[1] * d[3] + d[0] * d[8] - d[2] * d[6] + d[4] * d[8] - d[5] * d[7];
  const double i3 = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
                    d[2] * (d[3] * d[7] - d[4] * d[6]);
  return i1 + i2 + i3;
}

}  // namespace

StrainField volumetric_strain(const DelaunayMesh& mesh, std::span<const Vec3d> now) {
  if (now.size() != mesh.reference.size())
    throw std::invalid_argument("volumetric strain: " + std::to_string(now.size()) + " current positions for " +
                                std::to_string(mesh.reference.size()) + " reference points (the same bodies, in the same order)");
  for (std::size_t i = 0; i < now.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(now[i][c]))
        throw TessellationError("volumetric strain: current position " + std::to_string(i) + " is not finite");
  StrainField f;
  const std::size_t n = mesh.size();
  f.gradient.resize(n);
  f.eps_v.resize(n);
  f.dv_over_v.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    const auto& v = mesh.tets[t];
    // Displacement differences relative to vertex 0: u_a - u_0 = (y_a - y_0) - (x_a - x_0).
    double du[3][3];  // du[c][a-1]
    for (int a = 1; a < 4; ++a)
      for (int c = 0; c < 3; ++c)
        du[c][a - 1] = (now[v[a]][c] - now[v[0]][c]) - (mesh.reference[v[a]][c] - mesh.reference[v[0]][c]);
    const auto& inv = mesh.inverse_edges[t];
    std::array<double, 9>& d = f.gradient[t];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) d[3 * r + c] = du[r][0] * inv[c] + du[r][1] * inv[3 + c] + du[r][2] * inv[6 + c];
    f.eps_v[t] = d[0] + d[4] + d[8];
    f.dv_over_v[t] = det_identity_plus_minus_one(d);
    if (!(f.dv_over_v[t] > -1.0)) ++f.inverted;
  }
  return f;
}

bool Region::contains(const Vec3d& x) const {
  switch (kind) {
    case Kind::everything:
      return true;
    case Kind::box:
      return x[0] >= min_m[0] && x[0] <= max_m[0] && x[1] >= min_m[1] && x[1] <= max_m[1] && x[2] >= min_m[2] &&
             x[2] <= max_m[2];
    case Kind::vertical_cylinder: {
      const double dx = x[0] - centre_m[0], dy = x[1] - centre_m[1];
      return dx * dx + dy * dy <= radius_m * radius_m && x[2] >= z_min_m && x[2] <= z_max_m;
    }
  }
  return false;
}

std::string Region::describe() const {
  std::ostringstream os;
  auto v3 = [&](const Vec3d& v) { os << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")"; };
  switch (kind) {
    case Kind::everything:
      os << "every tetrahedron";
      break;
    case Kind::box:
      os << "tetrahedra with the reference centroid in the box ";
      v3(min_m);
      os << " - ";
      v3(max_m);
      os << " m";
      break;
    case Kind::vertical_cylinder:
      os << "tetrahedra with the reference centroid in the vertical cylinder of radius " << radius_m
         << " m about (" << centre_m[0] << ", " << centre_m[1] << ") m, z in [" << z_min_m << ", " << z_max_m
         << "] m";
      break;
  }
  return os.str();
}

Expansion expansion(const DelaunayMesh& mesh, const StrainField& field, std::span<const std::uint8_t> member) {
  if (member.size() != mesh.size() || field.size() != mesh.size())
    throw std::invalid_argument("expansion: the membership, field and mesh sizes differ");
  Expansion e;
  double all_ref = 0.0, all_now = 0.0, eps_sum = 0.0;
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    if (!member[t]) continue;
    ++e.tets;
    const double v = mesh.volume_m3[t], dv = v * field.dv_over_v[t];
    all_ref += v;
    all_now += v + dv;
    if (mesh.flags[t] & kExcluded) {
      ++e.excluded;
      continue;
    }
    e.reference_volume_m3 += v;
    e.current_volume_m3 += v + dv;
    eps_sum += v * field.eps_v[t];
  }
  if (all_ref > 0) {
    e.excluded_volume_fraction = (all_ref - e.reference_volume_m3) / all_ref;
    e.expansion_coefficient_all = all_now / all_ref;
  }
  if (e.reference_volume_m3 > 0) {
    e.expansion_coefficient = e.current_volume_m3 / e.reference_volume_m3;
    e.mean_dv_over_v = e.expansion_coefficient - 1.0;
    e.mean_eps_v = eps_sum / e.reference_volume_m3;
  }
  return e;
}

std::vector<std::uint8_t> region_members(const DelaunayMesh& mesh, const Region& region) {
  std::vector<std::uint8_t> in(mesh.size(), 0);
  for (std::size_t t = 0; t < mesh.size(); ++t) in[t] = region.contains(mesh.centroid[t]) ? 1 : 0;
  return in;
}

Expansion region_expansion(const DelaunayMesh& mesh, const StrainField& field, const Region& region) {
  const auto in = region_members(mesh, region);
  return expansion(mesh, field, in);
}

std::vector<std::uint8_t> dilated_zone(const DelaunayMesh& mesh, const StrainField& field, double threshold,
                                       const Region& seed) {
  const std::size_t n = mesh.size();
  auto dilated = [&](std::size_t t) { return !(mesh.flags[t] & kExcluded) && field.dv_over_v[t] > threshold; };
  std::vector<std::uint8_t> zone(n, 0);
  std::vector<std::int32_t> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (zone[s] || !dilated(s) || !seed.contains(mesh.centroid[s])) continue;
    zone[s] = 1;
    stack.push_back(static_cast<std::int32_t>(s));
    while (!stack.empty()) {  // flood fill across faces
      const std::int32_t t = stack.back();
      stack.pop_back();
      for (std::int32_t nb : mesh.neighbours[t])
        if (nb >= 0 && !zone[nb] && dilated(static_cast<std::size_t>(nb))) {
          zone[nb] = 1;
          stack.push_back(nb);
        }
    }
  }
  return zone;
}

}  // namespace voidspan::dem::strain
