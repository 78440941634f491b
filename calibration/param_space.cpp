#include "calibration/param_space.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "calibration/errors.h"

namespace voidspan::calib {
namespace {

double forward(Transform t, double x) {
  switch (t) {
    case Transform::log: return std::log(x);
    case Transform::atan: return std::atan(x);
    case Transform::linear: break;
  }
  return x;
}

double inverse(Transform t, double g) {
  switch (t) {
    case Transform::log: return std::exp(g);
    case Transform::atan: return std::tan(g);
    case Transform::linear: break;
  }
  return g;
}

const char* transform_name(Transform t) {
  switch (t) {
    case Transform::log: return "log";
    case Transform::atan: return "atan";
    case Transform::linear: break;
  }
  return "linear";
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The domain of each transform: log needs x > 0; atan is used for a friction
// coefficient, which is >= 0.
bool in_domain(Transform t, double x) {
  if (!std::isfinite(x)) return false;
  if (t == Transform::log) return x > 0.0;
  if (t == Transform::atan) return x >= 0.0;
  return true;
}

const char* domain_rule(Transform t) {
  if (t == Transform::log) return "must be finite and > 0 (log transform)";
  if (t == Transform::atan) return "must be finite and >= 0 (friction coefficient, atan transform)";
  return "must be finite";
}

}  // namespace

std::pair<double, double> k_n_bounds_from_kappa(double kappa_lo, double kappa_hi, double diameter_m,
                                                double pressure_Pa) {
  if (!(diameter_m > 0.0)) throw CalibInputError("sample.diameter_m", "must be > 0, got " + num(diameter_m));
  if (!(pressure_Pa > 0.0)) throw CalibInputError("sample.pressure_Pa", "must be > 0, got " + num(pressure_Pa));
  return {kappa_lo * diameter_m * pressure_Pa, kappa_hi * diameter_m * pressure_Pa};
}

double friction_from_angle(double angle_rad) { return std::tan(angle_rad); }

std::vector<ParamDef> default_dem_params(double diameter_m, double pressure_Pa) {
  const auto [kn_lo, kn_hi] = k_n_bounds_from_kappa(1e3, 1e5, diameter_m, pressure_Pa);
  constexpr double kDeg = std::numbers::pi / 180.0;
  return {
      {kNormalStiffness, "N/m", Transform::log, kn_lo, kn_hi, std::nullopt},
      {kStiffnessRatio, "-", Transform::log, 0.05, 1.0, std::nullopt},
      {kFriction, "-", Transform::atan, friction_from_angle(5.0 * kDeg), friction_from_angle(45.0 * kDeg),
       std::nullopt},
  };
}

ParamSpace::ParamSpace(std::vector<ParamDef> defs) : defs_(std::move(defs)) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    const ParamDef& d = defs_[i];
    const std::string f = "parameters." + (d.name.empty() ? std::to_string(i) : d.name);
    if (d.name.empty()) throw CalibInputError(f + ".name", "must not be empty");
    if (!seen.insert(d.name).second) throw CalibInputError(f, "is defined twice");
    if (d.fixed) {
      if (!in_domain(d.transform, *d.fixed)) throw CalibInputError(f + ".fixed", domain_rule(d.transform));
      continue;
    }
    if (!in_domain(d.transform, d.lower)) throw CalibInputError(f + ".bounds", std::string("lower ") + domain_rule(d.transform));
    if (!in_domain(d.transform, d.upper)) throw CalibInputError(f + ".bounds", std::string("upper ") + domain_rule(d.transform));
    if (!(d.lower < d.upper))
      throw CalibInputError(f + ".bounds", "lower " + num(d.lower) + " must be < upper " + num(d.upper));
    fitted_.push_back(i);
  }
  if (fitted_.empty()) throw CalibInputError("parameters", "at least one parameter must be fitted (not fixed)");
}

std::size_t ParamSpace::index(const std::string& name) const {
  for (std::size_t i = 0; i < defs_.size(); ++i)
    if (defs_[i].name == name) return i;
  throw CalibInputError("parameters." + name, "is not defined");
}

double ParamSpace::to_physical(std::size_t param, double unit) const {
  const ParamDef& d = defs_[param];
  if (d.fixed) return *d.fixed;
  const double glo = forward(d.transform, d.lower), ghi = forward(d.transform, d.upper);
  return inverse(d.transform, glo + unit * (ghi - glo));
}

double ParamSpace::to_unit(std::size_t param, double physical) const {
  const ParamDef& d = defs_[param];
  const double glo = forward(d.transform, d.lower), ghi = forward(d.transform, d.upper);
  return (forward(d.transform, physical) - glo) / (ghi - glo);
}

std::vector<double> ParamSpace::to_physical(const std::vector<double>& unit) const {
  std::vector<double> x(defs_.size());
  for (std::size_t i = 0; i < defs_.size(); ++i) x[i] = defs_[i].fixed ? *defs_[i].fixed : 0.0;
  for (std::size_t j = 0; j < fitted_.size(); ++j) x[fitted_[j]] = to_physical(fitted_[j], unit.at(j));
  return x;
}

std::vector<double> ParamSpace::to_unit(const std::vector<double>& physical) const {
  std::vector<double> u(fitted_.size());
  for (std::size_t j = 0; j < fitted_.size(); ++j) u[j] = to_unit(fitted_[j], physical.at(fitted_[j]));
  return u;
}

std::string ParamSpace::describe() const {
  std::string s;
  for (const ParamDef& d : defs_) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on
    // "literal" + std::string temporaries.
    s += d.name;
    s += ':';
    s += transform_name(d.transform);
    if (d.fixed) {
      s += '=';
      s += num(*d.fixed);
    } else {
      s += '[';
      s += num(d.lower);
      s += ',';
      s += num(d.upper);
      s += ']';
    }
    s += ';';
  }
  return s;
}

}  // namespace voidspan::calib
