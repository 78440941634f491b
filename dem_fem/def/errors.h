// Error types of the engine. The CLI maps SceneError to exit 2 (invalid input) and
// SimulationFailure to exit 1 (runtime failure).
#pragma once

#include <stdexcept>
#include <string>

namespace voidspan::dem {

/// Invalid scene: the message names the field (JSON-pointer style, e.g.
/// "/time_step/dt_s") and how to fix it.
class SceneError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The run went wrong (NaN/Inf state, particle left the domain under policy
/// "error"): the message names the step and the particle ids.
class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A NaN/Inf force or torque: the failing step had already advanced the contact springs
/// in place, so run() rewinds to the state before that step (see run.cpp).
class NonFiniteFailure : public SimulationFailure {
 public:
  using SimulationFailure::SimulationFailure;
};

}  // namespace voidspan::dem
