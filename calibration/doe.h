// Space-filling design for phase B: a Latin hypercube in the unit box (every axis cut
// into N equal strata, one point per stratum), the best of a fixed number of random
// hypercubes by the maximin distance criterion. Deterministic in its seed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace voidspan::calib {

std::vector<std::vector<double>> latin_hypercube(std::size_t points, std::size_t dims, std::uint64_t seed);

}  // namespace voidspan::calib
