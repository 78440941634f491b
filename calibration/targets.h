// Macroscopic targets and the noise-normalised least-squares objective
// (calibration.md §4.2 rule 3):
//   J(theta) = sum_i w_i (ybar_i(theta) - y_i*)^2 / (s_i^2 + sigma_i^2 / m)
// with s_i the experimental uncertainty of target i (its tolerance), sigma_i the
// seed-to-seed noise measured in phase A and m the number of CRN seeds averaged in
// ybar. At a statistically adequate fit each term is O(1), so J ~ sum w_i.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace voidspan::calib {

/// Output names a target may refer to (triaxial_analysis.h: to_outputs). Angles in
/// rad, moduli in Pa.
inline constexpr std::array<const char*, 6> kTargetOutputs = {"phi_peak", "phi_residual", "E50",
                                                              "E_initial", "nu", "psi_peak"};

/// Moduli (E50, E_initial): k_n scales them and their seed noise is relative, so the
/// calibrator measures their noise and fits their surrogate in log.
bool is_modulus(const std::string& target_name);

struct TargetDef {
  std::string name;        ///< one of kTargetOutputs
  double value = 0.0;      ///< y* (SI: rad, Pa, -)
  double tolerance = 0.0;  ///< s: experimental uncertainty, also the |mean - y*| bound of "met"
  double weight = 1.0;     ///< w
};

class TargetSet {
 public:
  /// Validates (throws CalibInputError naming "targets.<name>.<field>").
  explicit TargetSet(std::vector<TargetDef> defs);

  const std::vector<TargetDef>& targets() const { return defs_; }
  std::size_t size() const { return defs_.size(); }
  bool uses(const std::string& output) const;
  double weight_sum() const;

  /// The target quantities of one run, in target order; nullopt when one is missing
  /// (the run could not provide it, e.g. no residual window).
  std::optional<std::vector<double>> extract(const std::map<std::string, double>& outputs) const;
  /// s_i^2 + sigma_i^2 / m per target.
  std::vector<double> variances(const std::vector<double>& noise_sigma, int m) const;
  /// J of the header comment.
  double objective(const std::vector<double>& means, const std::vector<double>& noise_sigma, int m) const;

 private:
  std::vector<TargetDef> defs_;
};

}  // namespace voidspan::calib
