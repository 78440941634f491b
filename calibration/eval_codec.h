// JSON text of requests, outcomes and store records: the store's lines and the MPI
// messages share it. This is the only JSON code below cli/: the store format is part
// of the library's resume contract (the library writes, reads and tests it), and
// keeping the codec here lets the MPI evaluator reuse the exact same encoding. Only
// std::string crosses this header, so no JSON type reaches any other file.
// Doubles are written in shortest round-trip form, so a replayed outcome is bitwise
// the original; non-finite outputs are never written (to_outputs drops them).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "calibration/eval_store.h"
#include "calibration/evaluator.h"

namespace voidspan::calib {

/// A request or an outcome on the wire, tagged with its batch index. `abort` carries
/// the message of an exception other than RunFailure (the calibration must stop).
struct WireOutcome {
  std::size_t index = 0;
  EvalOutcome outcome;
  std::string abort;
};

std::string encode_request(std::size_t index, const EvalRequest& request);
std::pair<std::size_t, EvalRequest> decode_request(const std::string& text);  ///< throws std::runtime_error
std::string encode_outcome(const WireOutcome& outcome);
WireOutcome decode_outcome(const std::string& text);  ///< throws std::runtime_error

/// One line, without the newline.
std::string encode_record(const StoreRecord& record);
/// nullopt (and *why) when the line is not a complete, valid record.
std::optional<StoreRecord> decode_record(const std::string& line, std::string* why);

}  // namespace voidspan::calib
