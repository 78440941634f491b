// How the calibrator obtains triaxial results: a batch of (theta, seed) requests in,
// one outcome per request out, in request order. Implementations decide where the
// runs execute (local threads: local_evaluator.h; MPI ranks: mpi_evaluator.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace voidspan::calib {

struct EvalRequest {
  std::vector<double> theta_physical;  ///< every parameter of the ParamSpace, in its order (fixed ones too)
  std::uint64_t seed = 0;              ///< packing seed (CRN: the same seed gives the same packing)
};

struct EvalOutcome {
  std::map<std::string, double> outputs;  ///< to_outputs() names, SI units
  bool ok = false;                        ///< false: the run failed as a run (RunFailure)
  std::string error;                      ///< why it failed
  double wall_s = 0.0;                    ///< run time, measured by the evaluator
};

/// One triaxial run. Must be callable concurrently (each call owns its simulation) and
/// deterministic in (theta, seed). Report a failed run by throwing RunFailure or by
/// returning ok = false; any other exception aborts the calibration.
using EvalFunction = std::function<EvalOutcome(const EvalRequest&)>;

/// Calls fn, converts RunFailure into ok = false and sets wall_s. The one wrapper every
/// evaluator uses, so failures and timings mean the same whatever runs the batch.
EvalOutcome evaluate_timed(const EvalFunction& fn, const EvalRequest& request);

class BatchEvaluator {
 public:
  /// Called once per finished run, as soon as it finishes, never concurrently; the
  /// calibrator stores the outcome there so that a kill loses no finished run.
  using FinishedFn = std::function<void(std::size_t index, const EvalOutcome&)>;

  virtual ~BatchEvaluator() = default;
  /// Runs every request (concurrently if the implementation can); outcomes in request
  /// order. An exception from a run is rethrown after the runs in flight end.
  virtual std::vector<EvalOutcome> run_batch(const std::vector<EvalRequest>& requests) = 0;

  void on_finished(FinishedFn fn) { finished_ = std::move(fn); }

 protected:
  void notify_finished(std::size_t index, const EvalOutcome& outcome) const {
    if (finished_) finished_(index, outcome);
  }

 private:
  FinishedFn finished_;
};

}  // namespace voidspan::calib
