// Phase C surrogate: one full quadratic response surface per target, fitted by least
// squares to every single run so far (phase A replicates included), in unit-box
// coordinates. Chosen over a Gaussian process because the targets are smooth and
// nearly separable in these coordinates (calibration.md §3), the surrogate is only
// used to pick the polish start point, and a quadratic needs no hyper-parameters.
// The calibrator fits the moduli in log (they are exponential in the log-kappa axis).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace voidspan::calib {

class QuadraticSurface {
 public:
  /// Number of coefficients of a full quadratic in `dims` variables: (n+1)(n+2)/2.
  static std::size_t terms(std::size_t dims);
  /// nullopt when the points do not determine every coefficient.
  static std::optional<QuadraticSurface> fit(const std::vector<std::vector<double>>& u, const std::vector<double>& y);

  double operator()(const std::vector<double>& u) const;
  /// Coefficient of determination on the fitted data (1 when y is constant and fitted exactly).
  double r_squared() const { return r2_; }
  /// Root-mean-square residual on the fitted data.
  double rms_residual() const { return rms_; }

 private:
  static void basis(const std::vector<double>& u, std::vector<double>& row);
  std::vector<double> coef_;
  double r2_ = 0.0;
  double rms_ = 0.0;
};

}  // namespace voidspan::calib
