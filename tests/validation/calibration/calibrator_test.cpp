// The calibrator on the synthetic noisy triaxial (unit/calibration/synthetic_triaxial.h):
// recovery of known parameters within a run budget, CI coverage, one-parameter
// polish, an unreachable target, and resume after a kill.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "calibration/calibrator.h"
#include "calibration/errors.h"
#include "calibration/local_evaluator.h"
#include "unit/calibration/synthetic_triaxial.h"

namespace voidspan::calib {
namespace {

using test::deg;
using test::SyntheticTriaxial;

// The default budget of a 3-parameter calibration (calibration.md §5.2: 65-105 runs).
constexpr int kBudget = 100;

CalibratorOptions options(std::uint64_t seed = 1) {
  CalibratorOptions o;
  o.budget = kBudget;
  o.seed = seed;
  o.protocol = "synthetic triaxial v1";
  return o;
}

/// A calibration of `space` to `targets` on the model within `budget` runs (2 workers,
/// the store in memory).
CalibrationSummary calibrate(const SyntheticTriaxial& model, const ParamSpace& space,
                             const std::vector<TargetDef>& targets, int budget = kBudget) {
  LocalEvaluator ev(model, 2);
  EvalStore store;
  CalibratorOptions o = options();
  o.budget = budget;
  return Calibrator(space, TargetSet(targets), o, ev, store).run();
}

/// Forwards to another evaluator and throws ("killed") after `runs` runs, the runs
/// before the kill reported (hence stored) as a real kill would leave them.
class KillAfter final : public BatchEvaluator {
 public:
  KillAfter(BatchEvaluator& inner, int runs) : inner_(inner), left_(runs) {
    inner_.on_finished([this](std::size_t i, const EvalOutcome& o) { notify_finished(i, o); });
  }
  std::vector<EvalOutcome> run_batch(const std::vector<EvalRequest>& requests) override {
    if (static_cast<int>(requests.size()) <= left_) {
      left_ -= static_cast<int>(requests.size());
      return inner_.run_batch(requests);
    }
    inner_.run_batch({requests.begin(), requests.begin() + left_});
    left_ = 0;
    throw std::runtime_error("killed");
  }

 private:
  BatchEvaluator& inner_;
  int left_;
};

TEST(Calibrator, RecoversKnownParametersWithinTheBudget) {
  const SyntheticTriaxial model;
  const ParamSpace space = model.space();
  const std::vector<double> truth = model.true_theta();
  const CalibrationSummary s = calibrate(model, space, model.targets_at(truth));

  EXPECT_EQ(s.status, "met");
  EXPECT_LE(s.triaxial_runs, kBudget);
  EXPECT_EQ(s.optimizer, "LN_BOBYQA");
  for (std::size_t p = 0; p < space.size(); ++p) {
    const ParameterResult& r = s.parameters[p];
    EXPECT_LE(r.ci_low, truth[p]) << r.name;
    EXPECT_GE(r.ci_high, truth[p]) << r.name;
    // Within 0.05 of the unit box (a few % of k_n or alpha, ~2 deg of friction angle).
    EXPECT_NEAR(r.unit_value, space.to_unit(p, truth[p]), 0.05) << r.name;
    EXPECT_FALSE(r.active_bound) << r.name;
    EXPECT_FALSE(r.not_determined) << r.name;
  }
  for (const TargetResult& t : s.targets) {
    EXPECT_TRUE(t.met) << t.name;
    EXPECT_EQ(t.values.size(), 8u);
    EXPECT_GT(t.crn_correlation, 0.5) << t.name;  // the model's rho is 0.9
  }
  std::printf("[recovery] %d runs (plan: A %d, DOE %d, polish %d, jacobian %d, verify %d), %d polish points, start %s, "
              "stop '%s', J = %.3g, cond = %.3g\n",
              s.triaxial_runs, s.plan.noise_runs, s.plan.doe_points, s.plan.polish_runs, s.plan.jacobian_runs,
              s.plan.verify_runs, s.polish_points, s.start_point.c_str(), s.optimizer_stop.c_str(), s.objective,
              s.jacobian_condition);
  if (std::getenv("VOIDSPAN_CALIB_TRACE"))
    for (const HistoryEntry& h : s.history)
      std::printf("[trace] %-8s u = (%.4f, %.4f, %.4f) J = %.4g runs %d\n", h.phase.c_str(), h.unit[0], h.unit[1],
                  h.unit[2], h.objective, h.runs_used);
  for (std::size_t p = 0; p < space.size(); ++p)
    std::printf("[recovery] %-10s true %.6g  fit %.6g  CI [%.6g, %.6g]\n", s.parameters[p].name.c_str(), truth[p],
                s.parameters[p].value, s.parameters[p].ci_low, s.parameters[p].ci_high);
}

TEST(Calibrator, ConfidenceIntervalsCoverTheTruthAtAbout95Percent) {
  // Each replication draws the experimental error of the targets (s_i z_i) and a new
  // CRN seed set, so both sources the CI claims to carry vary.
  const SyntheticTriaxial model;
  const ParamSpace space = model.space();
  const std::vector<double> truth = model.true_theta();
  constexpr int kReps = 40;
  std::vector<int> covered(space.size(), 0);
  int met = 0, runs = 0;
  for (int rep = 0; rep < kReps; ++rep) {
    auto targets = model.targets_at(truth);
    for (std::size_t i = 0; i < targets.size(); ++i)
      targets[i].value += targets[i].tolerance * SyntheticTriaxial::normal(1000 * rep + i + 17);
    LocalEvaluator ev(model, 1);
    EvalStore store;
    const CalibrationSummary s =
        Calibrator(space, TargetSet(targets), options(100 + rep), ev, store).run();
    for (std::size_t p = 0; p < space.size(); ++p)
      covered[p] += s.parameters[p].ci_low <= truth[p] && truth[p] <= s.parameters[p].ci_high;
    met += s.status == "met";
    runs += s.triaxial_runs;
  }
  for (std::size_t p = 0; p < space.size(); ++p) {
    std::printf("[coverage] %-10s %d / %d\n", space.params()[p].name.c_str(), covered[p], kReps);
    // 95 % nominal; 40 draws put 3 binomial sd at ~10 %, so below 80 % is a defect.
    EXPECT_GE(covered[p], 32) << space.params()[p].name;
  }
  std::printf("[coverage] status met in %d / %d, mean runs %.1f\n", met, kReps, static_cast<double>(runs) / kReps);
}

TEST(Calibrator, OneFittedParameterIsPolishedByCobyla) {
  const SyntheticTriaxial model;
  auto defs = default_dem_params(model.diameter_m, model.pressure_Pa);
  const std::vector<double> truth = model.true_theta();
  defs[0].fixed = truth[0];
  defs[1].fixed = truth[1];
  auto targets = model.targets_at(truth);
  targets.resize(2);  // the friction angles
  const CalibrationSummary s = calibrate(model, ParamSpace(defs), targets, 50);
  EXPECT_EQ(s.optimizer, "LN_COBYLA");
  EXPECT_EQ(s.status, "met");
  EXPECT_LE(s.parameters[2].ci_low, truth[2]);
  EXPECT_GE(s.parameters[2].ci_high, truth[2]);
  EXPECT_EQ(s.parameters[0].value, truth[0]);
  std::printf("[one parameter] %d runs, mu = %.4f (true %.4f), CI [%.4f, %.4f]\n", s.triaxial_runs,
              s.parameters[2].value, truth[2], s.parameters[2].ci_low, s.parameters[2].ci_high);
}

TEST(Calibrator, UnreachableTargetEndsNotMetOnTheBound) {
  const SyntheticTriaxial model;
  auto targets = model.targets_at(model.true_theta());
  targets[0].value = deg(70.0);  // phi_peak saturates at 46 deg for mu <= 1
  targets.resize(1);
  auto defs = default_dem_params(model.diameter_m, model.pressure_Pa);
  defs[0].fixed = model.true_theta()[0];
  const CalibrationSummary s = calibrate(model, ParamSpace(defs), targets, 70);
  EXPECT_EQ(s.status, "not_met");
  EXPECT_FALSE(s.targets[0].met);
  const ParameterResult& mu = s.parameters[2];
  EXPECT_TRUE(mu.active_bound);
  EXPECT_NEAR(mu.unit_value, 1.0, 1e-3);
  // The best point reached: phi_peak at the top of its range.
  EXPECT_NEAR(s.targets[0].mean, model.phi_peak(1.0), 4.0 * model.sd_phi_peak);
  // alpha is seen by no target.
  EXPECT_TRUE(s.parameters[1].not_determined);
  bool warned = false;
  for (const auto& w : s.warnings) warned |= w.find("misfit") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Calibrator, ResumeAfterAKillReplaysTheStoreAndEndsWithTheSameAnswer) {
  const SyntheticTriaxial model;
  const ParamSpace space = model.space();
  const TargetSet targets(model.targets_at(model.true_theta()));
  const auto dir = std::filesystem::temp_directory_path() / ("voidspan_resume_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string whole = (dir / "whole" / kStoreFileName).string();
  const std::string cut = (dir / "cut" / kStoreFileName).string();

  LocalEvaluator ev(model, 2);
  CalibrationSummary reference;
  {
    EvalStore store(whole, StoreMode::overwrite);
    reference = Calibrator(space, targets, options(), ev, store).run();
  }
  constexpr int kKilledAfter = 41;  // in the middle of the polish
  {
    EvalStore store(cut, StoreMode::overwrite);
    KillAfter killer(ev, kKilledAfter);
    EXPECT_THROW(Calibrator(space, targets, options(), killer, store).run(), std::runtime_error);
  }
  {  // and the kill also cut the next record in half
    std::ofstream(cut, std::ios::app) << "{\"key\":\"0123";
  }
  EvalStore store(cut, StoreMode::resume);
  EXPECT_EQ(store.size(), static_cast<std::size_t>(kKilledAfter));
  EXPECT_EQ(store.warnings().size(), 1u);
  LocalEvaluator fresh(model, 2);
  const CalibrationSummary resumed = Calibrator(space, targets, options(), fresh, store).run();

  EXPECT_EQ(resumed.runs_replayed, kKilledAfter);
  EXPECT_EQ(resumed.runs_executed, reference.triaxial_runs - kKilledAfter);
  EXPECT_EQ(resumed.triaxial_runs, reference.triaxial_runs);
  EXPECT_EQ(resumed.status, reference.status);
  EXPECT_EQ(resumed.objective, reference.objective);  // bitwise: replay is exact
  ASSERT_EQ(resumed.history.size(), reference.history.size());
  for (std::size_t h = 0; h < resumed.history.size(); ++h) {
    EXPECT_EQ(resumed.history[h].unit, reference.history[h].unit) << h;
    EXPECT_EQ(resumed.history[h].means, reference.history[h].means) << h;
  }
  for (std::size_t p = 0; p < space.size(); ++p) {
    EXPECT_EQ(resumed.parameters[p].value, reference.parameters[p].value);
    EXPECT_EQ(resumed.parameters[p].ci_low, reference.parameters[p].ci_low);
    EXPECT_EQ(resumed.parameters[p].ci_high, reference.parameters[p].ci_high);
  }
  // A second resume over the complete store runs nothing.
  LocalEvaluator idle([](const EvalRequest&) -> EvalOutcome { throw std::logic_error("nothing should run"); }, 1);
  const CalibrationSummary again = Calibrator(space, targets, options(), idle, store).run();
  EXPECT_EQ(again.runs_executed, 0);
  EXPECT_EQ(again.objective, reference.objective);
  std::filesystem::remove_all(dir);
}

TEST(Calibrator, FailedRunsAreRetriedWithReserveSeedsAndCounted) {
  // One run in ten fails (by a hash of seed and theta, so a retry with the reserve
  // seed usually succeeds), as a DEM run that misses its porosity would.
  const SyntheticTriaxial model;
  auto flaky = [&model](const EvalRequest& r) {
    if (SyntheticTriaxial::normal(r.seed ^ std::bit_cast<std::uint64_t>(r.theta_physical[2])) > 1.2816)
      throw RunFailure("porosity not reached");
    return model(r);
  };
  LocalEvaluator ev(flaky, 2);
  EvalStore store;
  const CalibrationSummary s =
      Calibrator(model.space(), TargetSet(model.targets_at(model.true_theta())), options(), ev, store).run();
  EXPECT_GT(s.runs_failed, 0);
  EXPECT_LE(s.triaxial_runs, kBudget);
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_LE(s.parameters[p].ci_low, model.true_theta()[p]) << s.parameters[p].name;
    EXPECT_GE(s.parameters[p].ci_high, model.true_theta()[p]) << s.parameters[p].name;
  }
  std::printf("[failures] %d of %d runs failed, status %s\n", s.runs_failed, s.triaxial_runs, s.status.c_str());
}

TEST(Calibrator, BudgetAndOptionErrorsNameTheField) {
  auto field_of = [](std::size_t n, CalibratorOptions o) {
    try {
      plan_budget(n, o);
    } catch (const CalibInputError& e) {
      return e.field();
    }
    return std::string();
  };
  CalibratorOptions o = options();
  o.budget = 40;
  EXPECT_EQ(field_of(3, o), "options.budget");
  o = options();
  o.doe_points = 80;
  EXPECT_EQ(field_of(3, o), "options.doe_points");
  o = options();
  o.noise_seeds = 1;
  EXPECT_EQ(field_of(3, o), "options.noise_seeds");
  o = options();
  o.initial_step = 0.5;
  EXPECT_EQ(field_of(3, o), "options.initial_step");
  // The default budget leaves room for a DOE of twice the surrogate's 10 terms.
  const BudgetPlan p = plan_budget(3, options());
  EXPECT_EQ(p.noise_runs + p.doe_points + p.polish_runs + p.jacobian_runs + p.verify_runs, kBudget);
  EXPECT_GT(p.doe_points, 10);
}

}  // namespace
}  // namespace voidspan::calib
