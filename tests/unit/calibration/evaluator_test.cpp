// Local thread-pool evaluator: order, failures, aborts and per-run notification.
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

#include "calibration/errors.h"
#include "calibration/local_evaluator.h"

namespace voidspan::calib {
namespace {

EvalOutcome slow_square(const EvalRequest& r) {
  // Later requests finish first, so completion order differs from request order.
  std::this_thread::sleep_for(std::chrono::milliseconds(10 - static_cast<int>(r.seed % 10)));
  if (r.seed == 13) throw RunFailure("sample collapsed");
  if (r.seed == 14) return EvalOutcome{};  // failed without saying why
  return EvalOutcome{{{"y", r.theta_physical[0] * r.theta_physical[0]}}, true, "", 0.0};
}

TEST(LocalEvaluator, ResultsComeInRequestOrderAndEveryRunIsReportedOnce) {
  LocalEvaluator ev(slow_square, 3);
  std::vector<EvalRequest> batch;
  for (std::uint64_t k = 0; k < 10; ++k) batch.push_back({{static_cast<double>(k)}, k});
  std::multiset<std::size_t> reported;
  ev.on_finished([&](std::size_t i, const EvalOutcome&) { reported.insert(i); });
  const auto out = ev.run_batch(batch);
  ASSERT_EQ(out.size(), batch.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_TRUE(out[k].ok);
    EXPECT_EQ(out[k].outputs.at("y"), static_cast<double>(k * k));
    EXPECT_GT(out[k].wall_s, 0.0);
    EXPECT_EQ(reported.count(k), 1u);
  }
}

TEST(LocalEvaluator, RunFailureIsAFailedOutcomeNotAnAbort) {
  LocalEvaluator ev(slow_square, 2);
  const auto out = ev.run_batch({{{1.0}, 13}, {{2.0}, 14}, {{3.0}, 3}});
  EXPECT_FALSE(out[0].ok);
  EXPECT_EQ(out[0].error, "sample collapsed");
  EXPECT_FALSE(out[1].ok);
  EXPECT_FALSE(out[1].error.empty());
  EXPECT_TRUE(out[2].ok);
}

TEST(LocalEvaluator, OtherExceptionsAbortTheBatchAfterTheRunsInFlight) {
  int reported = 0;
  LocalEvaluator ev(
      [](const EvalRequest& r) {
        if (r.seed == 2) throw std::logic_error("driver bug");
        return EvalOutcome{{}, true, "", 0.0};
      },
      1);
  ev.on_finished([&](std::size_t, const EvalOutcome&) { ++reported; });
  EXPECT_THROW(ev.run_batch({{{0.0}, 0}, {{0.0}, 1}, {{0.0}, 2}, {{0.0}, 3}}), std::logic_error);
  EXPECT_EQ(reported, 2);  // the two runs before the failing one were reported (and stored)
  EXPECT_THROW(LocalEvaluator(slow_square, 0), CalibInputError);
}

}  // namespace
}  // namespace voidspan::calib
