// Macroscopic quantities of one drained triaxial compression test, computed from its
// recorded history: the outputs that calibration targets are compared with.
//
// Conventions (geotechnical, compression positive):
//   eps_a  axial strain, -dh/h0 summed from the start of shear (shortening > 0);
//   eps_v  volumetric strain, -dV/V0 (contraction > 0, dilation < 0);
//   sigma1 axial and sigma3 lateral (confining) effective stress [Pa], compression > 0;
//   the lateral strain follows from eps_v = eps_a + 2 eps_r (axisymmetry).
// Angles are in radians, moduli in Pa.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace voidspan::calib {

/// The recorded shear stage, one entry per output sample, eps_a strictly increasing.
/// Sample densely near the start (the initial fit needs >= 3 samples below
/// initial_fraction of the peak) and at least every ~0.1 % axial strain afterwards.
struct TriaxialHistory {
  std::vector<double> eps_a;
  std::vector<double> eps_v;
  std::vector<double> sigma1;
  std::vector<double> sigma3;
  std::vector<double> porosity;      ///< optional (empty or one per sample)
  std::vector<double> coordination;  ///< optional (empty or one per sample)
};

struct TriaxialAnalysisOptions {
  /// Half-width [strain] of the window around the peak: the peak is located on the
  /// moving average over +-h and refined by a least-squares parabola over +-h, so a
  /// single noisy sample cannot make the peak, and a smooth peak is not flattened.
  double peak_half_window = 0.005;
  /// Residual (critical-state) window [eps_lo, eps_hi]; when absent, the last 20 % of
  /// the axial strain range of the test.
  std::optional<std::pair<double, double>> residual_window;
  /// Initial linear part used for nu and E_initial: samples from the start while
  /// q <= initial_fraction * q_peak.
  double initial_fraction = 0.3;
};

/// Every quantity the analysis produces, kept for auditing. NaN marks a quantity the
/// history cannot provide (e.g. no residual window when the shear stopped early).
struct TriaxialMetrics {
  double phi_peak = 0.0;        ///< max of asin((s1-s3)/(s1+s3)) [rad]
  double eps_a_peak = 0.0;      ///< axial strain at phi_peak
  bool peak_at_end = false;     ///< the maximum is the last window: the test ended before the peak
  double q_peak = 0.0;          ///< max deviator s1 - s3 [Pa] (same robust peak)
  double eps_a_q_peak = 0.0;
  double phi_residual = 0.0;    ///< strain-weighted mean of phi over the residual window [rad]
  double phi_residual_std = 0.0;
  double residual_lo = 0.0, residual_hi = 0.0;
  double E50 = 0.0;             ///< secant modulus to half the peak deviator [Pa]
  double eps_a_50 = 0.0;
  double E_initial = 0.0;       ///< slope dq/deps_a over the initial linear part [Pa]
  double nu = 0.0;              ///< -d eps_r / d eps_a over the initial linear part
  std::size_t initial_samples = 0;
  double dilatancy_rate_peak = 0.0;  ///< d eps_v / d eps_a at the peak (negative = dilating)
  double psi_peak = 0.0;        ///< dilatancy angle at the peak [rad]
  double porosity_initial = 0.0, porosity_peak = 0.0;          ///< NaN without porosity
  double coordination_initial = 0.0, coordination_peak = 0.0;  ///< NaN without coordination
};

/// Throws CalibInputError naming the option ("analysis.initial_fraction") when invalid.
void validate_options(const TriaxialAnalysisOptions& opt);

/// Mobilised friction angle asin((s1 - s3)/(s1 + s3)).
double mobilised_friction(double sigma1, double sigma3);

/// Throws std::invalid_argument naming the field (e.g. "history.eps_a[12]") when the
/// history is inconsistent or too short to analyse.
TriaxialMetrics analyse_triaxial(const TriaxialHistory& h, const TriaxialAnalysisOptions& opt = {});

/// The finite metrics under the output names targets refer to (targets.h):
/// phi_peak, phi_residual, E50, E_initial, nu, psi_peak, plus eps_a_peak, q_peak,
/// phi_residual_std and the optional porosity/coordination values.
std::map<std::string, double> to_outputs(const TriaxialMetrics& m);

/// Rule for ending a shear early once the peak is behind: q has stayed at or below
/// (1 - drop_fraction) of its running maximum over the last sustain_strain of axial
/// strain. Only for calibrations without a residual target (the residual needs the
/// full test).
struct PeakStopRule {
  double drop_fraction = 0.05;
  double sustain_strain = 0.02;
};

/// Incremental form of PeakStopRule for the triaxial driver: feed every sample.
class PeakPassedMonitor {
 public:
  explicit PeakPassedMonitor(PeakStopRule rule = {});
  /// Returns passed() after taking the sample into account.
  bool update(double eps_a, double q);
  bool passed() const { return passed_; }
  double q_max() const { return q_max_; }
  double eps_a_at_max() const { return eps_at_max_; }

 private:
  PeakStopRule rule_;
  double q_max_;
  double eps_at_max_ = 0.0;
  bool below_ = false;         ///< q is below the threshold since below_since_
  double below_since_ = 0.0;  ///< eps_a where the current drop below the threshold began
  bool passed_ = false;
};

/// PeakStopRule applied to a whole history (true when the monitor would have stopped).
bool peak_clearly_passed(const TriaxialHistory& h, const PeakStopRule& rule = {});

}  // namespace voidspan::calib
