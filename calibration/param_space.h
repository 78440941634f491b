// The calibrated micro-parameters, their bounds and the unit box the optimiser sees.
//
// Each fitted parameter x with bounds [lo, hi] and transform g maps to
//   u = (g(x) - g(lo)) / (g(hi) - g(lo))  in [0, 1],
// with g = log for k_n and k_t/k_n (they act multiplicatively) and g = atan for the
// friction coefficient (the microscopic friction angle is the natural scale, and
// atan keeps a uniform step meaningful from mu = 0.1 to 1). In these coordinates the
// targets depend almost diagonally on the parameters (calibration.md §3, §4.2 rule 1).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace voidspan::calib {

enum class Transform { linear, log, atan };

/// Canonical parameter names, used by the triaxial adapter (triaxial_runner.h).
inline constexpr const char* kNormalStiffness = "k_n";      ///< contact normal stiffness [N/m]
inline constexpr const char* kStiffnessRatio = "kt_over_kn";  ///< k_t / k_n [-]
inline constexpr const char* kFriction = "mu";              ///< contact friction coefficient [-]

struct ParamDef {
  std::string name;
  std::string unit;  ///< for reports only ("N/m", "-")
  Transform transform = Transform::linear;
  double lower = 0.0;  ///< physical bounds (for mu the coefficient, not the angle)
  double upper = 1.0;
  std::optional<double> fixed;  ///< set: not fitted, held at this value
};

/// Default definitions of calibration.md §5.1 for a sample of mean grain diameter D
/// [m] sheared at confining pressure p [Pa]: kappa = k_n / (D p) in [1e3, 1e5],
/// k_t/k_n in [0.05, 1], atan(mu) in [5, 45] deg; all fitted.
std::vector<ParamDef> default_dem_params(double diameter_m, double pressure_Pa);

/// k_n bounds [N/m] for bounds on the stiffness number kappa = k_n / (D p).
std::pair<double, double> k_n_bounds_from_kappa(double kappa_lo, double kappa_hi, double diameter_m,
                                                double pressure_Pa);

/// Friction coefficient for a microscopic friction angle [rad]: tan(angle).
double friction_from_angle(double angle_rad);

class ParamSpace {
 public:
  /// Validates (throws CalibInputError naming "parameters.<name>.<field>").
  explicit ParamSpace(std::vector<ParamDef> defs);

  const std::vector<ParamDef>& params() const { return defs_; }
  std::size_t size() const { return defs_.size(); }
  /// Indices (into params()) of the fitted parameters, in order: the unit-box axes.
  const std::vector<std::size_t>& fitted() const { return fitted_; }
  std::size_t fitted_count() const { return fitted_.size(); }
  /// Index of a parameter by name; throws CalibInputError when absent.
  std::size_t index(const std::string& name) const;

  /// Fitted unit coordinates -> every parameter's physical value (fixed ones included).
  std::vector<double> to_physical(const std::vector<double>& unit) const;
  /// Every physical value -> the fitted unit coordinates.
  std::vector<double> to_unit(const std::vector<double>& physical) const;
  double to_physical(std::size_t param, double unit) const;
  double to_unit(std::size_t param, double physical) const;

  /// Canonical text of names, transforms, bounds and fixed values (17 digits): part of
  /// the evaluation key, because the same unit point means another physical point
  /// when a bound changes.
  std::string describe() const;

 private:
  std::vector<ParamDef> defs_;
  std::vector<std::size_t> fitted_;
};

}  // namespace voidspan::calib
