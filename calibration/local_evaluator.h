// Runs a batch on a pool of local threads (one triaxial run per thread at a time).
// Each run may itself use OpenMP threads: keep workers x OMP threads <= cores.
#pragma once

#include "calibration/evaluator.h"

namespace voidspan::calib {

class LocalEvaluator final : public BatchEvaluator {
 public:
  /// workers >= 1 (throws CalibInputError "evaluator.workers" otherwise).
  LocalEvaluator(EvalFunction fn, int workers);
  std::vector<EvalOutcome> run_batch(const std::vector<EvalRequest>& requests) override;

 private:
  EvalFunction fn_;
  int workers_;
};

}  // namespace voidspan::calib
