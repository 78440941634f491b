// Fibre element patch tests on the 2-triangle unit square (fem-dem §4.1) and momentum
// conservation on random large deformations (§1.4). Linear triangles reproduce a
// homogeneous deformation exactly, so the nodal forces of an edge are its traction
// times its length: the oracles are the closed forms of §1.4 and §1.6.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "validation/sheet/sheet_test_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

// Round-off of a few dozen flops on O(1) numbers, relative to the result.
constexpr double kExact = 1e-12;
// Small-strain closed forms (3 J_f eps, J_f eps) against the finite-stretch element at
// eps = 1e-3: the finite-stretch terms are O(eps) relative (3.0007e-3 J_f vs 3e-3 J_f: 2.3e-4).
constexpr double kSmallStrain = 5e-4;
// Forces that must vanish: round-off of lambda = |R a0| = 1 +- 1e-16 times J.
constexpr double kZeroForce = 1e-9;  // [N] with J = 1e4..1e6 N/m on a unit square
constexpr double kEps = 1e-3;
constexpr double kJ = 1e5;

double pi8(int k) { return k * std::numbers::pi / 8.0; }

/// Exact finite-stretch plane-strain resultants of 8 families under x = diag(lx, ly) X:
/// P = sum_k T_k a_k (x) a0_k, N_x = P_xx, N_y = P_yy.
std::pair<double, double> eight_family_exact(double jf, double lx, double ly) {
  double nx = 0, ny = 0;
  for (int k = 0; k < 8; ++k) {
    const double c = std::cos(pi8(k)), s = std::sin(pi8(k));
    const double lam = std::hypot(lx * c, ly * s);
    const double t = lam > 1 ? jf * (lam - 1) : 0.0;
    nx += t * lx * c * c / lam;
    ny += t * ly * s * s / lam;
  }
  return {nx, ny};
}

TEST(SheetPatch, OneFamilyPlaneStrainStretchIsExact) {
  TestSheet t = make_sheet(unit_square(), sheet_def({group(1, kJ)}));
  affine(t.store, diag(1 + kEps, 1));
  internal_forces(t);
  // Right edge (X = 1) resultant = J (lambda - 1) x width 1; nothing across the fibres.
  const double lam_minus_1 = (1 + kEps) - 1;  // the stretch the element sees, rounded as it is
  EXPECT_NEAR(edge_force(t.store, 0, 1.0, 0), kJ * lam_minus_1, kExact * kJ * kEps);
  EXPECT_NEAR(edge_force(t.store, 0, 0.0, 0), -kJ * lam_minus_1, kExact * kJ * kEps);
  EXPECT_EQ(edge_force(t.store, 1, 1.0, 1), 0.0);
}

TEST(SheetPatch, EightFamiliesPlaneStrain) {
  const double jf = kJ / 3;  // plane-strain mapping: J_f = J / (3N/8)
  TestSheet t = make_sheet(unit_square(), sheet_def({group(8, kJ)}));
  EXPECT_NEAR(t.store.families[0].stiffness_N_per_m, jf, kExact * jf);
  affine(t.store, diag(1 + kEps, 1));
  internal_forces(t);
  const double nx = edge_force(t.store, 0, 1.0, 0), ny = edge_force(t.store, 1, 1.0, 1);
  const auto [ex, ey] = eight_family_exact(jf, 1 + kEps, 1);
  EXPECT_NEAR(nx, ex, kExact * ex);
  EXPECT_NEAR(ny, ey, kExact * ey);
  EXPECT_NEAR(nx / (3 * jf * kEps), 1.0, kSmallStrain);  // N_x = 3 J_f eps = J eps
  EXPECT_NEAR(ny / (jf * kEps), 1.0, kSmallStrain);      // N_y = J_f eps (lateral coupling)
  EXPECT_NEAR(nx / (jf * kEps), 3.0007, 1e-4);           // fem-dem §4.1's finite-stretch value
}

TEST(SheetPatch, EightFamiliesEquibiaxial) {
  const double jf = kJ / 3;
  TestSheet t = make_sheet(unit_square(), sheet_def({group(8, kJ)}));
  affine(t.store, diag(1 + kEps, 1 + kEps));
  internal_forces(t);
  // Every family has lambda = 1 + eps: N = J_f eps sum cos^2 = 4 J_f eps exactly.
  const double lam_minus_1 = (1 + kEps) - 1;
  EXPECT_NEAR(edge_force(t.store, 0, 1.0, 0), 4 * jf * lam_minus_1, 1e-11 * 4 * jf * kEps);
  EXPECT_NEAR(edge_force(t.store, 1, 1.0, 1), 4 * jf * lam_minus_1, 1e-11 * 4 * jf * kEps);
}

TEST(SheetPatch, CompressionGivesZeroForce) {
  TestSheet t = make_sheet(unit_square(), sheet_def({group(8, kJ)}));
  affine(t.store, diag(1 - kEps, 1 - 2 * kEps));
  internal_forces(t);
  for (std::size_t i = 0; i < t.store.node_count(); ++i) {
    EXPECT_EQ(t.store.fint_x[i], 0.0);
    EXPECT_EQ(t.store.fint_y[i], 0.0);
    EXPECT_EQ(t.store.fint_z[i], 0.0);
  }
  // With a compression ratio the fibres push back, J_c (lambda - 1) per family.
  SheetDef d = sheet_def({group(1, kJ)});
  d.fibres[0].compression_ratio = 1e-3;
  TestSheet c = make_sheet(unit_square(), d);
  affine(c.store, diag(1 - kEps, 1));
  internal_forces(c);
  const double lam_minus_1 = (1 - kEps) - 1;
  EXPECT_NEAR(edge_force(c.store, 0, 1.0, 0), 1e-3 * kJ * lam_minus_1, kExact * 1e-3 * kJ * kEps);
}

TEST(SheetPatch, RigidRotationOfUnstretchedElementGivesZeroForce) {
  TestSheet t = make_sheet(unit_square(), sheet_def({group(8, kJ), group(1, 1.1e6)}));
  for (double angle : {0.3, 1.0, 2.5, std::numbers::pi}) {
    affine(t.store, rotation({0.3, -0.5, 0.8}, angle), {1.5, -2.0, 0.7});
    internal_forces(t);
    for (std::size_t i = 0; i < t.store.node_count(); ++i) {
      EXPECT_LT(std::fabs(t.store.fint_x[i]), kZeroForce) << angle;
      EXPECT_LT(std::fabs(t.store.fint_y[i]), kZeroForce) << angle;
      EXPECT_LT(std::fabs(t.store.fint_z[i]), kZeroForce) << angle;
    }
  }
}

TEST(SheetPatch, RigidRotationOfStretchedElementRotatesForces) {
  TestSheet t = make_sheet(unit_square(), sheet_def({group(8, kJ)}));
  const std::array<double, 9> U = {1 + 2 * kEps, 0.5 * kEps, 0, 0.5 * kEps, 1 + kEps, 0, 0, 0, 1};
  affine(t.store, U);
  internal_forces(t);
  const std::vector<double> f0x = t.store.fint_x, f0y = t.store.fint_y, f0z = t.store.fint_z;
  const auto R = rotation({-0.2, 0.7, 0.4}, 1.3);
  affine(t.store, matmul(R, U), {0.4, 0.1, -3.0});
  internal_forces(t);
  const double scale = kJ * kEps;
  SheetVec3 sum{0, 0, 0}, moment{0, 0, 0};
  for (std::size_t i = 0; i < t.store.node_count(); ++i) {
    const SheetVec3 f{t.store.fint_x[i], t.store.fint_y[i], t.store.fint_z[i]};
    const SheetVec3 rf{R[0] * f0x[i] + R[1] * f0y[i] + R[2] * f0z[i], R[3] * f0x[i] + R[4] * f0y[i] + R[5] * f0z[i],
                       R[6] * f0x[i] + R[7] * f0y[i] + R[8] * f0z[i]};
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k], rf[k], kExact * scale * 10) << i;
    const SheetVec3 x{t.store.x[i], t.store.y[i], t.store.z[i]};
    sum = svec::add(sum, f);
    moment = svec::add(moment, svec::cross(x, f));
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(std::fabs(sum[k]), kExact * scale);
    EXPECT_LT(std::fabs(moment[k]), 10 * kExact * scale);
  }
}

TEST(SheetPatch, CompositeOfNonwovenAndYarns) {
  // Paper's geosynthetic (physics.md decision 3): 8 orientations with plane-strain J = 25
  // kN/m (J_f = 8.333 kN/m) + yarns 1100 kN/m along x.
  FibreGroupDef yarns = group(1, 1.1e6);
  TestSheet t = make_sheet(unit_square(), sheet_def({group(8, 25e3), yarns}));
  EXPECT_NEAR(t.store.families[0].stiffness_N_per_m, 25e3 / 3, kExact * 25e3);
  EXPECT_NEAR(plane_strain_stiffness(t.store.families, 0.0), 1125e3, kExact * 1125e3);
  EXPECT_NEAR(plane_strain_stiffness(t.store.families, 90.0), 25e3, kExact * 1125e3);
  // The element: a tiny plane-strain stretch, so finite-stretch terms are 1e-6 relative.
  constexpr double eps = 1e-6;
  constexpr double kTinyStrain = 3e-6;  // O(eps) finite-stretch terms + round-off of (1 + eps) - 1
  affine(t.store, diag(1 + eps, 1));
  internal_forces(t);
  EXPECT_NEAR(edge_force(t.store, 0, 1.0, 0) / eps, 1125e3, kTinyStrain * 1125e3);
  affine(t.store, diag(1, 1 + eps));
  internal_forces(t);
  EXPECT_NEAR(edge_force(t.store, 1, 1.0, 1) / eps, 25e3, kTinyStrain * 25e3);
}

TEST(SheetPatch, MomentumIsConservedOnRandomDeformations) {
  TestSheet t = make_sheet(rectangle(1.0, 0.6, 5, 3), sheet_def({group(8, 25e3), group(1, 1.1e6)}));
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int trial = 0; trial < 20; ++trial) {
    // A large rotation, a stretch and random nodal perturbations (some fibres slack).
    affine(t.store, matmul(rotation({u(rng), u(rng), 1.0}, 20 * u(rng)), diag(1.05 + u(rng), 1.02 + u(rng), 1)));
    for (std::size_t i = 0; i < t.store.node_count(); ++i) {
      t.store.x[i] += 0.3 * u(rng);
      t.store.y[i] += 0.3 * u(rng);
      t.store.z[i] += u(rng);
    }
    internal_forces(t);
    SheetVec3 sum{0, 0, 0}, moment{0, 0, 0};
    double scale = 0;
    for (std::size_t i = 0; i < t.store.node_count(); ++i) {
      const SheetVec3 f{t.store.fint_x[i], t.store.fint_y[i], t.store.fint_z[i]};
      const SheetVec3 x{t.store.x[i], t.store.y[i], t.store.z[i]};
      sum = svec::add(sum, f);
      moment = svec::add(moment, svec::cross(x, f));
      scale += svec::norm(f);
    }
    ASSERT_GT(scale, 0.0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(std::fabs(sum[k]), kExact * scale) << trial;
      EXPECT_LT(std::fabs(moment[k]), kExact * scale) << trial;  // lever arms are O(1 m)
    }
  }
}

}  // namespace
}  // namespace voidspan::dem
