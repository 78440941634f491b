#include "sheet_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace voidspan::cli {
namespace {

using dem::Vec3d;

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d unit(const Vec3d& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec3d{a[0] / n, a[1] / n, a[2] / n} : Vec3d{0, 0, 0};
}

/// Distinct values of `v` (sorted), merging those closer than `tol`.
std::vector<double> distinct(std::vector<double> v, double tol) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  return out;
}

/// Index of the column whose value is nearest to x (columns sorted).
std::size_t nearest(const std::vector<double>& cols, double x) {
  auto it = std::lower_bound(cols.begin(), cols.end(), x);
  if (it == cols.end()) return cols.size() - 1;
  if (it == cols.begin()) return 0;
  return (x - *(it - 1) < *it - x) ? static_cast<std::size_t>(it - cols.begin() - 1) : static_cast<std::size_t>(it - cols.begin());
}

}  // namespace

double SheetProfile::at(const std::vector<double>& v, double x) const {
  if (x_m.empty() || v.size() != x_m.size()) return std::numeric_limits<double>::quiet_NaN();
  if (x <= x_m.front()) return v.front();
  if (x >= x_m.back()) return v.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(x_m.begin(), x_m.end(), x) - x_m.begin());
  const double t = (x - x_m[k - 1]) / (x_m[k] - x_m[k - 1]);
  return v[k - 1] + t * (v[k] - v[k - 1]);
}

SheetProfile extract_sheet_profile(const dem::SheetOutput& sheet, const std::vector<dem::ContactRecord>& contacts,
                                   const SheetProfileSpec& spec, const std::vector<Vec3d>& reference) {
  SheetProfile p;
  const std::size_t n = sheet.position.size();
  if (n == 0) return p;
  // Reference (undeformed) positions: the mesh as built.
  std::vector<Vec3d> ref(n), u(n);
  double x_lo = 1e300, x_hi = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    ref[i] = sub(sheet.position[i], sheet.displacement[i]);
    u[i] = reference.size() == n ? sub(sheet.displacement[i], reference[i]) : sheet.displacement[i];
    x_lo = std::min(x_lo, ref[i][0]);
    x_hi = std::max(x_hi, ref[i][0]);
  }
  // Node columns by reference x (a generated rectangle has exact columns).
  std::vector<double> xs(n);
  for (std::size_t i = 0; i < n; ++i) xs[i] = ref[i][0];
  const std::vector<double> cols = distinct(xs, 1e-9 * std::max(1.0, x_hi - x_lo));
  const std::size_t nc = cols.size();
  std::vector<Vec3d> mean_u(nc, Vec3d{0, 0, 0});
  std::vector<double> count(nc, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = nearest(cols, ref[i][0]);
    for (int a = 0; a < 3; ++a) mean_u[k][a] += u[i][a];
    count[k] += 1;
  }
  for (std::size_t k = 0; k < nc; ++k)
    for (int a = 0; a < 3; ++a) mean_u[k][a] /= count[k];
  for (std::size_t k = 0; k < nc; ++k) {
    p.node_x_m.push_back(cols[k] - spec.sheet_left_m);
    p.node_sag_m.push_back(-mean_u[k][2]);
    p.node_ux_m.push_back(mean_u[k][0]);
  }
  if (nc < 2) return p;

  const std::size_t rows = nc - 1;
  for (std::size_t k = 0; k < rows; ++k) {
    p.x_m.push_back(0.5 * (cols[k] + cols[k + 1]) - spec.sheet_left_m);
    p.sag_m.push_back(-0.5 * (mean_u[k][2] + mean_u[k + 1][2]));
    p.horizontal_displacement_m.push_back(0.5 * (mean_u[k][0] + mean_u[k + 1][0]));
  }

  // Tension along x per element column: sum_k T_k cos^2(theta_k), averaged.
  const std::size_t ne = sheet.triangles.size(), nf = sheet.families;
  std::vector<double> cos2(nf, 0.0);
  for (std::size_t k = 0; k < nf && k < spec.family_orientations_deg.size(); ++k)
    cos2[k] = std::pow(std::cos(spec.family_orientations_deg[k] * std::numbers::pi / 180.0), 2);
  std::vector<double> t_sum(rows, 0.0), t_count(rows, 0.0), e_sum(rows, 0.0);
  std::vector<double> elem_x(ne);
  std::vector<Vec3d> elem_normal(ne), elem_tangent(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& t = sheet.triangles[e];
    elem_x[e] = (ref[t[0]][0] + ref[t[1]][0] + ref[t[2]][0]) / 3.0;
    const Vec3d& a = sheet.position[t[0]];
    elem_normal[e] = unit(cross(sub(sheet.position[t[1]], a), sub(sheet.position[t[2]], a)));
    const Vec3d& nrm = elem_normal[e];
    elem_tangent[e] = unit(Vec3d{1 - nrm[0] * nrm[0], -nrm[0] * nrm[1], -nrm[0] * nrm[2]});  // e_x on the plane
    const auto col = static_cast<std::size_t>(std::upper_bound(cols.begin(), cols.end(), elem_x[e]) - cols.begin());
    if (col == 0 || col > rows) continue;
    // Stretch of the material line along x: |F e_x| = |sum_i x_i dN_i/dX| over the
    // reference triangle (what a fibre at 0 deg measures, slack or not); from the current
    // positions against the mesh, not since `reference`: the fibres carry the total.
    const Vec3d &X0 = ref[t[0]], &X1 = ref[t[1]], &X2 = ref[t[2]];
    const double det = (X1[0] - X0[0]) * (X2[1] - X0[1]) - (X2[0] - X0[0]) * (X1[1] - X0[1]);
    const double g[3] = {(X1[1] - X2[1]) / det, (X2[1] - X0[1]) / det, (X0[1] - X1[1]) / det};
    Vec3d Fx{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a) Fx[a] += sheet.position[t[i]][a] * g[i];
    e_sum[col - 1] += std::sqrt(dot(Fx, Fx)) - 1.0;
    double T = 0;
    for (std::size_t k = 0; k < nf; ++k) {
      const double v = sheet.tension_N_per_m[e * nf + k];
      if (std::isfinite(v)) T += v * cos2[k];
    }
    t_sum[col - 1] += T;
    t_count[col - 1] += 1;
  }
  for (std::size_t k = 0; k < rows; ++k) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    p.tension_N_per_m.push_back(t_count[k] > 0 ? t_sum[k] / t_count[k] : nan);
    p.strain.push_back(t_count[k] > 0 ? e_sum[k] / t_count[k] : nan);
  }

  // Contact forces on the sheet, per face, at the reference x of their element.
  struct FaceForce {
    double x, normal, shear;
    bool upper;
  };
  std::vector<FaceForce> forces;
  for (const auto& c : contacts) {
    if (c.kind != dem::ContactKind::particle_sheet || c.body_b < 0 || static_cast<std::size_t>(c.body_b) >= ne) continue;
    const auto e = static_cast<std::size_t>(c.body_b);
    const Vec3d& nrm = elem_normal[e];
    const bool upper = dot(c.normal, nrm) < 0;  // the normal points from the sphere to the sheet
    const double fn = dot(c.force, nrm);
    forces.push_back({elem_x[e] - spec.sheet_left_m, upper ? -fn : fn, dot(c.force, elem_tangent[e]), upper});
    (upper ? p.upper_contacts : p.lower_contacts) += 1;
  }
  std::sort(forces.begin(), forces.end(), [](const FaceForce& a, const FaceForce& b) { return a.x < b.x; });
  const double half = 0.5 * spec.bin_m, area = spec.bin_m * spec.width_m;
  for (std::size_t k = 0; k < rows; ++k) {
    double nu = 0, su = 0, nl = 0, sl = 0;
    const double x = p.x_m[k];
    auto it = std::lower_bound(forces.begin(), forces.end(), x - half, [](const FaceForce& f, double v) { return f.x < v; });
    for (; it != forces.end() && it->x < x + half; ++it) {
      (it->upper ? nu : nl) += it->normal;
      (it->upper ? su : sl) += it->shear;
    }
    p.normal_upper_Pa.push_back(nu / area);
    p.shear_upper_Pa.push_back(su / area);
    p.normal_lower_Pa.push_back(nl / area);
    p.shear_lower_Pa.push_back(sl / area);
  }
  return p;
}

std::map<std::int64_t, Vec3d> body_positions(const dem::Simulation& sim, std::int32_t material) {
  std::map<std::int64_t, Vec3d> out;
  const dem::ParticleView p = dem::particles(sim);
  const dem::ClusterView c = dem::clusters(sim);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.material[i] != material) continue;
    const std::int32_t k = p.cluster[i];
    if (k >= 0) {
      const auto ck = static_cast<std::size_t>(k);
      out[c.id[ck]] = Vec3d{c.x[ck], c.y[ck], c.z[ck]};
    } else {
      out[-1 - p.id[i]] = Vec3d{p.x[i], p.y[i], p.z[i]};  // free spheres: keys apart from cluster ids
    }
  }
  return out;
}

double surface_settlement(const std::map<std::int64_t, Vec3d>& reference, const std::map<std::int64_t, Vec3d>& now,
                          double x_centre, double half_bin, double layer) {
  double z_top = -1e300;
  for (const auto& [id, r] : reference)
    if (std::abs(r[0] - x_centre) <= half_bin && now.count(id)) z_top = std::max(z_top, r[2]);
  double sum = 0, count = 0;
  for (const auto& [id, r] : reference) {
    if (std::abs(r[0] - x_centre) > half_bin || r[2] < z_top - layer) continue;
    const auto it = now.find(id);
    if (it == now.end()) continue;
    sum += r[2] - it->second[2];
    count += 1;
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace voidspan::cli
