// The calibration pipeline of calibration.md §5.2, scaled to a run budget:
//   A  noise & CRN check: noise_seeds seeds at the box centre and at an offset point
//      -> sigma_i, rho_i per target;
//   B  Latin-hypercube DOE on one CRN seed (when the budget allows);
//   C  quadratic response surfaces -> the polish start point;
//   D  NLopt LN_BOBYQA (LN_COBYLA for one parameter) in the unit box, each point the
//      CRN mean over the seed set S run as one batch, tolerances from the noise;
//   E  verification at theta* on fresh seeds -> met / not_met per target;
// then a Laplace CI from a finite-difference Jacobian of the CRN means at theta*.
// Every run goes through the evaluation store; rerunning a calibration over the store
// of an interrupted one replays the stored runs and ends with the same result.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "calibration/calibration_summary.h"
#include "calibration/eval_store.h"
#include "calibration/evaluator.h"
#include "calibration/param_space.h"
#include "calibration/targets.h"

namespace voidspan::calib {

struct CalibratorOptions {
  int budget = 100;             ///< max triaxial runs (executed or replayed); phases are sized from it
  int noise_seeds = 4;          ///< A: seeds per point, >= 2
  double noise_offset = 0.15;   ///< A: offset of the second point in every unit coordinate, (0, 0.5)
  int crn_seeds = 3;            ///< m: CRN seeds averaged per polish point, >= 1
  int doe_points = -1;          ///< B: -1 sized from the budget, 0 none
  int verify_seeds = 8;         ///< E: fresh seeds at theta*, >= 2
  double initial_step = 0.15;   ///< D: initial trust radius (rhobeg) in unit coordinates, (0, 0.5)
  double fd_step = 0.05;        ///< CI: finite-difference step in unit coordinates, (0, 0.25]
  /// D stops once J <= stopval_per_target * sum(w): tighter than the "J ~ number of
  /// targets" of a statistically adequate fit, because "met" asks |mean - y*| <= s on
  /// fresh seeds, which a fit with every residual at one standard deviation fails half
  /// the time.
  double stopval_per_target = 0.25;
  std::uint64_t seed = 1;       ///< master seed of the seed plan and the DOE
  /// Text of everything else that fixes a run (triaxial setup, analysis options):
  /// part of every evaluation key, so a changed setup never reuses stored runs.
  std::string protocol;
};

/// The phase sizes for n fitted parameters; throws CalibInputError naming the option
/// (e.g. "options.budget" when the budget cannot cover the phases).
BudgetPlan plan_budget(std::size_t fitted_parameters, const CalibratorOptions& options);

class Calibrator {
 public:
  /// Validates the options against the space (throws CalibInputError). The evaluator
  /// and the store must outlive the calibrator.
  Calibrator(ParamSpace space, TargetSet targets, CalibratorOptions options, BatchEvaluator& evaluator,
             EvalStore& store);
  /// Runs (or, over a store, replays and continues) the whole pipeline. Exceptions of
  /// the evaluator propagate; the runs finished before are in the store.
  CalibrationSummary run();

 private:
  ParamSpace space_;
  TargetSet targets_;
  CalibratorOptions options_;
  BudgetPlan plan_;
  BatchEvaluator& evaluator_;
  EvalStore& store_;
};

}  // namespace voidspan::calib
