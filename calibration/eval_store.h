// Append-only store of finished triaxial runs (JSON lines, one record per run), the
// basis of --resume: the calibrator looks every run up by key before running it, and
// NLopt and the DOE are deterministic, so a restarted calibration replays the stored
// runs instantly and continues exactly where the interrupted one stopped.
//
// Durability: each record is written with one write() and fsync'ed before append()
// returns, so a kill loses at most the run in progress. A last line cut by a kill is
// ignored with a warning (and cut off the file) when the store is opened again; a bad
// line elsewhere is damage, reported as an error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "calibration/evaluator.h"

namespace voidspan::calib {

class ParamSpace;

inline constexpr const char* kStoreFileName = "evaluations.jsonl";

/// One finished run.
struct StoreRecord {
  std::string key;       ///< evaluation_key(): protocol hash / seed / rounded unit theta
  std::string protocol;  ///< protocol hash alone (to tell records of another setup apart)
  std::uint64_t seed = 0;
  std::vector<std::string> names;    ///< every parameter
  std::vector<double> theta;         ///< physical values, per names
  std::vector<std::string> fitted;   ///< fitted parameters
  std::vector<double> unit;          ///< unit-box coordinates, per fitted
  EvalOutcome outcome;
  std::string version;               ///< voidspan version that ran it
};

/// The voidspan version compiled into the library.
const char* library_version();

/// Hash (FNV-1a 64, hex) of everything that fixes what a run computes besides theta
/// and the seed: the caller's protocol text (triaxial setup: sample, confinement,
/// porosity, loading, analysis options), the parameter space (bounds change what a
/// unit point means) and the voidspan version (another build may compute otherwise).
std::string protocol_hash(const std::string& protocol, const ParamSpace& space);

/// protocol_hash/seed/u_1,...,u_n with u_j rounded to 1e-9 (as integers), so that the
/// replayed optimiser, which recomputes the same u, finds the same key.
std::string evaluation_key(const std::string& protocol_hash, const std::vector<double>& unit, std::uint64_t seed);

enum class StoreMode {
  resume,     ///< load the existing file (if any) and append to it
  overwrite,  ///< start an empty file
};

class EvalStore {
 public:
  /// In-memory store (no file): for tests and runs that need no resume.
  EvalStore();
  /// Opens (creating it and its missing parent directories if needed) the file at
  /// path. Throws std::runtime_error on I/O failure or a damaged line before the last.
  EvalStore(const std::string& path, StoreMode mode);
  ~EvalStore();
  EvalStore(const EvalStore&) = delete;
  EvalStore& operator=(const EvalStore&) = delete;

  /// nullptr when absent. The first record of a key wins (a key is stored once by the
  /// calibrator; a duplicate can only come from concatenated files).
  const StoreRecord* find(const std::string& key) const;
  /// Durable when it returns (file stores). Thread-safe.
  void append(const StoreRecord& record);
  std::size_t size() const;
  /// Records whose protocol differs from the given one (they are never reused).
  std::size_t count_other_protocol(const std::string& protocol) const;
  /// Warnings from opening (truncated last line ignored).
  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::string& path() const { return path_; }

 private:
  void load(const std::string& text);
  void insert(StoreRecord record);

  std::string path_;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<StoreRecord>> records_;  // stable addresses for find()
  std::map<std::string, const StoreRecord*> by_key_;
  std::vector<std::string> warnings_;
};

}  // namespace voidspan::calib
