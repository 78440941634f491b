#include "dem_fem/strain/delaunay_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include <Eigen/Dense>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace voidspan::dem::strain {

namespace {

/// qhull's error text goes to a memory stream, so that it can be quoted in the exception.
class ErrorText {
 public:
  ErrorText() : file_(open_memstream(&buf_, &size_)) {}
  ~ErrorText() {
    if (file_) std::fclose(file_);
    std::free(buf_);
  }
  ErrorText(const ErrorText&) = delete;
  ErrorText& operator=(const ErrorText&) = delete;
  FILE* file() const { return file_ ? file_ : stderr; }
  std::string text() {
    if (!file_) return "";
    std::fflush(file_);
    std::string s(buf_ ? buf_ : "", size_);
    const auto end = s.find("\n\n");  // the first paragraph names the problem
    s = s.substr(0, std::min<std::size_t>(end, 400));
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s;
  }

 private:
  char* buf_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_ = nullptr;
};

/// One qhull run; its memory is released on every path (ASan/LSan in CI).
class Qhull {
 public:
  explicit Qhull(FILE* err) {
    QHULL_LIB_CHECK
    qh_zero(&qh_, err);
  }
  ~Qhull() {
    qh_freeqhull(&qh_, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(&qh_, &curlong, &totlong);
  }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;
  qhT* get() { return &qh_; }

 private:
  qhT qh_;
};

void check_input(std::span<const Vec3d> p) {
  if (p.size() < 4)
    throw TessellationError("Delaunay tessellation: " + std::to_string(p.size()) +
                            " points; a tetrahedron needs at least 4 (select more bodies)");
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(p[i][c]))
        throw TessellationError("Delaunay tessellation: point " + std::to_string(i) + " has a non-finite coordinate " +
                                std::to_string(p[i][c]) + " (NaN/Inf state: tessellate a valid frame)");
  if (p.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 4))
    throw TessellationError("Delaunay tessellation: too many points for qhull (" + std::to_string(p.size()) + ")");
}

/// The raw tetrahedra from qhull, unoriented.
std::vector<std::array<std::int32_t, 4>> qhull_delaunay(std::span<const Vec3d> p) {
  // Centred coordinates: the lifting x^2 + y^2 + z^2 loses less precision near the origin.
  Vec3d mid{0, 0, 0};
  for (const auto& x : p)
    for (int c = 0; c < 3; ++c) mid[c] += x[c] / static_cast<double>(p.size());
  std::vector<coordT> coords(3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c) coords[3 * i + c] = p[i][c] - mid[c];

  ErrorText err;
  Qhull q(err.file());
  qhT* qh = q.get();
  // d: Delaunay; Qbb: scale the lifted coordinate; Qc: keep coplanar points (duplicates)
  // with a facet; Qz: a point at infinity for cospherical input (lattices); Qt: triangulate
  // the non-simplicial facets of cospherical groups.
  char options[] = "qhull d Qbb Qc Qz Qt";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(p.size()), coords.data(), False, options, nullptr, err.file());
  if (code != 0) {
    const std::string what = code == qh_ERRsingular
                                 ? "the points are coplanar or collinear: no tetrahedron has a volume"
                                 : "qhull failed (exit code " + std::to_string(code) + ")";
    throw TessellationError("Delaunay tessellation of " + std::to_string(p.size()) + " points: " + what +
                            "; qhull says: " + err.text());
  }
  std::vector<std::array<std::int32_t, 4>> tets;
  facetT* facet;
  FORALLfacets {
    if (facet->upperdelaunay) continue;
    std::array<std::int32_t, 4> t{};
    int k = 0;
    bool ok = true;
    vertexT *vertex, **vertexp;
    FOREACHvertex_(facet->vertices) {
      const int id = qh_pointid(qh, vertex->point);
      if (k >= 4 || id < 0 || id >= static_cast<int>(p.size())) {
        ok = false;  // the point at infinity (Qz) or a non-simplicial facet
        break;
      }
      t[k++] = id;
    }
    if (ok && k == 4) tets.push_back(t);
  }
  return tets;
}

double distance(const Vec3d& a, const Vec3d& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// Face-adjacency: the faces are bucketed by their smallest vertex (a counting sort, a
/// few dozen faces per bucket), and matched by sorting within each bucket.
std::vector<std::array<std::int32_t, 4>> face_neighbours(const std::vector<std::array<std::int32_t, 4>>& tets,
                                                        std::size_t points) {
  struct Face {
    std::array<std::int32_t, 3> v;  // sorted
    std::int64_t slot;              // tet * 4 + k, k the opposite vertex
  };
  auto face = [&](std::size_t t, int k) {
    std::array<std::int32_t, 3> f{};
    for (int j = 0, m = 0; j < 4; ++j)
      if (j != k) f[m++] = tets[t][j];
    std::sort(f.begin(), f.end());
    return f;
  };
  std::vector<std::int64_t> start(points + 1, 0);
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k) ++start[face(t, k)[0] + 1];
  for (std::size_t i = 0; i < points; ++i) start[i + 1] += start[i];
  std::vector<Face> faces(4 * tets.size());
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      const auto f = face(t, k);
      faces[fill[f[0]]++] = {f, static_cast<std::int64_t>(4 * t + k)};
    }
  std::vector<std::array<std::int32_t, 4>> nb(tets.size(), {-1, -1, -1, -1});
  for (std::size_t p = 0; p < points; ++p) {
    const auto first = faces.begin() + start[p], last = faces.begin() + start[p + 1];
    std::sort(first, last, [](const Face& a, const Face& b) { return a.v < b.v || (a.v == b.v && a.slot < b.slot); });
    for (auto i = first; i != last && i + 1 != last; ++i)
      if (i->v == (i + 1)->v) {
        const auto a = i->slot, b = (i + 1)->slot;
        nb[a / 4][a % 4] = static_cast<std::int32_t>(b / 4);
        nb[b / 4][b % 4] = static_cast<std::int32_t>(a / 4);
        ++i;
      }
  }
  return nb;
}

}  // namespace

std::size_t DelaunayMesh::count(std::uint8_t flag) const {
  return static_cast<std::size_t>(std::count_if(flags.begin(), flags.end(), [flag](std::uint8_t f) { return (f & flag) != 0; }));
}

DelaunayMesh tessellate(std::span<const Vec3d> points, const TessellationOptions& options) {
  check_input(points);
  DelaunayMesh m;
  m.options = options;
  m.reference.assign(points.begin(), points.end());
  const auto raw = qhull_delaunay(points);

  auto edge_matrix = [&](const std::array<std::int32_t, 4>& t) {
    Eigen::Matrix3d e;
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) e(c, a) = points[t[a + 1]][c] - points[t[0]][c];
    return e;
  };
  for (auto t : raw) {
    Eigen::Matrix3d e = edge_matrix(t);
    double det = e.determinant();
    if (det < 0) {  // orient positively: swap vertices 1 and 2
      std::swap(t[1], t[2]);
      e = edge_matrix(t);
      det = -det;
    }
    const Vec3d &x0 = points[t[0]], &x1 = points[t[1]], &x2 = points[t[2]], &x3 = points[t[3]];
    double l2 = 0.0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const double l = distance(points[t[a]], points[t[b]]);
        l2 += l * l;
      }
    const double l_rms = std::sqrt(l2 / 6.0);
    const double volume = det / 6.0;
    // Exactly flat tetrahedra (Qt on a cospherical group) have no strain to report.
    if (!(volume > 1e-14 * l_rms * l_rms * l_rms)) continue;
    const Eigen::Matrix3d inv = e.inverse();
    std::array<double, 9> inv_rm{};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) inv_rm[3 * r + c] = inv(r, c);
    m.tets.push_back(t);
    m.volume_m3.push_back(volume);
    m.inverse_edges.push_back(inv_rm);
    m.centroid.push_back({(x0[0] + x1[0] + x2[0] + x3[0]) / 4, (x0[1] + x1[1] + x2[1] + x3[1]) / 4,
                          (x0[2] + x1[2] + x2[2] + x3[2]) / 4});
    m.quality.push_back(std::min(1.0, 6.0 * std::sqrt(2.0) * volume / (l_rms * l_rms * l_rms)));
  }
  if (m.tets.empty())
    throw TessellationError("Delaunay tessellation of " + std::to_string(points.size()) +
                            " points: no tetrahedron with a volume (coplanar points?)");

  std::vector<double> edges;
  edges.reserve(6 * m.tets.size());
  std::vector<double> longest(m.tets.size(), 0.0);
  for (std::size_t i = 0; i < m.tets.size(); ++i)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const double l = distance(points[m.tets[i][a]], points[m.tets[i][b]]);
        edges.push_back(l);
        longest[i] = std::max(longest[i], l);
      }
  std::nth_element(edges.begin(), edges.begin() + static_cast<std::ptrdiff_t>(edges.size() / 2), edges.end());
  m.median_edge_m = edges[edges.size() / 2];

  m.neighbours = face_neighbours(m.tets, points.size());
  m.flags.assign(m.tets.size(), 0);
  std::vector<std::uint8_t> used(points.size(), 0);
  for (std::size_t i = 0; i < m.tets.size(); ++i) {
    if (m.quality[i] < options.quality_min) m.flags[i] |= kSliver;
    if (longest[i] > options.edge_factor * m.median_edge_m) m.flags[i] |= kOversized;
    for (std::int32_t n : m.neighbours[i])
      if (n < 0) m.flags[i] |= kOnHull;
    for (std::int32_t v : m.tets[i]) used[v] = 1;
  }
  m.unused_points = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
  return m;
}

}  // namespace voidspan::dem::strain
