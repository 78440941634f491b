// Delaunay strain (docs/strain.md, fem-dem §3.9 and §4.10): closed forms on point clouds
// moved by known maps, the tiling of a known hull, degenerate input, and the VTU file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "dem_fem/strain/strain_report.h"
#include "dem_fem/strain/strain_vtu.h"
#include "unit/dem/io_test_xml.h"

namespace voidspan::dem::strain {
namespace {

using Mat3 = std::array<double, 9>;  // row-major

// D from the tetrahedron edges is a 3x3 solve with well-shaped tets: round-off only.
constexpr double kRoundOff = 1e-10;

std::vector<Vec3d> random_cloud(int n, std::uint64_t seed, double size = 1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, size);
  std::vector<Vec3d> p(static_cast<std::size_t>(n));
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

std::vector<Vec3d> mapped(const std::vector<Vec3d>& p, const Mat3& f, const Vec3d& shift = {0, 0, 0}) {
  std::vector<Vec3d> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int r = 0; r < 3; ++r)
      out[i][r] = f[3 * r] * p[i][0] + f[3 * r + 1] * p[i][1] + f[3 * r + 2] * p[i][2] + shift[r];
  return out;
}

double det(const Mat3& a) {
  return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
}

Mat3 identity_plus(const Mat3& d) {
  Mat3 f = d;
  f[0] += 1;
  f[4] += 1;
  f[8] += 1;
  return f;
}

TEST(DelaunayStrain, AnAffineDisplacementGivesItsGradientInEveryTetrahedron) {
  const auto x = random_cloud(400, 11);
  const Mat3 d0{0.03, -0.02, 0.05, 0.01, -0.04, 0.02, -0.03, 0.06, 0.02};
  const auto now = mapped(x, identity_plus(d0), {0.3, -0.2, 1.0});  // a rigid shift changes nothing
  const DelaunayMesh mesh = tessellate(x);
  ASSERT_GT(mesh.size(), 1500u);
  EXPECT_EQ(mesh.unused_points, 0u);
  const StrainField f = volumetric_strain(mesh, now);
  const double dv_exact = det(identity_plus(d0)) - 1.0;
  const double eps_exact = d0[0] + d0[4] + d0[8];
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    for (int k = 0; k < 9; ++k) ASSERT_NEAR(f.gradient[t][k], d0[k], kRoundOff) << "tet " << t << " q " << mesh.quality[t];
    ASSERT_NEAR(f.dv_over_v[t], dv_exact, kRoundOff);
    ASSERT_NEAR(f.eps_v[t], eps_exact, kRoundOff);
  }
  EXPECT_EQ(f.inverted, 0u);
  // The small strain misses the second- and third-order terms of the exact one.
  EXPECT_GT(std::abs(dv_exact - eps_exact), 1e-4);
}

TEST(DelaunayStrain, ARotationKeepsTheVolumeButNotTheSmallStrain) {
  const auto x = random_cloud(300, 5);
  const double a = 0.5;  // [rad] about the axis (1, 2, 2)/3
  const double n[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double eps = (i == j ? 1.0 : 0.0);
      const double cross = (i == 0 && j == 1) ? -n[2] : (i == 1 && j == 0) ? n[2] : (i == 0 && j == 2) ? n[1]
                           : (i == 2 && j == 0) ? -n[1] : (i == 1 && j == 2) ? -n[0] : (i == 2 && j == 1) ? n[0] : 0.0;
      r[3 * i + j] = c * eps + s * cross + (1 - c) * n[i] * n[j];
    }
  const DelaunayMesh mesh = tessellate(x);
  const StrainField f = volumetric_strain(mesh, mapped(x, r));
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    ASSERT_NEAR(f.dv_over_v[t], 0.0, 1e-12) << "tet " << t;
    // tr(R - I) = 2 (cos a - 1) = -0.245: the small strain calls a rotation a compaction.
    ASSERT_NEAR(f.eps_v[t], 2 * (c - 1), kRoundOff);
  }
  const Expansion e = region_expansion(mesh, f, Region{});
  EXPECT_NEAR(e.expansion_coefficient, 1.0, 1e-12);
  EXPECT_NEAR(e.mean_eps_v, 2 * (c - 1), kRoundOff);
}

TEST(DelaunayStrain, AUniformExpansionGivesEveryRegionTheCubeOfTheFactor) {
  const auto x = random_cloud(500, 3);
  const double k = 1.07;
  const auto now = mapped(x, {k, 0, 0, 0, k, 0, 0, 0, k}, {5, 5, 5});
  const DelaunayMesh mesh = tessellate(x);
  const StrainField f = volumetric_strain(mesh, now);
  Region box;
  box.kind = Region::Kind::box;
  box.min_m = {0.2, 0.1, 0.3};
  box.max_m = {0.7, 0.8, 0.9};
  Region cyl;
  cyl.kind = Region::Kind::vertical_cylinder;
  cyl.centre_m = {0.5, 0.5};
  cyl.radius_m = 0.3;
  cyl.z_min_m = 0.4;
  for (const Region& r : {Region{}, box, cyl}) {
    const Expansion e = region_expansion(mesh, f, r);
    EXPECT_GT(e.tets, 100u) << r.describe();
    EXPECT_NEAR(e.expansion_coefficient, k * k * k, 1e-12) << r.describe();
    EXPECT_NEAR(e.expansion_coefficient_all, k * k * k, 1e-12) << r.describe();
    EXPECT_NEAR(e.mean_dv_over_v, k * k * k - 1, 1e-12);
    EXPECT_NEAR(e.mean_eps_v, 3 * (k - 1), 1e-12);
    EXPECT_NEAR(e.current_volume_m3, k * k * k * e.reference_volume_m3, 1e-12 * e.reference_volume_m3);
  }
  // The dilated zone above any threshold below k^3 - 1 is the kept tetrahedra face-connected
  // to the seed region (all but a few cut off by excluded ones); above it, empty.
  const auto all = dilated_zone(mesh, f, k * k * k - 1 - 1e-9, cyl);
  const Expansion z = expansion(mesh, f, all);
  const std::size_t kept = mesh.size() - mesh.count(kExcluded);
  EXPECT_LE(z.tets, kept);
  EXPECT_GT(z.tets, 0.99 * static_cast<double>(kept));
  EXPECT_EQ(z.excluded, 0u);
  const auto none = dilated_zone(mesh, f, k * k * k - 1 + 1e-9, cyl);
  EXPECT_EQ(expansion(mesh, f, none).tets, 0u);
}

/// A jittered n^3 lattice of unit spacing whose boundary points stay on the cube's faces
/// (jittered within them), so that the convex hull is the cube [0, n-1]^3 exactly.
std::vector<Vec3d> boxed_lattice(int n, double jitter, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<Vec3d> p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const int idx[3] = {i, j, k};
        Vec3d x{};
        for (int c = 0; c < 3; ++c) {
          const bool face = idx[c] == 0 || idx[c] == n - 1;
          const double du = u(rng);
          x[c] = idx[c] + (face ? 0.0 : du);
        }
        p.push_back(x);
      }
  return p;
}

TEST(DelaunayStrain, TheTetrahedraTileTheConvexHull) {
  const double side = 7.0;
  for (double jitter : {0.0, 0.2}) {  // 0: every cube's 8 corners are cospherical (Qz, Qt)
    const auto p = boxed_lattice(8, jitter, 21);
    const DelaunayMesh mesh = tessellate(p);
    double v = 0.0;
    for (double t : mesh.volume_m3) v += t;
    EXPECT_NEAR(v, side * side * side, 1e-10 * side * side * side) << "jitter " << jitter;
    EXPECT_EQ(mesh.unused_points, 0u);
    // Every tetrahedron has 4 neighbours but those with a face on the hull.
    for (std::size_t t = 0; t < mesh.size(); ++t) {
      bool on_hull = false;
      for (auto nb : mesh.neighbours[t]) on_hull |= nb < 0;
      ASSERT_EQ(on_hull, (mesh.flags[t] & kOnHull) != 0);
    }
    EXPECT_GT(mesh.count(kOnHull), 0u);
    EXPECT_NEAR(mesh.median_edge_m, jitter == 0.0 ? std::sqrt(2.0) : 1.3, 0.3);  // the face diagonals
  }
}

TEST(DelaunayStrain, AFlatTetrahedronIsASliverAndALongOneIsOversized) {
  const std::vector<Vec3d> sliver{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.01}};
  const DelaunayMesh m = tessellate(sliver);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_LT(m.quality[0], 0.05);
  EXPECT_TRUE(m.flags[0] & kSliver);
  const std::vector<Vec3d> regular{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const DelaunayMesh r = tessellate(regular);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r.quality[0], 1.0, 1e-12);
  EXPECT_EQ(r.flags[0], kOnHull);
  // A point far above a small cloud: its tetrahedra span many median edges.
  auto cloud = random_cloud(200, 9);
  cloud.push_back({0.5, 0.5, 10.0});
  const DelaunayMesh h = tessellate(cloud);
  std::size_t far = 0;
  for (std::size_t t = 0; t < h.size(); ++t)
    for (auto v : h.tets[t])
      if (v == 200) {
        ++far;
        EXPECT_TRUE(h.flags[t] & kOversized);
      }
  EXPECT_GT(far, 3u);
}

std::string error_of(const std::vector<Vec3d>& p) {
  try {
    tessellate(p);
  } catch (const TessellationError& e) {
    return e.what();
  }
  return "";
}

TEST(DelaunayStrain, DegenerateInputIsANamedError) {
  EXPECT_NE(error_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).find("at least 4"), std::string::npos);
  EXPECT_NE(error_of({}).find("at least 4"), std::string::npos);
  std::vector<Vec3d> plane;
  for (int i = 0; i < 50; ++i) plane.push_back({std::cos(i * 1.3) * i, std::sin(i * 0.7) * i, 2.0});
  const std::string coplanar = error_of(plane);
  EXPECT_NE(coplanar.find("coplanar"), std::string::npos) << coplanar;
  std::vector<Vec3d> line;
  for (int i = 0; i < 10; ++i) line.push_back({1.0 * i, 2.0 * i, -1.0 * i});
  EXPECT_NE(error_of(line).find("coplanar or collinear"), std::string::npos) << error_of(line);
  auto cloud = random_cloud(20, 1);
  cloud[7][1] = std::nan("");
  EXPECT_NE(error_of(cloud).find("point 7 has a non-finite"), std::string::npos) << error_of(cloud);
  cloud[7][1] = INFINITY;
  EXPECT_NE(error_of(cloud).find("point 7"), std::string::npos);

  const auto x = random_cloud(20, 2);
  const DelaunayMesh mesh = tessellate(x);
  EXPECT_THROW(volumetric_strain(mesh, std::vector<Vec3d>(19)), std::invalid_argument);
  auto bad = x;
  bad[3][2] = std::nan("");
  EXPECT_THROW(volumetric_strain(mesh, bad), TessellationError);
}

TEST(DelaunayStrain, DuplicatePointsAreLeftOutNotFatal) {
  auto x = random_cloud(100, 4);
  x.push_back(x[10]);
  x.push_back(x[20]);
  const DelaunayMesh mesh = tessellate(x);
  EXPECT_EQ(mesh.unused_points, 2u);
  double v = 0;
  for (double t : mesh.volume_m3) v += t;
  EXPECT_GT(v, 0.3);
}

TEST(DelaunayStrain, TheReportWritesATetraVtuAndItsNumbers) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "voidspan_strain_report_test";
  fs::remove_all(dir);
  const auto x = random_cloud(200, 8);
  const double k = 1.05;
  const auto now = mapped(x, {k, 0, 0, 0, k, 0, 0, 0, k});
  StrainReportOptions o;
  o.zone.kind = Region::Kind::vertical_cylinder;
  o.zone.centre_m = {0.5, 0.5};
  o.zone.radius_m = 0.25;
  o.zone.z_min_m = 0.2;
  o.dilation_threshold = 0.1;  // above k^3 - 1 = 0.157... below: the zone is the kept mesh
  const StrainSummary s = delaunay_strain_report(x, now, o, dir.string());
  EXPECT_EQ(s.bodies, 200u);
  EXPECT_NEAR(s.in_zone.expansion_coefficient, k * k * k, 1e-12);
  EXPECT_NEAR(s.all.expansion_coefficient_all, k * k * k, 1e-12);
  EXPECT_LE(s.dilated.tets, s.tets - s.excluded);
  EXPECT_GT(s.dilated.tets, (s.tets - s.excluded) * 9 / 10);
  EXPECT_EQ(s.excluded, s.slivers + s.oversized - [&] {
    const DelaunayMesh m = tessellate(x);
    std::size_t both = 0;
    for (auto f : m.flags) both += (f & kSliver) && (f & kOversized);
    return both;
  }());
  const nlohmann::json j = to_json(s);
  EXPECT_DOUBLE_EQ(j.at("expansion_coefficient").get<double>(), s.in_zone.expansion_coefficient);
  EXPECT_EQ(j.at("tets").get<std::size_t>(), s.tets);
  EXPECT_NE(j.at("zone").get<std::string>().find("vertical cylinder of radius 0.25 m"), std::string::npos);

  using namespace io::testing;
  const std::string xml = read_text(s.vtu_path);
  EXPECT_EQ(fs::path(s.vtu_path).filename(), "delaunay_strain.vtu");
  EXPECT_EQ(xml_balance_error(xml), "");
  EXPECT_EQ(attributes(xml, "Piece", "NumberOfCells"), std::vector<std::string>{std::to_string(s.tets)});
  EXPECT_EQ(attributes(xml, "Piece", "NumberOfPoints"), std::vector<std::string>{"200"});
  const auto types = data_array(xml, "types");
  ASSERT_EQ(types.size(), s.tets);
  for (double t : types) ASSERT_EQ(t, 10.0);  // VTK_TETRA
  const auto dv = data_array(xml, "dV_over_V");
  ASSERT_EQ(dv.size(), s.tets);
  for (double v : dv) ASSERT_NEAR(v, k * k * k - 1, 1e-12);
  EXPECT_EQ(data_array(xml, "offsets").back(), 4.0 * static_cast<double>(s.tets));
  EXPECT_EQ(data_array(xml, "displacement_m").size(), 3u * 200u);
  EXPECT_EQ(data_array(xml, "zone").size(), s.tets);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace voidspan::dem::strain
