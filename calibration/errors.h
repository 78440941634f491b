// Error types of the calibration library. The CLI maps CalibInputError to exit 2
// (invalid input); any other exception out of Calibrator::run() is a runtime failure
// (exit 1). A target that is not met is not an error: it is a status in the summary.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace voidspan::calib {

/// Invalid calibration input. field() names the offending item in the library's own
/// terms ("options.budget", "targets.phi_peak.tolerance", "parameters.k_n.bounds") so
/// that the CLI can translate it to a JSON pointer; what() is "field: message".
class CalibInputError : public std::invalid_argument {
 public:
  CalibInputError(std::string field, const std::string& message)
      : std::invalid_argument(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// A triaxial run that failed as a run (the engine diverged, the porosity was not
/// reached, the sample collapsed): the evaluation is recorded with ok = false and the
/// calibrator retries with a reserve seed. Any other exception aborts the calibration.
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace voidspan::calib
