// Deterministic seeds of one calibration, all derived from its master seed:
//   crn      common random numbers: phase A uses the first noise_seeds, the polish the
//            first crn_seeds (so the phase-A centre runs are reused), the DOE crn[0];
//   reserve  reserve[j] replaces crn[j] once when a run with crn[j] fails;
//   fresh    verification seeds, never used by the fit.
// Seeds are < 2^32 so that any packing generator can take them, and distinct.
// The generator is splitmix64 written out here (not std:: distributions, whose output
// is implementation-defined): the same master seed gives the same calibration on any
// platform.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace voidspan::calib {

/// splitmix64 step (Steele, Lea & Flood 2014): advances state, returns 64 mixed bits.
std::uint64_t splitmix64(std::uint64_t& state);

/// Uniform double in [0, 1) from 53 random bits.
double uniform01(std::uint64_t& state);

struct SeedPlan {
  std::vector<std::uint64_t> crn;
  std::vector<std::uint64_t> reserve;
  std::vector<std::uint64_t> fresh;
};

SeedPlan make_seed_plan(std::uint64_t master, std::size_t crn_count, std::size_t reserve_count,
                        std::size_t fresh_count);

}  // namespace voidspan::calib
