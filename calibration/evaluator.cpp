#include "calibration/evaluator.h"

#include <chrono>

#include "calibration/errors.h"

namespace voidspan::calib {

EvalOutcome evaluate_timed(const EvalFunction& fn, const EvalRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  EvalOutcome out;
  try {
    out = fn(request);
  } catch (const RunFailure& e) {
    out = EvalOutcome{};
    out.ok = false;
    out.error = e.what();
  }
  if (!out.ok && out.error.empty()) out.error = "run reported failure without a reason";
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace voidspan::calib
