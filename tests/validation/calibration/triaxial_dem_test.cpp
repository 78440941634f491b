// The DEM triaxial driver on small samples (docs/triaxial.md): Love-Weber against wall
// stresses at equilibrium, REDF to a target porosity, a full test with finite measures.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/errors.h"
#include "calibration/triaxial_dem.h"

namespace voidspan::calib {
namespace {

/// fem-dem §4.10: Love-Weber and wall stresses agree within 1-2 % at equilibrium.
constexpr double kStressAgreement = 0.02;
/// The driver's own acceptance band for REDF (issue 11).
constexpr double kPorosityTolerance = 0.003;

const MicroParameters kParams{1e6, 0.5, 0.5};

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
