#include "dem_fem/def/field_rules.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace voidspan::dem {

std::string format_number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool NumberRule::accepts(double v) const {
  if (!std::isfinite(v)) return false;
  if (integer && std::floor(v) != v) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string NumberRule::describe() const {
  // A bound at or beyond the int range is the limit of the C++ type a reader fills
  // (cli's kIntType, ...), not a rule the user needs to read.
  constexpr double kTypeLimit = 2147483647.0;
  const bool has_lo = std::isfinite(lo) && std::abs(lo) < kTypeLimit;
  const bool has_hi = std::isfinite(hi) && std::abs(hi) < kTypeLimit;
  std::string what = integer ? "a whole number" : "a finite number";
  if (has_lo && has_hi) {
    return "must be " + (integer ? what + " " : std::string()) + "in " + (lo_open ? "(" : "[") +
           format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return "must be " + what + (lo_open ? " > " : " >= ") + format_number(lo);
  if (has_hi) return "must be " + what + (hi_open ? " < " : " <= ") + format_number(hi);
  return "must be " + what;
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::optional<std::string> did_you_mean(const std::string& key, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Accept up to a third of the key length in edits (at least 2): catches typos
  // and unit-suffix slips ("height" vs "height_m") without absurd suggestions.
  const std::size_t allowed = std::max<std::size_t>(2, key.size() / 3);
  if (best && best_d <= allowed) return best;
  // A known key that contains the typed one (a missing unit suffix) is also a good hint.
  for (const auto& c : candidates)
    if (key.size() >= 3 && c.rfind(key, 0) == 0) return c;
  return std::nullopt;
}

std::string quoted_list(const std::vector<std::string>& choices, const std::string& last) {
  std::string s;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i) s += i + 1 == choices.size() ? " " + last + " " : ", ";
    s += '"' + choices[i] + '"';
  }
  return s;
}

void FieldProblems::add(std::string pointer, std::string message) {
  problems_.push_back({std::move(pointer), std::move(message)});
}

bool FieldProblems::number(const std::string& pointer, double v, const NumberRule& rule, const std::string& unit) {
  if (rule.accepts(v)) return true;
  const bool bounded = std::isfinite(rule.lo) || std::isfinite(rule.hi);
  std::string msg = rule.describe();
  if (!unit.empty()) msg += (bounded ? " " : " in ") + unit;
  msg += ", got " + format_number(v);
  // SceneDef leaves the fields the config requires at NaN instead of a plausible value.
  if (std::isnan(v)) msg += " (not set: this field has no default)";
  add(pointer, msg);
  return false;
}

bool FieldProblems::finite3(const std::string& pointer, const std::array<double, 3>& v, const std::string& unit) {
  if (std::isnan(v[0]) && std::isnan(v[1]) && std::isnan(v[2])) {  // one line for a vector nobody set
    add(pointer, "must be 3 finite numbers [x, y, z]" + std::string(unit.empty() ? "" : " in " + unit) +
                     ", got [NaN, NaN, NaN] (not set: this field has no default)");
    return false;
  }
  bool ok = true;
  for (std::size_t a = 0; a < 3; ++a) ok = number(pointer + "/" + std::to_string(a), v[a], NumberRule::any(), unit) && ok;
  return ok;
}

bool FieldProblems::box(const std::string& min_pointer, const std::string& max_pointer,
                        const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::string& unit) {
  bool ok = finite3(min_pointer, lo, unit);
  ok = finite3(max_pointer, hi, unit) && ok;
  if (!ok) return false;
  for (std::size_t a = 0; a < 3; ++a) {
    if (hi[a] > lo[a]) continue;
    // Appended, not "/" + to_string(a): GCC 12 warns falsely (-Wrestrict) on that form.
    std::string axis(1, '/');
    axis += std::to_string(a);
    add(max_pointer + axis, "must be > " + format_number(lo[a]) + " " + unit + ", the value of " + min_pointer + axis +
                                " (a box needs min < max on every axis), got " + format_number(hi[a]) + " " + unit +
                                "; swap or correct the two corners");
    ok = false;
  }
  return ok;
}

bool FieldProblems::name_in(const std::string& pointer, const std::string& name, const std::vector<std::string>& names,
                            const std::string& what, const std::string& where) {
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  std::string msg = "unknown " + what + " \"" + name + "\"";
  if (auto hint = did_you_mean(name, names)) msg += " (did you mean \"" + *hint + "\"?)";
  else if (names.empty()) msg += "; " + where + " defines none";
  else msg += "; name one of " + where + ": " + quoted_list(names);
  add(pointer, msg);
  return false;
}

bool FieldProblems::unique_name(const std::string& pointer, const std::string& name, const std::string& what,
                                std::unordered_map<std::string, std::string>& seen) {
  const auto [it, added] = seen.emplace(name, pointer);
  if (added) return true;
  add(pointer, "duplicate " + what + " name \"" + name + "\" (also at " + it->second + "); give each " + what +
                   " its own name");
  return false;
}

}  // namespace voidspan::dem
