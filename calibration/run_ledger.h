// Every triaxial run of one calibration goes through the ledger: it replays runs found
// in the store, sends the others to the evaluator as one batch, stores each outcome as
// soon as its run finishes, and enforces the run budget. It counts a run once per key,
// whether executed now or replayed, so a resumed calibration spends its budget exactly
// as the uninterrupted one did.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "calibration/eval_store.h"
#include "calibration/evaluator.h"
#include "calibration/param_space.h"

namespace voidspan::calib {

/// One run: a point of the unit box and a packing seed.
struct RunJob {
  std::vector<double> unit;
  std::uint64_t seed = 0;
};

class RunLedger {
 public:
  RunLedger(const ParamSpace& space, BatchEvaluator& evaluator, EvalStore& store, std::string protocol_hash,
            int budget);

  /// Outcome per job, in job order. Throws std::logic_error when the jobs would exceed
  /// the budget (callers check cost() first); evaluator exceptions propagate.
  std::vector<EvalOutcome> run(const std::vector<RunJob>& jobs);
  /// Runs the jobs would add to used() (keys not yet used by this calibration).
  int cost(const std::vector<RunJob>& jobs) const;

  int budget() const { return budget_; }
  int used() const { return static_cast<int>(used_.size()); }
  int remaining() const { return budget_ - used(); }
  int executed() const { return executed_; }
  int replayed() const { return replayed_; }
  int failed() const { return failed_; }
  const std::string& protocol() const { return protocol_; }

 private:
  std::string key(const RunJob& job) const { return evaluation_key(protocol_, job.unit, job.seed); }
  StoreRecord record(const RunJob& job, const std::string& key, const EvalOutcome& outcome) const;

  const ParamSpace& space_;
  BatchEvaluator& evaluator_;
  EvalStore& store_;
  std::string protocol_;
  int budget_;
  std::set<std::string> used_;
  int executed_ = 0, replayed_ = 0, failed_ = 0;
};

}  // namespace voidspan::calib
