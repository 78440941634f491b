#include "dem_fem/diagnostics/box_cut_volume.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "dem_fem/def/errors.h"

namespace voidspan::dem {

namespace {

constexpr double kPi = std::numbers::pi;
/// Error target of the z integral, relative to the sphere's volume (|Kronrod - Gauss|,
/// which overestimates the Kronrod sum's error by orders of magnitude).
constexpr double kRelativeTolerance = 1e-7;
constexpr int kMaxDepth = 40;
constexpr std::size_t kMaxCuts = 8;
constexpr std::size_t kMaxVertices = 4 + kMaxCuts;

// Gauss-Kronrod 7/15 (QUADPACK qk15): Kronrod nodes on [0, 1) descending, their
// weights, and the Gauss weights of the odd-indexed nodes.
constexpr std::array<double, 8> kXgk = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                        0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                        0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                        0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kWgk = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                        0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                        0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                        0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                       0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Vec2 {
  double x, y;
};

/// Signed area of the disk (origin, r) ∩ triangle (origin, a, b): the chord a-b is
/// split where it crosses the circle; inside pieces count as triangles, outside
/// pieces as circular sectors.
double circle_triangle(Vec2 a, Vec2 b, double r) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double qa = dx * dx + dy * dy, qb = a.x * dx + a.y * dy, qc = a.x * a.x + a.y * a.y - r * r;
  std::array<double, 4> t{};
  int n = 0;
  t[static_cast<std::size_t>(n++)] = 0.0;
  if (qa > 0.0) {
    const double disc = qb * qb - qa * qc;
    if (disc > 0.0) {
      const double s = std::sqrt(disc);
      for (double ti : {(-qb - s) / qa, (-qb + s) / qa})
        if (ti > 0.0 && ti < 1.0) t[static_cast<std::size_t>(n++)] = ti;
    }
  }
  t[static_cast<std::size_t>(n++)] = 1.0;
  double area = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = t[static_cast<std::size_t>(k)], t1 = t[static_cast<std::size_t>(k + 1)], tm = 0.5 * (t0 + t1);
    const Vec2 u{a.x + t0 * dx, a.y + t0 * dy}, v{a.x + t1 * dx, a.y + t1 * dy}, m{a.x + tm * dx, a.y + tm * dy};
    const double cross = u.x * v.y - u.y * v.x;
    area += m.x * m.x + m.y * m.y <= r * r ? 0.5 * cross : 0.5 * r * r * std::atan2(cross, u.x * v.x + u.y * v.y);
  }
  return area;
}

/// A convex polygon (counter-clockwise) of at most kMaxVertices vertices.
struct Polygon {
  std::array<Vec2, kMaxVertices + 1> v{};
  std::size_t n = 0;
};

/// Keeps the part with nx x + ny y <= c (Sutherland-Hodgman against one line).
Polygon clip(const Polygon& in, double nx, double ny, double c) {
  Polygon out;
  for (std::size_t i = 0; i < in.n; ++i) {
    const Vec2 p = in.v[i], q = in.v[(i + 1) % in.n];
    const double dp = nx * p.x + ny * p.y - c, dq = nx * q.x + ny * q.y - c;
    if (dp <= 0.0) out.v[out.n++] = p;
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
      const double s = dp / (dp - dq);
      out.v[out.n++] = {p.x + s * (q.x - p.x), p.y + s * (q.y - p.y)};
    }
  }
  return out;
}

/// One sphere against the box and its cuts, integrated along z.
class SliceIntegral {
 public:
  SliceIntegral(const Vec3d& c, double r, const AxisBox& box, std::span<const HalfSpace> cuts)
      : c_(c), r_(r), box_(box), cuts_(cuts) {}

  double area(double z) const {
    const double dz = z - c_[2], rho2 = r_ * r_ - dz * dz;
    if (rho2 <= 0.0) return 0.0;
    Polygon poly;
    const double x0 = box_.lo[0] - c_[0], x1 = box_.hi[0] - c_[0], y0 = box_.lo[1] - c_[1], y1 = box_.hi[1] - c_[1];
    poly.v[0] = {x0, y0}, poly.v[1] = {x1, y0}, poly.v[2] = {x1, y1}, poly.v[3] = {x0, y1};
    poly.n = 4;
    for (const HalfSpace& h : cuts_) {
      // In the slice, centred on the disk: nx x + ny y <= c - n.(cx, cy, z).
      const double rhs = h.c - h.n[0] * c_[0] - h.n[1] * c_[1] - h.n[2] * z;
      if (h.n[0] == 0.0 && h.n[1] == 0.0) {
        if (rhs < 0.0) return 0.0;
        continue;
      }
      poly = clip(poly, h.n[0], h.n[1], rhs);
      if (poly.n < 3) return 0.0;
    }
    const double rho = std::sqrt(rho2);
    double a = 0.0;
    for (std::size_t i = 0; i < poly.n; ++i) a += circle_triangle(poly.v[i], poly.v[(i + 1) % poly.n], rho);
    return a;
  }

  /// The volume between za and zb, two consecutive breakpoints. Between them the area
  /// is smooth but may start or end like (z - z*)^(3/2) (a disk tangent to a line);
  /// z = za + (zb - za)(3t^2 - 2t^3) flattens both ends, so Gauss-Kronrod converges
  /// fast on t in [0, 1].
  double segment(double za, double zb, double tol) const {
    const double h = zb - za;
    auto f = [&](double t) { return area(za + h * t * t * (3.0 - 2.0 * t)) * 6.0 * h * t * (1.0 - t); };
    return integrate(f, 0.0, 1.0, tol, 0);
  }

  /// Adaptive Gauss-Kronrod on [a, b] to the absolute error `tol`.
  template <class F>
  static double integrate(const F& f, double a, double b, double tol, int depth) {
    const double m = 0.5 * (a + b), h = 0.5 * (b - a);
    const double fc = f(m);
    double k = kWgk[7] * fc, g = kWg[3] * fc;
    for (std::size_t j = 0; j < 7; ++j) {
      const double v = f(m - h * kXgk[j]) + f(m + h * kXgk[j]);
      k += kWgk[j] * v;
      if (j % 2 == 1) g += kWg[j / 2] * v;
    }
    k *= h, g *= h;
    if (std::abs(k - g) <= tol || depth >= kMaxDepth) return k;
    return integrate(f, a, m, 0.5 * tol, depth + 1) + integrate(f, m, b, 0.5 * tol, depth + 1);
  }

  /// The z values where a slice's area is not smooth: a box edge or corner, or a cut
  /// line tangent to the disk.
  std::vector<double> breakpoints(double za, double zb) const {
    std::vector<double> z{za, zb};
    auto add_if = [&](double v) {
      if (v > za && v < zb) z.push_back(v);
    };
    auto add_radius = [&](double d2) {  // rho(z)^2 = d2
      if (d2 < r_ * r_) {
        const double s = std::sqrt(r_ * r_ - d2);
        add_if(c_[2] - s), add_if(c_[2] + s);
      }
    };
    const double dx[2] = {box_.lo[0] - c_[0], box_.hi[0] - c_[0]}, dy[2] = {box_.lo[1] - c_[1], box_.hi[1] - c_[1]};
    for (double x : dx) add_radius(x * x);
    for (double y : dy) add_radius(y * y);
    for (double x : dx)
      for (double y : dy) add_radius(x * x + y * y);
    for (const HalfSpace& h : cuts_) {
      // (e - nz s)^2 = m^2 (r^2 - s^2), s = z - cz: the line's distance to the centre is rho.
      const double m2 = h.n[0] * h.n[0] + h.n[1] * h.n[1];
      const double e = h.c - h.n[0] * c_[0] - h.n[1] * c_[1] - h.n[2] * c_[2];
      if (m2 == 0.0) {
        add_if(c_[2] + e / h.n[2]);
        continue;
      }
      const double qa = h.n[2] * h.n[2] + m2, qb = -e * h.n[2], qc = e * e - m2 * r_ * r_;
      const double disc = qb * qb - qa * qc;
      if (disc > 0.0) {
        const double s = std::sqrt(disc);
        add_if(c_[2] + (-qb - s) / qa), add_if(c_[2] + (-qb + s) / qa);
      }
    }
    std::sort(z.begin(), z.end());
    return z;
  }

 private:
  Vec3d c_;
  double r_;
  AxisBox box_;
  std::span<const HalfSpace> cuts_;
};

double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

double sphere_box_volume(const Vec3d& centre, double r, const AxisBox& box, std::span<const HalfSpace> cuts) {
  const double za = std::max(centre[2] - r, box.lo[2]), zb = std::min(centre[2] + r, box.hi[2]);
  if (!(za < zb) || !(r > 0.0)) return 0.0;
  for (int a = 0; a < 2; ++a)
    if (centre[static_cast<std::size_t>(a)] + r <= box.lo[static_cast<std::size_t>(a)] ||
        centre[static_cast<std::size_t>(a)] - r >= box.hi[static_cast<std::size_t>(a)])
      return 0.0;
  // Cuts that miss the ball either remove it or change nothing.
  std::array<HalfSpace, kMaxCuts> active{};
  std::size_t n = 0;
  for (const HalfSpace& h : cuts) {
    const double len = std::sqrt(dot(h.n, h.n)), d = dot(h.n, centre) - h.c;  // > 0: centre outside
    if (d >= r * len) return 0.0;
    if (-d >= r * len) continue;
    if (n == kMaxCuts) throw SceneError("sphere_box_volume: more than 8 cuts of one sphere");
    active[n++] = h;
  }
  bool inside = n == 0;
  for (std::size_t a = 0; a < 3 && inside; ++a) inside = centre[a] - r >= box.lo[a] && centre[a] + r <= box.hi[a];
  if (inside) return 4.0 / 3.0 * kPi * r * r * r;
  const SliceIntegral s(centre, r, box, std::span<const HalfSpace>(active.data(), n));
  const std::vector<double> z = s.breakpoints(za, zb);
  const double tol = kRelativeTolerance * 4.0 / 3.0 * kPi * r * r * r;
  double v = 0.0;
  for (std::size_t k = 0; k + 1 < z.size(); ++k)
    if (z[k + 1] > z[k]) v += s.segment(z[k], z[k + 1], tol * (z[k + 1] - z[k]) / (zb - za));
  return v;
}

double union_box_volume(std::span<const Vec3d> centres, std::span<const double> radii, const AxisBox& box) {
  std::vector<HalfSpace> cuts;
  double v = 0.0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    cuts.clear();
    const Vec3d& ci = centres[i];
    bool hidden = false;  // inside a concentric member that takes the volume
    for (std::size_t j = 0; j < centres.size() && !hidden; ++j) {
      if (j == i) continue;
      // Power cell of i against j: |x - ci|^2 - ri^2 <= |x - cj|^2 - rj^2.
      const Vec3d& cj = centres[j];
      const Vec3d n{cj[0] - ci[0], cj[1] - ci[1], cj[2] - ci[2]};
      if (dot(n, n) == 0.0) {
        hidden = radii[j] > radii[i] || (radii[j] == radii[i] && j < i);
        continue;
      }
      cuts.push_back({{2.0 * n[0], 2.0 * n[1], 2.0 * n[2]},
                      dot(cj, cj) - dot(ci, ci) + radii[i] * radii[i] - radii[j] * radii[j]});
    }
    if (!hidden) v += sphere_box_volume(ci, radii[i], box, cuts);
  }
  return v;
}

}  // namespace voidspan::dem
