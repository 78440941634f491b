// What a calibration reports: every intermediate quantity needed to audit it (noise,
// start point, optimiser stop, Jacobian, CI, verification runs) and the history of
// evaluated points for a convergence plot. SI units throughout (angles in rad).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace voidspan::calib {

/// Run budget split over the phases (calibration.md §5.2), fixed before any run.
struct BudgetPlan {
  int noise_runs = 0;     ///< A: 2 x noise_seeds
  int doe_points = 0;     ///< B: one run each (0: no DOE, no surrogate)
  int polish_runs = 0;    ///< D: the rest, m runs per new point
  int jacobian_runs = 0;  ///< CI: finite differences, 2 n m
  int verify_runs = 0;    ///< E: verify_seeds
};

struct ParameterResult {
  std::string name;
  std::string unit;
  bool fitted = false;
  double value = 0.0;      ///< theta* (physical); the fixed value when not fitted
  double unit_value = 0.0;  ///< theta* in the unit box (fitted only)
  double ci_low = 0.0;     ///< 95 % CI (physical), clipped to the bounds
  double ci_high = 0.0;
  double unit_half_width = 0.0;  ///< 1.96 sd in unit coordinates; +inf when not determined
  /// 95 % CI with the other parameters held at theta* (physical, clipped): what the
  /// targets say of this parameter alone; narrower than the joint CI when they correlate.
  double ci_conditional_low = 0.0;
  double ci_conditional_high = 0.0;
  bool active_bound = false;     ///< theta* on a bound: the bound, not the targets, decided it
  bool not_determined = false;   ///< the CI spans at least the whole box (tiny or degenerate sensitivity)
  bool ci_clipped = false;       ///< the unclipped CI extends past a bound
};

struct TargetResult {
  std::string name;
  double target = 0.0;
  double tolerance = 0.0;
  double weight = 0.0;
  double fit_mean = 0.0;         ///< CRN mean over the fit seeds at theta*
  double mean = 0.0;             ///< over the fresh verification seeds
  double std = 0.0;
  std::vector<double> values;    ///< every successful verification run
  bool met = false;              ///< |mean - target| <= tolerance
  double noise_sigma = 0.0;      ///< phase A seed-to-seed noise
  double crn_correlation = 0.0;  ///< phase A CRN correlation rho
};

/// One evaluated point: a phase-A point, a DOE run, a polish point, a Jacobian
/// point or the verification.
struct HistoryEntry {
  std::string phase;           ///< "noise", "doe", "polish", "jacobian", "verify"
  std::vector<double> unit;
  std::vector<double> theta;   ///< every parameter, physical
  int seeds = 0;               ///< runs averaged
  int seeds_ok = 0;
  double objective = 0.0;      ///< J with m = seeds_ok (NaN when the point failed)
  std::vector<double> means;   ///< per target (empty when the point failed)
  int runs_used = 0;           ///< triaxial runs used when this point was done
};

struct CalibrationSummary {
  std::string status;             ///< "met" (every target met on fresh seeds) or "not_met"
  int triaxial_runs = 0;          ///< runs used, executed now or replayed from the store
  int runs_executed = 0;
  int runs_replayed = 0;
  int runs_failed = 0;
  BudgetPlan plan;
  std::vector<std::uint64_t> fit_seeds;     ///< the CRN set S
  std::vector<std::uint64_t> verify_seeds;  ///< fresh seeds of phase E

  double objective = 0.0;  ///< J at theta* (CRN mean over S)
  double stopval = 0.0;
  double xtol_abs = 0.0;   ///< unit coordinates, from the noise
  double ftol_abs = 0.0;
  std::string start_point;  ///< "surrogate", "doe_best" or "noise_check"
  std::vector<double> start_unit;
  std::vector<double> surrogate_r2;  ///< per target (empty without a surrogate)
  std::string optimizer;       ///< "LN_BOBYQA" (n >= 2) or "LN_COBYLA" (n = 1)
  std::string optimizer_stop;  ///< why the polish ended
  int polish_points = 0;

  std::vector<std::vector<double>> jacobian;     ///< d target_i / d u_j at theta*
  double jacobian_condition = 0.0;               ///< cond(W^1/2 J)
  std::vector<std::vector<double>> correlation;  ///< of the fitted parameters

  std::vector<ParameterResult> parameters;  ///< every parameter, in ParamSpace order
  std::vector<TargetResult> targets;
  std::vector<HistoryEntry> history;
  std::vector<std::string> warnings;
};

}  // namespace voidspan::calib
