// Phase A statistics: the same seeds run at the box centre and at a point offset in
// every fitted coordinate give, per target, the seed-to-seed noise sigma (pooled over
// both points), the CRN correlation rho between the two points (how much of the noise
// common seeds cancel in a difference) and the change along the diagonal.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace voidspan::calib {

struct NoiseEstimate {
  std::vector<double> sigma;           ///< pooled standard deviation per target
  std::vector<double> rho;             ///< Pearson correlation of paired seeds (1 when noise-free)
  std::vector<double> diagonal_change;  ///< mean(offset) - mean(centre) per target
  int dof = 0;                         ///< degrees of freedom of sigma
  int pairs = 0;                       ///< seeds with both runs usable
};

/// centre[s], offset[s]: the target values of seed s at either point (nullopt: failed).
/// Throws std::runtime_error when a point has fewer than 2 usable runs.
NoiseEstimate estimate_noise(const std::vector<std::optional<std::vector<double>>>& centre,
                             const std::vector<std::optional<std::vector<double>>>& offset, std::size_t targets);

/// Var of a difference of two CRN means of m seeds each: 2 sigma^2 (1 - rho) / m
/// (calibration.md §4.2 rule 4); rho < 0 is treated as 0 (no worse than independent).
double crn_difference_sd(double sigma, double rho, int m);

}  // namespace voidspan::calib
