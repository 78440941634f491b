#include "calibration/run_ledger.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace voidspan::calib {

RunLedger::RunLedger(const ParamSpace& space, BatchEvaluator& evaluator, EvalStore& store, std::string protocol_hash,
                     int budget)
    : space_(space), evaluator_(evaluator), store_(store), protocol_(std::move(protocol_hash)), budget_(budget) {}

int RunLedger::cost(const std::vector<RunJob>& jobs) const {
  std::set<std::string> fresh;
  for (const RunJob& j : jobs) {
    const std::string k = key(j);
    if (!used_.count(k)) fresh.insert(k);
  }
  return static_cast<int>(fresh.size());
}

StoreRecord RunLedger::record(const RunJob& job, const std::string& key, const EvalOutcome& outcome) const {
  StoreRecord r;
  r.key = key;
  r.protocol = protocol_;
  r.seed = job.seed;
  r.theta = space_.to_physical(job.unit);
  for (const ParamDef& d : space_.params()) r.names.push_back(d.name);
  for (const std::size_t i : space_.fitted()) r.fitted.push_back(space_.params()[i].name);
  r.unit = job.unit;
  r.outcome = outcome;
  // Non-finite outputs are not written to the file; drop them here too so that the
  // in-memory record equals what a resumed run reads back.
  std::erase_if(r.outcome.outputs, [](const auto& kv) { return !std::isfinite(kv.second); });
  r.version = library_version();
  return r;
}

std::vector<EvalOutcome> RunLedger::run(const std::vector<RunJob>& jobs) {
  const int extra = cost(jobs);
  if (extra > remaining())
    throw std::logic_error("run budget exceeded: " + std::to_string(extra) + " new runs, " +
                           std::to_string(remaining()) + " left");
  std::vector<std::string> keys;
  keys.reserve(jobs.size());
  for (const RunJob& j : jobs) keys.push_back(key(j));

  // Unique keys absent from the store are run, once each, as one batch.
  std::vector<std::size_t> to_run;  // job indices
  std::map<std::string, std::size_t> scheduled;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (store_.find(keys[i]) || scheduled.count(keys[i])) continue;
    scheduled.emplace(keys[i], i);
    to_run.push_back(i);
  }
  for (const auto& k : keys)
    if (!used_.count(k) && !scheduled.count(k) && used_.insert(k).second) {
      ++replayed_;
      failed_ += !store_.find(k)->outcome.ok;
    }

  if (!to_run.empty()) {
    std::vector<EvalRequest> requests;
    requests.reserve(to_run.size());
    for (const std::size_t i : to_run) requests.push_back({space_.to_physical(jobs[i].unit), jobs[i].seed});
    std::vector<bool> stored(to_run.size(), false);
    evaluator_.on_finished([&](std::size_t b, const EvalOutcome& o) {
      store_.append(record(jobs[to_run[b]], keys[to_run[b]], o));
      stored[b] = true;
    });
    std::vector<EvalOutcome> outs;
    try {
      outs = evaluator_.run_batch(requests);
    } catch (...) {
      evaluator_.on_finished(nullptr);
      throw;
    }
    evaluator_.on_finished(nullptr);
    // An evaluator that does not report runs one by one is stored here, at batch end.
    for (std::size_t b = 0; b < to_run.size(); ++b)
      if (!stored[b]) store_.append(record(jobs[to_run[b]], keys[to_run[b]], outs.at(b)));
    for (const std::size_t i : to_run) {
      used_.insert(keys[i]);
      ++executed_;
      failed_ += !store_.find(keys[i])->outcome.ok;
    }
  }

  std::vector<EvalOutcome> out;
  out.reserve(jobs.size());
  for (const std::string& k : keys) out.push_back(store_.find(k)->outcome);
  return out;
}

}  // namespace voidspan::calib
