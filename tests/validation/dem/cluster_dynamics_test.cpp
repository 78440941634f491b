// Rigid cluster dynamics (fem-dem §3.2, §4.8): engine mass/inertia from the exact
// union, the torque-free symmetric top (|L| exact, precession rate
// Omega = (I_3 - I_1) w_3 / I_1 in the body frame), and a frictional off-centre
// cluster-cluster collision conserving linear and angular momentum (Newton's third law
// at the contact point, lever arms x_c - x_G).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_fem/model/quaternion.h"
#include "dem_fem/core/simulation_state.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;
constexpr double kPi = std::numbers::pi;
// Inertia reaches the store through pow(D, 5) and a product with rho: round-off.
constexpr double kMassTol = 1e-12;
// L is updated exactly when T = 0; only normalisation round-off remains.
constexpr double kMomentumTol = 1e-12;
// Precession measured over ~3 body-frame periods at dt |w| = 1e-3: O(dt^2) phase error.
constexpr double kPrecessionTol = 1e-3;
// Leapfrog kinetic energy of a free rigid body at dt |w| = 1e-3: bounded O((dt w)^2)
// oscillation, no drift (fem-dem §4.8 asks for < 1e-6 relative).
constexpr double kEnergyOscillationTol = 1e-6;
// Exchanged momentum is summed in different orders on the two sides: round-off of the
// largest force impulse.
constexpr double kCollisionTol = 1e-10;

TEST(ClusterDynamics, EngineUsesUnionMassAndInertia) {
  const double D = 0.02, R = D / 2;
  SceneDef d = scene(material(1e6, 5e5, 0.5), {list_source({item({0, 0, 0}, D)}, true)});
  Simulation sim = build_simulation(d);
  const ClusterStore& c = sim.state().clusters;
  const double m = 2650 * 2.25 * kPi * R * R * R;
  EXPECT_NEAR(c.mass[0] / m, 1.0, kMassTol);
  EXPECT_NEAR(1.0 / c.inv_i1[0] / (17.0 / 40.0 * m * R * R), 1.0, kMassTol);
  EXPECT_NEAR(1.0 / c.inv_i2[0] / (59.0 / 80.0 * m * R * R), 1.0, kMassTol);
  EXPECT_NEAR(1.0 / c.inv_i3[0] / (59.0 / 80.0 * m * R * R), 1.0, kMassTol);
  // Members at +-d/2 = +-R/2 along the axis (world z).
  const ParticleView p = particles(sim);
  EXPECT_NEAR(std::fabs(p.z[0] - p.z[1]), R, 1e-15);
  // The overlapping members of one cluster never form a contact.
  step(sim);
  EXPECT_EQ(contact_count(sim), 0);
  EXPECT_EQ(sim.state().pairs.size(), 0u);
}

TEST(ClusterDynamics, TorqueFreeSymmetricTop) {
  const double D = 0.02;
  const double w_axial = 10.0, w_trans = 3.0;  // axis along world z at start
  SceneDef d = scene(material(1e6, 5e5, 0.5), {list_source({item({0, 0, 0}, D, {0, 0, 0}, {w_trans, 0, w_axial})}, true)});
  d.time_step.dt_s = 1e-3 / std::hypot(w_axial, w_trans);
  Simulation sim = build_simulation(d);
  const ClusterStore& c = sim.state().clusters;
  const double I1 = 1.0 / c.inv_i1[0], I2 = 1.0 / c.inv_i2[0];  // axial, transverse
  const double L0 = std::sqrt(c.Lx[0] * c.Lx[0] + c.Ly[0] * c.Ly[0] + c.Lz[0] * c.Lz[0]);
  const double E0 = energies(sim).kinetic_rotational;
  // Body-frame angular velocity; axis 1 is the symmetry axis.
  auto body_w = [&](double& b1, double& b2, double& b3) {
    const Quat q{c.qw[0], c.qx[0], c.qy[0], c.qz[0]};
    rotate_inverse(q, c.wx[0], c.wy[0], c.wz[0], b1, b2, b3);
  };
  double b1, b2, b3;
  body_w(b1, b2, b3);
  const double Omega = (I1 - I2) * b1 / I2;  // transverse components rotate at this rate
  double phase = std::atan2(b3, b2), unwrapped = 0.0, max_dE = 0.0;
  const int steps = static_cast<int>(3 * 2 * kPi / std::fabs(Omega) / time_step_s(sim));
  for (int k = 0; k < steps; ++k) {
    step(sim);
    body_w(b1, b2, b3);
    const double ph = std::atan2(b3, b2);
    double dph = ph - phase;
    if (dph > kPi) dph -= 2 * kPi;
    if (dph < -kPi) dph += 2 * kPi;
    unwrapped += dph;
    phase = ph;
    max_dE = std::max(max_dE, std::fabs(energies(sim).kinetic_rotational - E0) / E0);
  }
  const double L = std::sqrt(c.Lx[0] * c.Lx[0] + c.Ly[0] * c.Ly[0] + c.Lz[0] * c.Lz[0]);
  EXPECT_NEAR(L / L0, 1.0, kMomentumTol);
  EXPECT_NEAR(unwrapped / time_s(sim) / Omega, 1.0, kPrecessionTol);
  EXPECT_LT(max_dE, kEnergyOscillationTol) << "rotational energy oscillation";
  RecordProperty("max_rel_energy_deviation", std::to_string(max_dE));
  RecordProperty("precession_rel_error", std::to_string(unwrapped / time_s(sim) / Omega - 1.0));
}

struct Momenta {
  double p[3], L[3];
};

Momenta momenta(const Simulation& sim) {
  const ClusterStore& c = sim.state().clusters;
  Momenta m{{0, 0, 0}, {0, 0, 0}};
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double v[3] = {c.vx[k], c.vy[k], c.vz[k]}, x[3] = {c.x[k], c.y[k], c.z[k]};
    for (int a = 0; a < 3; ++a) m.p[a] += c.mass[k] * v[a];
    m.L[0] += c.mass[k] * (x[1] * v[2] - x[2] * v[1]) + c.Lx[k];
    m.L[1] += c.mass[k] * (x[2] * v[0] - x[0] * v[2]) + c.Ly[k];
    m.L[2] += c.mass[k] * (x[0] * v[1] - x[1] * v[0]) + c.Lz[k];
  }
  return m;
}

TEST(ClusterDynamics, OffCentreCollisionConservesMomenta) {
  const double D = 0.02;
  MaterialDef mat = material(1e5, 5e4, 0.4);
  mat.viscous.mode = ViscousDampingDef::Mode::ratio;
  mat.viscous.normal = 0.2;
  mat.viscous.tangential = 0.1;
  SceneDef d = scene(mat, {list_source({item({-0.02, 0.004, 0}, D, {1.0, 0, 0}, {0, 0, 5}, {0, 1, 1}),
                                        item({0.02, -0.003, 0.002}, D, {-0.5, 0, 0}, {3, 0, 0}, {1, 0, 0.3})},
                                       true)});
  Simulation sim = build_simulation(d);
  const Momenta m0 = momenta(sim);
  const double p0 = std::fabs(sim.state().clusters.mass[0] * 1.0);
  const double v0 = sim.state().clusters.vx[0];
  bool touched = false;
  for (int k = 0; k < 6000; ++k) {
    step(sim);
    touched = touched || contact_count(sim) > 0;
  }
  ASSERT_TRUE(touched);
  EXPECT_GT(std::fabs(sim.state().clusters.vx[0] - v0), 0.1) << "the clusters must exchange momentum";
  const Momenta m1 = momenta(sim);
  double Lscale = 0;
  for (int a = 0; a < 3; ++a) Lscale = std::max(Lscale, std::fabs(m0.L[a]));
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(m1.p[a], m0.p[a], kCollisionTol * p0) << "axis " << a;
    EXPECT_NEAR(m1.L[a], m0.L[a], kCollisionTol * Lscale) << "axis " << a;
  }
}

}  // namespace
}  // namespace voidspan::dem
