// The volume of spheres and clusters inside a box (dem_fem/diagnostics/box_cut_volume.h)
// against closed forms (spherical caps, octants, the two-sphere union) and Monte Carlo.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "dem_fem/diagnostics/box_cut_volume.h"

namespace voidspan::dem {
namespace {

constexpr double kPi = std::numbers::pi;
/// The integrator's target is 1e-10 of the sphere's volume; the closed forms are held
/// to 1e-9 (relative to the sphere).
constexpr double kClosedFormTolerance = 1e-9;

double ball(double r) { return 4.0 / 3.0 * kPi * r * r * r; }
/// Cap of height h of a sphere of radius r: pi h^2 (3r - h) / 3.
double cap(double r, double h) { return kPi * h * h * (3.0 * r - h) / 3.0; }

TEST(BoxCutVolume, ASphereCutByOnePlaneIsTheSphericalCap) {
  const double r = 0.7;
  const Vec3d c{0.1, -0.2, 0.3};
  for (double h : {0.01, 0.3, 0.7, 1.0, 1.39}) {
    // The plane z = c_z + r - h bounds the box from below: the cap of height h is inside.
    const AxisBox zbox{{-5, -5, c[2] + r - h}, {5, 5, 5}};
    EXPECT_NEAR(sphere_box_volume(c, r, zbox), cap(r, h), kClosedFormTolerance * ball(r)) << "z cut, h = " << h;
    // The same through the slice polygons (a cut across every slice).
    const AxisBox xbox{{-5, -5, -5}, {c[0] - r + h, 5, 5}};
    EXPECT_NEAR(sphere_box_volume(c, r, xbox), cap(r, h), kClosedFormTolerance * ball(r)) << "x cut, h = " << h;
    // And an oblique half-space n.x <= c.
    const Vec3d n{1.0 / std::sqrt(3.0), -1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0)};
    const HalfSpace cut{n, n[0] * c[0] + n[1] * c[1] + n[2] * c[2] - r + h};
    const AxisBox big{{-5, -5, -5}, {5, 5, 5}};
    EXPECT_NEAR(sphere_box_volume(c, r, big, std::span<const HalfSpace>(&cut, 1)), cap(r, h), kClosedFormTolerance * ball(r))
        << "oblique cut, h = " << h;
  }
}

TEST(BoxCutVolume, PlanesThroughTheCentreLeaveHalvesQuartersAndEighths) {
  const double r = 1.3;
  const Vec3d c{2, 3, 4};
  EXPECT_NEAR(sphere_box_volume(c, r, {{0, 0, 0}, {10, 10, 10}}), ball(r), 1e-14);
  EXPECT_NEAR(sphere_box_volume(c, r, {{2, 0, 0}, {10, 10, 10}}), ball(r) / 2, kClosedFormTolerance * ball(r));
  EXPECT_NEAR(sphere_box_volume(c, r, {{2, 3, 0}, {10, 10, 10}}), ball(r) / 4, kClosedFormTolerance * ball(r));
  EXPECT_NEAR(sphere_box_volume(c, r, {{0, 0, 0}, {2, 3, 4}}), ball(r) / 8, kClosedFormTolerance * ball(r));
  EXPECT_EQ(sphere_box_volume(c, r, {{3.3, 0, 0}, {10, 10, 10}}), 0.0);
}

TEST(BoxCutVolume, TheTwoSphereClusterUnionIsExactWholeAndCut) {
  // Two spheres of radius R, centres R apart along x: V = 9/4 pi R^3 (fem-dem §3.2).
  const double R = 0.5;
  const std::vector<Vec3d> c{{-0.25, 0, 0}, {0.25, 0, 0}};
  const std::vector<double> r{R, R};
  EXPECT_NEAR(union_box_volume(c, r, {{-5, -5, -5}, {5, 5, 5}}), 2.25 * kPi * R * R * R, kClosedFormTolerance);
  // A cut x <= x0 beyond the lens (|x| <= R/2) takes a cap off the second sphere only.
  for (double x0 : {0.3, 0.5, 0.7}) {
    const double v = union_box_volume(c, r, {{-5, -5, -5}, {x0, 5, 5}});
    EXPECT_NEAR(v, 2.25 * kPi * R * R * R - cap(R, 0.75 - x0), kClosedFormTolerance) << "x0 = " << x0;
  }
  // Symmetric cut through the middle: half the union.
  EXPECT_NEAR(union_box_volume(c, r, {{-5, -5, -5}, {0, 5, 5}}), 1.125 * kPi * R * R * R, kClosedFormTolerance);
}

TEST(BoxCutVolume, AnObliqueThreeSphereClusterAtABoxCornerMatchesMonteCarlo) {
  const std::vector<Vec3d> c{{0.05, 0.02, -0.03}, {0.32, 0.21, 0.17}, {-0.1, 0.28, 0.25}};
  const std::vector<double> r{0.3, 0.22, 0.26};
  const AxisBox box{{0.0, 0.1, 0.05}, {2, 2, 2}};  // a corner of the box inside the cluster
  const double v = union_box_volume(c, r, box);
  // Samples in the cluster's bounding box; the estimate's standard error is
  // V_bb sqrt(p (1 - p) / N): accepted within 4 of them.
  const Vec3d lo{-0.4, -0.3, -0.33}, hi{0.6, 0.6, 0.6};
  const double vbb = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 2'000'000;
  int hits = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3d x{lo[0] + (hi[0] - lo[0]) * u(rng), lo[1] + (hi[1] - lo[1]) * u(rng), lo[2] + (hi[2] - lo[2]) * u(rng)};
    bool in = true;
    for (std::size_t a = 0; a < 3; ++a) in = in && x[a] >= box.lo[a] && x[a] <= box.hi[a];
    bool solid = false;
    for (std::size_t m = 0; m < c.size() && in && !solid; ++m) {
      const double dx = x[0] - c[m][0], dy = x[1] - c[m][1], dz = x[2] - c[m][2];
      solid = dx * dx + dy * dy + dz * dz <= r[m] * r[m];
    }
    hits += solid;
  }
  const double p = static_cast<double>(hits) / n;
  const double se = vbb * std::sqrt(p * (1 - p) / n);
  EXPECT_NEAR(v, p * vbb, 4.0 * se) << "standard error " << se;
  EXPECT_GT(v, 0.2 * (ball(0.3) + ball(0.22) + ball(0.26)) / 3);  // not a trivially empty cut
}

}  // namespace
}  // namespace voidspan::dem
