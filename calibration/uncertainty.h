// Local (Laplace / Gauss-Newton) uncertainty of the fitted parameters
// (calibration.md §4.3): with J_ij = d y_i / d u_j at theta* (unit coordinates) and
// W = diag(1 / (s_i^2 + sigma_i^2 / m)),
//   Cov(u) = (J^T W J)^-1,
// so the CI carries the experimental uncertainty of the targets, the seed noise and
// the CRN bias sigma/sqrt(m) of a fit made on one seed set.
#pragma once

#include <vector>

namespace voidspan::calib {

/// 95 % two-sided normal quantile.
inline constexpr double kZ95 = 1.959963984540054;

struct LaplaceResult {
  std::vector<double> unit_sd;                   ///< per fitted parameter; +inf when not determined
  /// The others held at theta*: 1 / sqrt((J^T W J)_jj). Finite for a parameter the targets
  /// see even when they cannot fix it jointly with the others (fewer targets than parameters).
  std::vector<double> unit_sd_conditional;
  std::vector<std::vector<double>> correlation;  ///< NaN rows/columns for undetermined parameters
  double condition = 0.0;                        ///< cond(W^1/2 J), +inf when rank-deficient
};

/// jacobian[i][j] (targets x parameters; a NaN entry marks a column that could not be
/// measured), variances[i] = s_i^2 + sigma_i^2 / m.
LaplaceResult laplace_covariance(const std::vector<std::vector<double>>& jacobian,
                                 const std::vector<double>& variances);

}  // namespace voidspan::calib
