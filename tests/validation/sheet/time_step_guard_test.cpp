// Time-step guard of the sheet (fem-dem §1.8, §4.9). The estimate dt = 2 min sqrt(m_i/K_i)
// (sheet_time_step.h) is a rigorous bound on the linearised system. On a fibre chain it
// is exact: a 40-element strip with one family along it and y, z fixed is two fixed-fixed
// chains of 39 masses m = rho h^2/2 and springs k = J/2, whose limit is
// sqrt(m/k) / sin(39 pi / 80) = 1.0008 x the estimate sqrt(m/k): 1.05 x must diverge,
// 0.9 x stay bounded. On 2-D sheets the true limit 2 / omega_max comes from the
// eigenvalues of M^-1 K, K by central differences of the force kernel (independent of
// the bound's algebra): the estimate must be below it, by a margin stated here.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "validation/sheet/sheet_test_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

constexpr int kCells = 40;
constexpr double kJ = 1e6, kRho = 0.5, kPrestretch = 0.01;
// "Diverges": energy grows by more than this factor within 3000 steps (an unstable mode
// at 1.05 x grows by ~1.5 per step, so this is reached within tens of steps).
constexpr double kDivergenceFactor = 1e3;
// "Bounded": the leapfrog energy measure oscillates, but its late maximum does not exceed
// the early one by more than this factor.
constexpr double kBoundedFactor = 1.5;
// The Gershgorin row sum overestimates K_i where a node couples to many others at once;
// measured ratios estimate / true limit on the three sheets below: 0.816, 0.827, 0.840.
constexpr double kMinTightness = 0.5;

TestSheet chain_strip() {
  TestSheet t =
      make_sheet(rectangle(2.0, 2.0 / kCells, kCells, 1, DiagonalPattern::uniform), sheet_def({group(1, kJ)}, kRho));
  apply_sheet_support(t.store, 0, support(NodeSelectorDef::Kind::all, {false, true, true}));
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmin));
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmax));
  // Pre-stretched and gently excited: the fibres stay taut, the chain stays linear.
  affine(t.store, diag(1 + kPrestretch, 1));
  for (std::size_t i = 0; i < t.store.node_count(); ++i)
    if (t.store.motion_x[i] == static_cast<std::uint8_t>(Motion::free)) t.store.vx[i] = 1e-4 * std::sin(1.0 + 2.7 * i);
  return t;
}

/// Oscillation energy K + (E_el - E_prestress) per step over `steps` steps; returns
/// {max over the first half, max over the second half} (infinity once non-finite).
std::pair<double, double> run_at(TestSheet& t, double dt, int steps = 3000) {
  internal_forces(t);
  const double e_pre = sheet_elastic_energy(t.store, t.gather);
  double early = 0, late = 0;
  for (int k = 0; k < steps; ++k) {
    sheet_step(t.store, t.gather, {}, {dt, 0.0, false});
    const SheetEnergy e = sheet_energy(t.store, t.gather);
    const double osc = e.kinetic_J + std::fabs(e.elastic_J - e_pre);
    if (!std::isfinite(osc)) return {early, INFINITY};
    (k < steps / 2 ? early : late) = std::max(k < steps / 2 ? early : late, osc);
  }
  return {early, late};
}

TEST(SheetTimeStepGuard, EstimateMatchesChainLimit) {
  TestSheet t = chain_strip();
  const double h = 2.0 / kCells, m = kRho * h * h / 2, k = kJ / 2;
  const SheetTimeStep ts = sheet_critical_time_step(t.store);
  EXPECT_NEAR(ts.critical_s / std::sqrt(m / k), 1.0, 1e-9);
  EXPECT_NEAR(ts.stiffness_N_per_m, 4 * k, 1e-9 * k);
}

TEST(SheetTimeStepGuard, ChainAboveCriticalDiverges) {
  TestSheet t = chain_strip();
  const double dt = 1.05 * sheet_critical_time_step(t.store).critical_s;
  const double e0 = sheet_kinetic_energy(t.store, t.gather);
  const auto [early, late] = run_at(t, dt);
  EXPECT_GT(std::max(early, late), kDivergenceFactor * e0);
}

TEST(SheetTimeStepGuard, ChainBelowCriticalStaysBounded) {
  TestSheet t = chain_strip();
  const auto [early, late] = run_at(t, 0.9 * sheet_critical_time_step(t.store).critical_s);
  EXPECT_LT(late, kBoundedFactor * early);
}

/// 2 / omega_max of the free DOFs: K = -d(f - f_int)/dx by central differences (f_int only:
/// no loads), symmetrised, scaled by M^-1/2.
double true_limit(TestSheet& t) {
  SheetStore& s = t.store;
  std::vector<std::pair<std::size_t, int>> dofs;  // node, axis
  std::vector<double>* pos[3] = {&s.x, &s.y, &s.z};
  std::vector<double>* fi[3] = {&s.fint_x, &s.fint_y, &s.fint_z};
  const std::vector<std::uint8_t>* mo[3] = {&s.motion_x, &s.motion_y, &s.motion_z};
  for (std::size_t i = 0; i < s.node_count(); ++i)
    for (int a = 0; a < 3; ++a)
      if ((*mo[a])[i] == static_cast<std::uint8_t>(Motion::free)) dofs.emplace_back(i, a);
  const auto n = static_cast<Eigen::Index>(dofs.size());
  Eigen::MatrixXd K(n, n);
  constexpr double kStep = 1e-7;  // [m]: central differences, O(kStep^2) error, far from kinks
  for (Eigen::Index c = 0; c < n; ++c) {
    double& x = (*pos[dofs[c].second])[dofs[c].first];
    const double x0 = x;
    x = x0 + kStep;
    internal_forces(t);
    Eigen::VectorXd fp(n), fm(n);
    for (Eigen::Index r = 0; r < n; ++r) fp[r] = (*fi[dofs[r].second])[dofs[r].first];
    x = x0 - kStep;
    internal_forces(t);
    for (Eigen::Index r = 0; r < n; ++r) fm[r] = (*fi[dofs[r].second])[dofs[r].first];
    x = x0;
    K.col(c) = (fp - fm) / (2 * kStep);
  }
  internal_forces(t);
  Eigen::VectorXd is(n);
  for (Eigen::Index r = 0; r < n; ++r) is[r] = 1.0 / std::sqrt(s.mass[dofs[r].first]);
  const Eigen::MatrixXd A = is.asDiagonal() * (0.5 * (K + K.transpose())) * is.asDiagonal();
  const double w2 = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  return 2.0 / std::sqrt(w2);
}

/// A pre-stretched (equibiaxial 2 % + random 0.1 % perturbations: every fibre taut)
/// small sheet of the paper's composite with clamped perimeter.
TestSheet sheet2d(const SheetMesh& mesh, unsigned seed) {
  TestSheet t = make_sheet(mesh, sheet_def({group(8, 25e3), group(1, 1.1e6)}, kRho));
  apply_sheet_support(t.store, 0, support(NodeSelectorDef::Kind::boundary));
  affine(t.store, diag(1.02, 1.02));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  for (std::size_t i = 0; i < t.store.node_count(); ++i)
    if (t.store.inv_mass[i] > 0) t.store.x[i] += u(rng), t.store.y[i] += u(rng), t.store.z[i] += u(rng);
  for (std::size_t i = 0; i < t.store.node_count(); ++i)
    if (t.store.inv_mass[i] > 0)
      t.store.vx[i] = 1e-4 * std::sin(1.0 + 2.7 * i), t.store.vz[i] = 1e-4 * std::cos(3.1 * i);
  return t;
}

std::vector<SheetMesh> sheets2d() {
  std::vector<SheetMesh> m;
  m.push_back(rectangle(0.5, 0.4, 5, 4));
  m.push_back(rectangle(0.5, 0.4, 5, 4, DiagonalPattern::crossed));
  DiscMeshDef d;
  d.radius_m = 0.3;
  d.rings = 4;
  m.push_back(disc_sheet_mesh(d));
  return m;
}

TEST(SheetTimeStepGuard, EstimateIsBelowTheTrueLimitOnSheets) {
  int k = 0;
  for (const SheetMesh& mesh : sheets2d()) {
    TestSheet t = sheet2d(mesh, 7 + k);
    const double est = sheet_critical_time_step(t.store).critical_s, exact = true_limit(t);
    RecordProperty("ratio_" + std::to_string(k++), sci(est / exact));
    EXPECT_LE(est, exact);
    EXPECT_GE(est, kMinTightness * exact);
  }
}

TEST(SheetTimeStepGuard, SheetsDivergeAboveTheTrueLimitOnly) {
  int k = 0;
  for (const SheetMesh& mesh : sheets2d()) {
    TestSheet t = sheet2d(mesh, 7 + k++);
    const double exact = true_limit(t);
    TestSheet above = t, below = t;
    const double e0 = sheet_kinetic_energy(t.store, t.gather);
    const auto [ea, la] = run_at(above, 1.05 * exact);
    EXPECT_GT(std::max(ea, la), kDivergenceFactor * e0) << k;
    const auto [eb, lb] = run_at(below, 0.95 * exact);
    EXPECT_LT(lb, kBoundedFactor * eb) << k;
  }
}

}  // namespace
}  // namespace voidspan::dem
