// A synthetic, noisy stand-in for the DEM triaxial test, shaped after
// calibration.md §3: phi_peak and phi_residual rise with mu and saturate, E50 follows
// the Voigt form E/p ~ kappa (2 + 3 alpha)/(4 + alpha) scaled down for non-affine
// relaxation, nu = (1 - alpha)/(4 + alpha) + 0.05. Each output gets seed noise made of a
// part common to every theta (what CRN cancels, correlation rho) and a part that
// changes erratically with theta (what it cannot, like a chaotic DEM trajectory).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "calibration/evaluator.h"
#include "calibration/param_space.h"
#include "calibration/seed_plan.h"
#include "calibration/targets.h"

namespace voidspan::calib::test {

inline double deg(double d) { return d * std::numbers::pi / 180.0; }

struct SyntheticTriaxial {
  double diameter_m = 0.01;
  double pressure_Pa = 10e3;
  // Seed noise of a sample sized as calibration.md §5.4 asks (sigma(phi_peak) <=
  // 0.3-0.4 deg), below the target uncertainties of targets_at().
  double sd_phi_peak = deg(0.3);
  double sd_phi_residual = deg(0.4);
  double sd_E50_rel = 0.02;
  double sd_nu = 0.005;
  double rho = 0.9;  ///< share of the noise variance common to all theta for one seed

  // theta in default_dem_params order: k_n, kt_over_kn, mu.
  double phi_peak(double mu) const { return deg(20.0) + deg(26.0) * (1.0 - std::exp(-mu / 0.35)); }
  double phi_residual(double mu) const { return deg(18.0) + deg(14.0) * (1.0 - std::exp(-mu / 0.25)); }
  double E50(double k_n, double alpha) const {
    const double kappa = k_n / (diameter_m * pressure_Pa);
    return pressure_Pa * 0.3 * kappa * (2.0 + 3.0 * alpha) / (4.0 + alpha);
  }
  double nu(double alpha) const { return 0.05 + (1.0 - alpha) / (4.0 + alpha); }

  std::map<std::string, double> clean(const std::vector<double>& theta) const {
    return {{"phi_peak", phi_peak(theta[2])},
            {"phi_residual", phi_residual(theta[2])},
            {"E50", E50(theta[0], theta[1])},
            {"nu", nu(theta[1])}};
  }

  /// Standard normal from a hash (Box-Muller on two splitmix64 uniforms).
  static double normal(std::uint64_t key) {
    std::uint64_t s = key;
    const double u1 = 1.0 - uniform01(s), u2 = uniform01(s);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

  double noise(std::uint64_t seed, std::uint64_t output, const std::vector<double>& theta) const {
    std::uint64_t h = seed * 0x9e3779b97f4a7c15ULL + output;
    const double common = normal(h);
    for (const double x : theta) h = (h ^ std::bit_cast<std::uint64_t>(x)) * 0x100000001b3ULL;
    return std::sqrt(rho) * common + std::sqrt(1.0 - rho) * normal(h);
  }

  EvalOutcome operator()(const EvalRequest& r) const {
    const auto& th = r.theta_physical;
    EvalOutcome o;
    o.ok = true;
    o.outputs = clean(th);
    o.outputs["phi_peak"] += sd_phi_peak * noise(r.seed, 1, th);
    o.outputs["phi_residual"] += sd_phi_residual * noise(r.seed, 2, th);
    o.outputs["E50"] *= 1.0 + sd_E50_rel * noise(r.seed, 3, th);
    o.outputs["nu"] += sd_nu * noise(r.seed, 4, th);
    return o;
  }

  ParamSpace space() const { return ParamSpace(default_dem_params(diameter_m, pressure_Pa)); }

  /// Targets at theta with the usual experimental uncertainties: 0.5 deg on the
  /// angles, 3 % on E50, 0.01 on nu.
  std::vector<TargetDef> targets_at(const std::vector<double>& theta) const {
    const auto y = clean(theta);
    return {{"phi_peak", y.at("phi_peak"), deg(0.5), 1.0},
            {"phi_residual", y.at("phi_residual"), deg(0.5), 1.0},
            {"E50", y.at("E50"), 0.03 * y.at("E50"), 1.0},
            {"nu", y.at("nu"), 0.01, 1.0}};
  }

  /// kappa = 8000, alpha = 0.3, mu = 0.5: inside the default box, off its centre.
  std::vector<double> true_theta() const { return {8000.0 * diameter_m * pressure_Pa, 0.3, 0.5}; }
};

}  // namespace voidspan::calib::test
