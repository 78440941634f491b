// Exact union mass properties of clusters (fem-dem §3.2, §4.8).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_fem/model/cluster_properties.h"

namespace voidspan::dem {
namespace {

constexpr double kPi = std::numbers::pi;
// Analytic lens formulas are exact polynomial quadratures: round-off only.
constexpr double kAnalyticTol = 1e-12;
// Column quadrature (600 x 600 midpoint columns, exact chords): the edge singularity
// of the chord length limits it to ~1e-5; fem-dem §4.8 asks for 1e-4.
constexpr double kQuadratureTol = 1e-4;

TEST(ClusterProperties, TwoSpheresAtDistanceRMatchFemDem32) {
  const double R = 0.01;
  const UnionProperties u = two_sphere_union(R, R);
  const double V = 2.25 * kPi * R * R * R;
  EXPECT_NEAR(u.volume / V, 1.0, kAnalyticTol);
  EXPECT_NEAR(u.volume / (2 * 4.0 / 3.0 * kPi * R * R * R), 27.0 / 32.0, kAnalyticTol);  // 84.375 %
  // Per unit density: I = (coefficient) * m R^2 with m = V.
  EXPECT_NEAR(u.principal[0] / (V * R * R), 17.0 / 40.0, kAnalyticTol);  // axial
  EXPECT_NEAR(u.principal[1] / (V * R * R), 59.0 / 80.0, kAnalyticTol);  // transverse
  EXPECT_NEAR(u.principal[2] / (V * R * R), 59.0 / 80.0, kAnalyticTol);
}

TEST(ClusterProperties, QuadratureAgreesWithAnalyticTwoSpheres) {
  const double R = 0.5;
  for (double d : {0.25, 0.5, 0.9}) {
    const UnionProperties a = two_sphere_union(R, d);
    const UnionProperties q = sphere_union({{0, 0, -d / 2}, {0, 0, d / 2}}, {R, R});
    EXPECT_NEAR(q.volume / a.volume, 1.0, kQuadratureTol) << "d=" << d;
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(q.principal[k] / a.principal[k], 1.0, kQuadratureTol) << "d=" << d;
    EXPECT_NEAR(q.centroid[2], 0.0, kQuadratureTol);
  }
}

TEST(ClusterProperties, SeparatedSpheresGiveParallelAxisValues) {
  // Three disjoint unit-radius spheres on the x axis at -3, 0, 3: V = 3 * 4/3 pi,
  // I_xx = 3 * 2/5 V_s, I_yy = I_zz = 3 * 2/5 V_s + 2 * 9 V_s.
  const UnionProperties q = sphere_union({{-3, 0, 0}, {0, 0, 0}, {3, 0, 0}}, {1, 1, 1});
  const double Vs = 4.0 / 3.0 * kPi;
  EXPECT_NEAR(q.volume / (3 * Vs), 1.0, kQuadratureTol);
  EXPECT_NEAR(q.principal[0] / (1.2 * Vs), 1.0, kQuadratureTol);
  EXPECT_NEAR(q.principal[2] / ((1.2 + 18.0) * Vs), 1.0, kQuadratureTol);
}

TEST(ClusterProperties, ClusterUnionOrientsAxesAlongCentreLine) {
  const UnionProperties u = cluster_union({{0.0, 0.0, 0.0}, {0.3, 0.4, 0.0}}, {0.5, 0.5});
  // Smallest moment = axial; its axis is the centre line (0.6, 0.8, 0).
  EXPECT_NEAR(std::fabs(u.axes[0][0] * 0.6 + u.axes[0][1] * 0.8), 1.0, kAnalyticTol);
  EXPECT_NEAR(u.centroid[0], 0.15, kAnalyticTol);
}

}  // namespace
}  // namespace voidspan::dem
