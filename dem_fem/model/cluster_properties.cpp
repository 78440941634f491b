#include "dem_fem/model/cluster_properties.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace voidspan::dem {

namespace {

constexpr double kPi = std::numbers::pi;

/// Principal moments and axes of a symmetric tensor (Eigen, ascending moments).
void diagonalise(UnionProperties& u) {
  const auto& t = u.tensor;
  Eigen::Matrix3d m;
  m << t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
  Eigen::Matrix3d v = es.eigenvectors();
  if (v.determinant() < 0) v.col(2) = -v.col(2);
  for (int a = 0; a < 3; ++a) {
    u.principal[static_cast<std::size_t>(a)] = es.eigenvalues()(a);
    u.axes[static_cast<std::size_t>(a)] = {v(0, a), v(1, a), v(2, a)};
  }
}

}  // namespace

UnionProperties two_sphere_union(double R, double d) {
  // u = |z| - d/2 runs over [lo, R] on each half; lo = -d/2 while the spheres overlap
  // (d < 2R), else the halves are two separate spheres (lo = -R).
  const double lo = std::max(-0.5 * d, -R);
  // 5-point Gauss-Legendre: exact for the degree-4 polynomial integrands below.
  static constexpr double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                   0.9061798459386640};
  static constexpr double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                   0.4786286704993665, 0.2369268850561891};
  double V = 0.0, Iax = 0.0, Itr = 0.0;
  const double half = 0.5 * (R - lo), mid = 0.5 * (R + lo);
  for (int k = 0; k < 5; ++k) {
    const double u = mid + half * gx[k], w = half * gw[k];
    const double r2 = R * R - u * u, zc = u + 0.5 * d;
    V += w * kPi * r2;
    Iax += w * 0.5 * kPi * r2 * r2;                      // thin disc about its axis
    Itr += w * (0.25 * kPi * r2 * r2 + kPi * r2 * zc * zc);  // disc about a diameter + parallel axis
  }
  UnionProperties u;
  u.volume = 2.0 * V;  // both halves
  u.tensor = {2.0 * Itr, 2.0 * Itr, 2.0 * Iax, 0.0, 0.0, 0.0};
  diagonalise(u);
  return u;
}

UnionProperties sphere_union(const std::vector<Vec3d>& c, const std::vector<double>& r, int columns) {
  double lo[2] = {c[0][0] - r[0], c[0][1] - r[0]}, hi[2] = {c[0][0] + r[0], c[0][1] + r[0]};
  for (std::size_t s = 0; s < c.size(); ++s)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], c[s][static_cast<std::size_t>(a)] - r[s]);
      hi[a] = std::max(hi[a], c[s][static_cast<std::size_t>(a)] + r[s]);
    }
  const double hx = (hi[0] - lo[0]) / columns, hy = (hi[1] - lo[1]) / columns, A = hx * hy;
  // Raw moments: 1, x, y, z, xx, yy, zz, xy, xz, yz (Kahan-free: double is ample here).
  double M[10] = {0};
  std::vector<std::pair<double, double>> iv;
  iv.reserve(c.size());
  for (int ix = 0; ix < columns; ++ix) {
    const double x = lo[0] + (ix + 0.5) * hx;
    for (int iy = 0; iy < columns; ++iy) {
      const double y = lo[1] + (iy + 0.5) * hy;
      iv.clear();
      for (std::size_t s = 0; s < c.size(); ++s) {
        const double h2 = r[s] * r[s] - (x - c[s][0]) * (x - c[s][0]) - (y - c[s][1]) * (y - c[s][1]);
        if (h2 > 0) iv.emplace_back(c[s][2] - std::sqrt(h2), c[s][2] + std::sqrt(h2));
      }
      if (iv.empty()) continue;
      std::sort(iv.begin(), iv.end());
      // Union of chords, z-moments in closed form.
      double z0 = iv[0].first, z1 = iv[0].second, m0 = 0, m1 = 0, m2 = 0;
      auto flush = [&] {
        m0 += z1 - z0;
        m1 += 0.5 * (z1 * z1 - z0 * z0);
        m2 += (z1 * z1 * z1 - z0 * z0 * z0) / 3.0;
      };
      for (std::size_t k = 1; k < iv.size(); ++k) {
        if (iv[k].first > z1) {
          flush();
          z0 = iv[k].first;
          z1 = iv[k].second;
        } else {
          z1 = std::max(z1, iv[k].second);
        }
      }
      flush();
      // Cell-average corrections for x^2, y^2 over the column's cross-section.
      M[0] += A * m0;
      M[1] += A * x * m0;
      M[2] += A * y * m0;
      M[3] += A * m1;
      M[4] += A * (x * x + hx * hx / 12.0) * m0;
      M[5] += A * (y * y + hy * hy / 12.0) * m0;
      M[6] += A * m2;
      M[7] += A * x * y * m0;
      M[8] += A * x * m1;
      M[9] += A * y * m1;
    }
  }
  UnionProperties u;
  u.volume = M[0];
  const double cx = M[1] / M[0], cy = M[2] / M[0], cz = M[3] / M[0];
  u.centroid = {cx, cy, cz};
  // Second moments about the centroid, then I = tr(S) 1 - S.
  const double Sxx = M[4] - M[0] * cx * cx, Syy = M[5] - M[0] * cy * cy, Szz = M[6] - M[0] * cz * cz;
  const double Sxy = M[7] - M[0] * cx * cy, Sxz = M[8] - M[0] * cx * cz, Syz = M[9] - M[0] * cy * cz;
  u.tensor = {Syy + Szz, Sxx + Szz, Sxx + Syy, -Sxy, -Sxz, -Syz};
  diagonalise(u);
  return u;
}

UnionProperties cluster_union(const std::vector<Vec3d>& c, const std::vector<double>& r) {
  if (c.size() == 2 && r[0] == r[1]) {
    const double dx = c[1][0] - c[0][0], dy = c[1][1] - c[0][1], dz = c[1][2] - c[0][2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    UnionProperties u = two_sphere_union(r[0], d);
    // Rotate the axial tensor onto the actual centre line: I = I_t (1 - e e^T) + I_a e e^T.
    const double It = u.tensor[0], Ia = u.tensor[2];
    const double e[3] = {d > 0 ? dx / d : 0.0, d > 0 ? dy / d : 0.0, d > 0 ? dz / d : 1.0};
    auto T = [&](int a, int b) { return It * ((a == b ? 1.0 : 0.0) - e[a] * e[b]) + Ia * e[a] * e[b]; };
    u.tensor = {T(0, 0), T(1, 1), T(2, 2), T(0, 1), T(0, 2), T(1, 2)};
    u.centroid = {0.5 * (c[0][0] + c[1][0]), 0.5 * (c[0][1] + c[1][1]), 0.5 * (c[0][2] + c[1][2])};
    diagonalise(u);
    return u;
  }
  return sphere_union(c, r);
}

}  // namespace voidspan::dem
