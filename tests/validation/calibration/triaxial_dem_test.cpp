// The DEM triaxial driver on small samples (docs/triaxial.md): Love-Weber against wall
// stresses at equilibrium, REDF to a target porosity, a full test with finite measures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include "calibration/errors.h"
#include "calibration/triaxial_dem.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::calib {
namespace {

/// fem-dem §4.10: Love-Weber and wall stresses agree within 1-2 % at equilibrium.
constexpr double kStressAgreement = 0.02;
/// The driver's own acceptance band for REDF (issue 11).
constexpr double kPorosityTolerance = 0.003;

const MicroParameters kParams{1e6, 0.5, 0.5};
/// The whole box's porosity exceeds the inner volume's by at least this on a 300-cluster
/// sample (measured 0.057: inner 0.3295, box 0.3867 at inset 1).
constexpr double kWallLayerExcess = 0.03;

TriaxialProtocol small_protocol() {
  TriaxialProtocol p;
  p.sample.clusters = true;
  p.sample.count = 300;  // smaller boxes are all wall layer: Love-Weber and the walls part by > 2 %
  p.sigma3_Pa = 10e3;
  p.shear.inertial_number = 5e-3;
  p.shear.max_axial_strain = 0.03;
  p.shear.output_every_strain = 1e-3;
  p.preparation.mode = TriaxialPreparationSpec::Mode::compaction;
  p.preparation.compaction_friction = 0.0;
  // "At equilibrium": the Love-Weber average misses sum x_p (x) R_p of the residual
  // forces R_p, which add up coherently while servo faces still creep; at an unbalanced
  // force ratio of 5e-3 a loose frictional 300-cluster box is off by up to 17 %.
  p.equilibrium_unbalanced = 1e-3;
  return p;
}

const TriaxialResult& small_run() {
  static const TriaxialResult r = run_triaxial(small_protocol(), kParams, 7);
  return r;
}

TEST(TriaxialDem, LoveWeberStressAgreesWithTheWallStressesAtEquilibrium) {
  const TriaxialRow& r = small_run().rows.front();  // the consolidated sample, at rest
  EXPECT_NEAR(r.lw_sigma_zz_Pa, r.sigma1_Pa, kStressAgreement * r.sigma1_Pa);
  EXPECT_NEAR(0.5 * (r.lw_sigma_xx_Pa + r.lw_sigma_yy_Pa), r.sigma3_Pa, kStressAgreement * r.sigma3_Pa);
}

TEST(TriaxialDem, ATinyTriaxialGivesAHistoryAndFiniteMeasures) {
  const TriaxialResult& res = small_run();
  ASSERT_GT(res.rows.size(), 10u);
  for (const TriaxialRow& r : res.rows) {
    for (double v : {r.eps_a, r.eps_v, r.sigma1_Pa, r.sigma3_Pa, r.q_Pa, r.p_Pa, r.phi_mobilised_deg, r.porosity,
                     r.coordination_raw, r.coordination_mechanical, r.inertial_number, r.unbalanced_force_ratio})
      EXPECT_TRUE(std::isfinite(v)) << "step " << r.step;
    EXPECT_GT(r.porosity, 0.2);
    EXPECT_LT(r.porosity, 0.6);
  }
  EXPECT_GE(res.rows.back().eps_a, 0.03);
  const TriaxialMetrics m = analyse_triaxial(res.history);
  EXPECT_TRUE(std::isfinite(m.phi_peak));
  EXPECT_GT(m.phi_peak, 0.2);  // ~11 deg: a sheared granular sample mobilises friction
  EXPECT_TRUE(std::isfinite(m.E50));
  EXPECT_GT(m.E50, 0.0);
}

TEST(TriaxialDem, RedfReachesATargetPorosityAndRejectsOneOutOfReach) {
  TriaxialProtocol p = small_protocol();
  p.preparation.mode = TriaxialPreparationSpec::Mode::redf;
  // The search itself, on the whole box: the inner volume of 300 clusters holds ~100,
  // and near mu_g = 0.2 its n(mu_g) scatters by +-0.008, beyond the tolerance (the
  // inner-volume REDF is the golden triaxial_quick's, at the denser 0.342).
  p.porosity_inset_D = 0.0;
  p.preparation.target_porosity = 0.40;
  p.shear.max_axial_strain = 0.002;
  const TriaxialResult r = run_triaxial(p, kParams, 7);
  EXPECT_NEAR(r.porosity_after_preparation, p.preparation.target_porosity, kPorosityTolerance);
  for (const auto& n : r.notes) std::cout << n << '\n';
  p.preparation.target_porosity = 0.15;  // below random close packing of any shape here
  try {
    run_triaxial(p, kParams, 7);
    FAIL() << "expected CalibInputError";
  } catch (const CalibInputError& e) {
    EXPECT_EQ(e.field(), "preparation.target_porosity") << e.what();
  }
}

TEST(TriaxialDem, TheTimeStepSafetyFactorScalesTheShearStep) {
  // time_step.safety_factor: the share of the stable limit (bench_triaxial_sweep.sh
  // varies it). The limit depends on masses and k_n only, so the step is proportional.
  TriaxialProtocol p = small_protocol();
  p.sample.count = 60;
  p.shear.max_axial_strain = 1e-3;
  const TriaxialResult a = run_triaxial(p, kParams, 3);
  p.time_step_safety = 0.1;
  const TriaxialResult b = run_triaxial(p, kParams, 3);
  EXPECT_NEAR(b.time_step_s / a.time_step_s, 0.5, 1e-12);
  p.time_step_safety = 1.5;
  EXPECT_THROW(run_triaxial(p, kParams, 3), CalibInputError);
}

TEST(TriaxialDem, APreparedSampleReshearsBitwiseAndScalesTheStepWithKn) {
  // The calibrator's reuse_preparation: a sample prepared once and restored gives the
  // run of a fresh preparation bit for bit at the same parameters; at 4 k_n the step is
  // half (the limit goes as sqrt(m / k_n)) and the preparation is the same.
  TriaxialProtocol p = small_protocol();
  p.sample.count = 60;
  p.shear.max_axial_strain = 1e-3;
  const TriaxialResult fresh = run_triaxial(p, kParams, 3);
  const PreparedSample ps = prepare_sample(p, kParams, 3);
  const TriaxialResult again = run_triaxial(p, kParams, 3, "", &ps);
  ASSERT_EQ(again.rows.size(), fresh.rows.size());
  for (std::size_t i = 0; i < fresh.rows.size(); ++i) {
    EXPECT_EQ(again.rows[i].step, fresh.rows[i].step);
    EXPECT_EQ(again.rows[i].q_Pa, fresh.rows[i].q_Pa) << "row " << i;
    EXPECT_EQ(again.rows[i].eps_v, fresh.rows[i].eps_v) << "row " << i;
  }
  const MicroParameters stiffer{4.0 * kParams.k_n, kParams.kt_over_kn, 0.3};
  const TriaxialResult s = run_triaxial(p, stiffer, 3, "", &ps);
  EXPECT_NEAR(s.time_step_s / fresh.time_step_s, 0.5, 1e-12);
  EXPECT_EQ(s.porosity_after_preparation, fresh.porosity_after_preparation);
}

TEST(TriaxialDem, TheRunnerPreparesEachSeedOnceWhenReusing) {
  TriaxialProtocol p = small_protocol();
  p.sample.count = 40;
  p.shear.max_axial_strain = 5e-4;
  const DemTriaxialRunner runner(p, kParams);
  const MicroParameters other{kParams.k_n, 0.3, 0.2};
  // Two threads ask for seed 5 at once: one prepares, the other waits for it.
  TriaxialHistory h1, h2;
  std::thread t([&] { h1 = runner.run(kParams, 5); });
  h2 = runner.run(other, 5);
  t.join();
  EXPECT_EQ(runner.preparations(), 1u);
  EXPECT_FALSE(h1.eps_a.empty());
  EXPECT_FALSE(h2.eps_a.empty());
  (void)runner.run(other, 6);
  EXPECT_EQ(runner.preparations(), 2u);
}

TEST(TriaxialDem, InnerPorosityOfACloudMatchesMonteCarlo) {
  // The loose cloud as built (no step): bodies cut by the inner box in every way.
  const TriaxialProtocol p = small_protocol();
  const dem::Simulation sim = dem::build_simulation(triaxial_scene(p, kParams, 7));
  const double n = inner_porosity(sim, p.sample.density_kg_per_m3, 1.0);
  const auto ws = dem::walls(sim);
  const dem::ParticleView v = dem::particles(sim);
  const double d_max = 2.0 * *std::max_element(v.radius.begin(), v.radius.end());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int samples = 400'000;
  int solid = 0;
  for (int k = 0; k < samples; ++k) {
    double x[3];
    for (std::size_t a = 0; a < 3; ++a) {
      const double lo = ws[2 * a].point[a] + d_max, hi = ws[2 * a + 1].point[a] - d_max;
      x[a] = lo + (hi - lo) * u(rng);
    }
    bool in = false;
    for (std::size_t i = 0; i < v.size() && !in; ++i) {
      const double dx = x[0] - v.x[i], dy = x[1] - v.y[i], dz = x[2] - v.z[i];
      in = dx * dx + dy * dy + dz * dz <= v.radius[i] * v.radius[i];
    }
    solid += in;
  }
  const double mc = 1.0 - static_cast<double>(solid) / samples;
  const double se = std::sqrt(mc * (1.0 - mc) / samples);
  EXPECT_NEAR(n, mc, 4.0 * se) << "Monte Carlo standard error " << se;
  EXPECT_NEAR(inner_porosity(sim, p.sample.density_kg_per_m3, 0.0), measure_sample(sim, 2650, 1e4).porosity, 1e-12);  // the cloud lies inside its box
}

TEST(TriaxialDem, TheInnerVolumeLeavesOutTheLooseWallLayer) {
  // The consolidated 300-cluster sample (compaction with mu_g = 0): the box's porosity
  // includes the layer along the faces, where bodies cannot interlock with a flat wall.
  const TriaxialRow& r = small_run().rows.front();
  std::printf("[inner porosity] inner %.4f, whole box %.4f\n", r.porosity, r.box_porosity);
  EXPECT_LT(r.porosity, r.box_porosity - kWallLayerExcess);
  EXPECT_GT(r.porosity, 0.30);  // above any random packing of these clusters
  try {
    TriaxialProtocol p = small_protocol();
    const dem::Simulation sim = dem::build_simulation(triaxial_scene(p, kParams, 7));
    inner_porosity(sim, p.sample.density_kg_per_m3, 100.0);
    FAIL() << "expected CalibInputError";
  } catch (const CalibInputError& e) {
    EXPECT_EQ(e.field(), "measures.porosity_inset_D") << e.what();
  }
}

TEST(TriaxialDem, BadProtocolsAreNamed) {
  TriaxialProtocol p = small_protocol();
  p.sigma3_Pa = 0;
  EXPECT_THROW(validate_protocol(p), CalibInputError);
  p = small_protocol();
  p.shear.inertial_number = 0.05;
  try {
    validate_protocol(p);
    FAIL();
  } catch (const CalibInputError& e) {
    EXPECT_EQ(e.field(), "shear.inertial_number");
  }
  p.shear.allow_dynamic = true;
  EXPECT_NO_THROW(validate_protocol(p));
}

}  // namespace
}  // namespace voidspan::calib
