#include "calibration/targets.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "calibration/errors.h"

namespace voidspan::calib {

TargetSet::TargetSet(std::vector<TargetDef> defs) : defs_(std::move(defs)) {
  if (defs_.empty()) throw CalibInputError("targets", "at least one target is needed");
  std::set<std::string> seen;
  for (const TargetDef& t : defs_) {
    const std::string f = "targets." + t.name;
    const bool known = std::any_of(kTargetOutputs.begin(), kTargetOutputs.end(),
                                   [&](const char* k) { return t.name == k; });
    if (!known) {
      std::string list;
      for (const char* k : kTargetOutputs) list += std::string(list.empty() ? "" : ", ") + k;
      throw CalibInputError(f, "is not a known target (one of " + list + ")");
    }
    if (!seen.insert(t.name).second) throw CalibInputError(f, "is given twice");
    if (!std::isfinite(t.value)) throw CalibInputError(f + ".value", "must be finite");
    if (!(t.tolerance > 0.0) || !std::isfinite(t.tolerance))
      throw CalibInputError(f + ".tolerance", "must be > 0 (it is the experimental uncertainty s)");
    if (!(t.weight > 0.0) || !std::isfinite(t.weight)) throw CalibInputError(f + ".weight", "must be > 0");
  }
}

bool is_modulus(const std::string& target_name) { return target_name == "E50" || target_name == "E_initial"; }

bool TargetSet::uses(const std::string& output) const {
  return std::any_of(defs_.begin(), defs_.end(), [&](const TargetDef& t) { return t.name == output; });
}

double TargetSet::weight_sum() const {
  double s = 0.0;
  for (const TargetDef& t : defs_) s += t.weight;
  return s;
}

std::optional<std::vector<double>> TargetSet::extract(const std::map<std::string, double>& outputs) const {
  std::vector<double> y;
  y.reserve(defs_.size());
  for (const TargetDef& t : defs_) {
    const auto it = outputs.find(t.name);
    if (it == outputs.end() || !std::isfinite(it->second)) return std::nullopt;
    y.push_back(it->second);
  }
  return y;
}

std::vector<double> TargetSet::variances(const std::vector<double>& noise_sigma, int m) const {
  std::vector<double> v(defs_.size());
  for (std::size_t i = 0; i < defs_.size(); ++i)
    v[i] = defs_[i].tolerance * defs_[i].tolerance + noise_sigma.at(i) * noise_sigma.at(i) / m;
  return v;
}

double TargetSet::objective(const std::vector<double>& means, const std::vector<double>& noise_sigma, int m) const {
  const std::vector<double> v = variances(noise_sigma, m);
  double j = 0.0;
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    const double r = means.at(i) - defs_[i].value;
    j += defs_[i].weight * r * r / v[i];
  }
  return j;
}

}  // namespace voidspan::calib
