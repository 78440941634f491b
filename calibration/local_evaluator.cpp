#include "calibration/local_evaluator.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "calibration/errors.h"

namespace voidspan::calib {

LocalEvaluator::LocalEvaluator(EvalFunction fn, int workers) : fn_(std::move(fn)), workers_(workers) {
  if (workers < 1) throw CalibInputError("evaluator.workers", "must be >= 1, got " + std::to_string(workers));
  if (!fn_) throw CalibInputError("evaluator.function", "must be set");
}

std::vector<EvalOutcome> LocalEvaluator::run_batch(const std::vector<EvalRequest>& requests) {
  std::vector<EvalOutcome> out(requests.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> abort{false};
  std::exception_ptr first_error;
  std::mutex mutex;  // serialises notify_finished and first_error

  // Workers pull the next request index: results land at their index, so the order of
  // completion never shows in the output.
  auto work = [&] {
    for (std::size_t i = next++; i < requests.size() && !abort; i = next++) {
      try {
        out[i] = evaluate_timed(fn_, requests[i]);
        const std::lock_guard lock(mutex);
        notify_finished(i, out[i]);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!first_error) first_error = std::current_exception();
        abort = true;
      }
    }
  };
  const auto n_threads = std::min<std::size_t>(static_cast<std::size_t>(workers_), requests.size());
  if (n_threads <= 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(n_threads);
    for (std::size_t t = 0; t < n_threads; ++t) pool.emplace_back(work);
  }
  if (first_error) std::rethrow_exception(first_error);
  return out;
}

}  // namespace voidspan::calib
