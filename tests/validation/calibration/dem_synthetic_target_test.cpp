// Synthetic target with the real DEM triaxial (issue 11 §3): phi_peak produced by the
// triaxial at a known mu is handed to the calibrator, which fits mu alone (1-D, COBYLA)
// and must give mu back within what the target's tolerance and the seed noise allow.
//
// Each packing is prepared once (DemTriaxialRunner with a reference: the calibrator's
// reuse_preparation; frictionless compaction does not depend on mu anyway) and every run
// consolidates it at its mu and shears it. That keeps ~25 triaxial runs of 100 clusters
// within the suite's budget.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "calibration/calibrator.h"
#include "calibration/local_evaluator.h"
#include "calibration/seed_plan.h"
#include "calibration/triaxial_dem.h"

namespace voidspan::calib {
namespace {

constexpr double kTrueMu = 0.3;
constexpr double kKn = 1e6, kRatio = 0.5;
/// The target's tolerance s on phi_peak.
constexpr double kTolDeg = 1.0;

TriaxialProtocol tiny_protocol() {
  TriaxialProtocol p;
  p.sample.count = 100;
  p.sigma3_Pa = 10e3;
  p.preparation.mode = TriaxialPreparationSpec::Mode::compaction;  // mu_g = 0: the same packing for any mu
  p.porosity_inset_D = 0.0;     // 100 clusters leave no inner volume worth measuring
  p.shear.inertial_number = 5e-3;
  p.shear.max_axial_strain = 0.03;
  p.shear.stop_at_peak = true;  // the peak of a dense sample is at ~1.5 %
  p.shear.output_every_strain = 5e-4;
  return p;
}

TEST(DemSyntheticTarget, RecoversTheFrictionCoefficientFromItsOwnPhiPeak) {
  const TriaxialProtocol p = tiny_protocol();
  // Each seed prepared once at the true parameters (the calibrator's reuse_preparation).
  const DemTriaxialRunner runner(p, {kKn, kRatio, kTrueMu});
  auto defs = default_dem_params(0.5 * (p.sample.diameter_min_m + p.sample.diameter_max_m), p.sigma3_Pa);
  defs[0].fixed = kKn;
  defs[1].fixed = kRatio;
  const ParamSpace space(defs);

  CalibratorOptions o;
  o.budget = 26;
  o.noise_seeds = 2;
  o.crn_seeds = 2;
  o.verify_seeds = 2;
  o.seed = 1;
  o.protocol = "dem synthetic target v1";

  // The target: phi_peak at the true mu, the mean over the fit's CRN packings, so the
  // fit can reach it exactly and the recovery error is the optimiser's, not the seeds'.
  const SeedPlan plan = make_seed_plan(o.seed, static_cast<std::size_t>(std::max(o.noise_seeds, o.crn_seeds)),
                                       static_cast<std::size_t>(o.crn_seeds), static_cast<std::size_t>(o.verify_seeds));
  double phi_true = 0.0;
  for (int k = 0; k < o.crn_seeds; ++k)
    phi_true += analyse_triaxial(runner.run({kKn, kRatio, kTrueMu}, plan.crn[static_cast<std::size_t>(k)])).phi_peak;
  phi_true /= o.crn_seeds;
  const double tol = kTolDeg * std::numbers::pi / 180.0;

  LocalEvaluator ev(make_triaxial_evaluation(space, runner), 1);
  EvalStore store;
  const CalibrationSummary s = Calibrator(space, TargetSet({{"phi_peak", phi_true, tol, 1.0}}), o, ev, store).run();
  const ParameterResult& mu = s.parameters[2];
  const double sigma = s.targets[0].noise_sigma;
  // The polish stops at J <= 0.25: |phi(mu) - phi*| <= 0.5 sqrt(s^2 + sigma^2/m); over
  // the slope dphi/dmu (the CI's finite difference, in mu) that is the recovery bound.
  const double dphi_du = s.jacobian[0][0];
  const double du_dmu = 1.0 / ((1.0 + kTrueMu * kTrueMu) * (std::atan(defs[2].upper) - std::atan(defs[2].lower)));
  const double slope = std::abs(dphi_du * du_dmu);
  const double bound = 0.5 * std::sqrt(tol * tol + sigma * sigma / o.crn_seeds) / slope;
  std::printf("[dem synthetic] phi* = %.3f deg at mu = %.3f; recovered mu = %.4f, CI [%.4f, %.4f], %d runs, "
              "noise %.3f deg, slope %.1f deg per unit mu, bound %.4f\n",
              phi_true * 180 / std::numbers::pi, kTrueMu, mu.value, mu.ci_low, mu.ci_high, s.triaxial_runs,
              sigma * 180 / std::numbers::pi, slope * 180 / std::numbers::pi, bound);
  EXPECT_GT(slope * 180 / std::numbers::pi, 10.0);  // phi_peak does see mu here (measured ~ 40 deg per unit)
  // Twice the stopping bound: phi_peak(mu) on two packings is not smooth at the 0.1 deg scale.
  EXPECT_NEAR(mu.value, kTrueMu, 2.0 * bound);
  EXPECT_LE(mu.ci_low, kTrueMu);
  EXPECT_GE(mu.ci_high, kTrueMu);
  EXPECT_LE(s.triaxial_runs, o.budget);
}

}  // namespace
}  // namespace voidspan::calib
