#include "config_reader.h"

#include "json_position.h"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <fstream>
#include <sstream>

namespace voidspan::cli {

void ConfigErrors::add(std::string pointer, std::string message) {
  errors_.push_back({std::move(pointer), std::move(message)});
}

std::string ConfigErrors::format(const std::string& source) const {
  std::ostringstream out;
  out << source << ": " << errors_.size() << (errors_.size() == 1 ? " error" : " errors") << '\n';
  for (const auto& e : errors_) {
    out << "  " << (e.pointer.empty() ? std::string("(document)") : e.pointer) << ": "
        << e.message << '\n';
  }
  return out.str();
}

void ConfigErrors::throw_if_any(const std::string& source) const {
  if (!errors_.empty()) throw InputError(format(source));
}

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
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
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

std::string type_name(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "an unsupported value";
  }
}

std::string show(const Json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string unit_suffix(const std::string& unit) { return unit.empty() ? "" : " " + unit; }

std::string join_choices(const std::vector<std::string>& choices) {
  std::string s;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i) s += i + 1 == choices.size() ? " or " : ", ";
    s += '"' + choices[i] + '"';
  }
  return s;
}

}  // namespace

std::optional<std::string> did_you_mean(const std::string& key,
                                        const std::vector<std::string>& candidates) {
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

ObjectReader::ObjectReader(const Json* node, std::string pointer, ConfigErrors& errors,
                           Json& resolved)
    : node_(node), pointer_(std::move(pointer)), errors_(errors), resolved_(resolved) {
  if (!resolved_.is_object()) resolved_ = Json::object();
}

std::string ObjectReader::child_pointer(const std::string& key) const {
  return pointer_ + "/" + key;
}

const Json* ObjectReader::find(const std::string& key) const {
  if (!node_ || !node_->is_object()) return nullptr;
  auto it = node_->find(key);
  return it == node_->end() ? nullptr : &*it;
}

bool ObjectReader::present(const std::string& key) const {
  const Json* v = find(key);
  return v != nullptr;
}

bool ObjectReader::given(const std::string& key) const {
  const Json* v = find(key);
  return v != nullptr && !v->is_null();
}

void ObjectReader::mark_known(const std::string& key) { known_.push_back(key); }

void ObjectReader::wrong_type(const std::string& key, const std::string& expected,
                              const Json& got) {
  errors_.add(child_pointer(key), "must be " + expected + ", got " + type_name(got) + " " + show(got));
}

double ObjectReader::number(const std::string& key, const std::string& unit,
                            const NumberRule& rule) {
  mark_known(key);
  const Json* v = find(key);
  if (!v) {
    errors_.add(child_pointer(key), "is required (" + rule.describe() + unit_suffix(unit) + ")");
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!v->is_number()) {
    wrong_type(key, "a number" + (unit.empty() ? std::string() : " in " + unit), *v);
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double x = v->get<double>();
  if (!rule.accepts(x)) {
    errors_.add(child_pointer(key), rule.describe() + unit_suffix(unit) + ", got " + format_number(x));
  }
  resolved_[key] = x;
  return x;
}

double ObjectReader::number(const std::string& key, const std::string& unit,
                            const NumberRule& rule, double default_value) {
  if (!present(key) || find(key)->is_null()) {
    mark_known(key);
    resolved_[key] = default_value;
    return default_value;
  }
  return number(key, unit, rule);
}

std::optional<double> ObjectReader::optional_number(const std::string& key,
                                                    const std::string& unit,
                                                    const NumberRule& rule) {
  if (!present(key) || find(key)->is_null()) {
    mark_known(key);
    resolved_[key] = nullptr;
    return std::nullopt;
  }
  return number(key, unit, rule);
}

std::optional<double> ObjectReader::nullable_number(const std::string& key, const std::string& unit,
                                                    const NumberRule& rule,
                                                    const std::string& null_meaning) {
  if (!present(key)) {
    mark_known(key);
    errors_.add(child_pointer(key), "is required (" + rule.describe() + unit_suffix(unit) +
                                        ", or null for " + null_meaning + ")");
    return std::nullopt;
  }
  if (find(key)->is_null()) {
    mark_known(key);
    resolved_[key] = nullptr;
    return std::nullopt;
  }
  return number(key, unit, rule);
}

long long ObjectReader::integer(const std::string& key, const NumberRule& rule,
                                long long default_value) {
  NumberRule r = rule;
  r.integer = true;
  if (!given(key)) {
    mark_known(key);
    resolved_[key] = default_value;
    return default_value;
  }
  const double x = number(key, "", r);
  if (!r.accepts(x)) return default_value;
  resolved_[key] = static_cast<long long>(x);
  return static_cast<long long>(x);
}

bool ObjectReader::boolean(const std::string& key, bool default_value) {
  mark_known(key);
  const Json* v = find(key);
  if (!v || v->is_null()) {
    resolved_[key] = default_value;
    return default_value;
  }
  if (!v->is_boolean()) {
    wrong_type(key, "true or false", *v);
    return default_value;
  }
  resolved_[key] = v->get<bool>();
  return v->get<bool>();
}

std::string ObjectReader::string(const std::string& key) {
  mark_known(key);
  const Json* v = find(key);
  if (!v) {
    errors_.add(child_pointer(key), "is required (a string)");
    return {};
  }
  if (!v->is_string()) {
    wrong_type(key, "a string", *v);
    return {};
  }
  resolved_[key] = v->get<std::string>();
  return v->get<std::string>();
}

std::string ObjectReader::string(const std::string& key, const std::string& default_value) {
  if (!given(key)) {
    mark_known(key);
    resolved_[key] = default_value;
    return default_value;
  }
  return string(key);
}

std::string ObjectReader::choice(const std::string& key, const std::vector<std::string>& choices) {
  mark_known(key);
  const Json* v = find(key);
  if (!v) {
    errors_.add(child_pointer(key), "is required (one of " + join_choices(choices) + ")");
    return {};
  }
  if (!v->is_string()) {
    wrong_type(key, "one of " + join_choices(choices), *v);
    return {};
  }
  const std::string s = v->get<std::string>();
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::string msg = "must be one of " + join_choices(choices) + ", got \"" + s + "\"";
    if (auto hint = did_you_mean(s, choices)) msg += " (did you mean \"" + *hint + "\"?)";
    errors_.add(child_pointer(key), msg);
    return {};
  }
  resolved_[key] = s;
  return s;
}

std::string ObjectReader::choice(const std::string& key, const std::vector<std::string>& choices,
                                 const std::string& default_value) {
  if (!given(key)) {
    mark_known(key);
    resolved_[key] = default_value;
    return default_value;
  }
  return choice(key, choices);
}

std::string ObjectReader::choice_or_number(const std::string& key,
                                           const std::vector<std::string>& choices,
                                           const NumberRule& rule,
                                           const std::string& default_value,
                                           std::optional<double>& number_out) {
  number_out.reset();
  const Json* v = find(key);
  if (v && v->is_number()) {
    const double x = number(key, "", rule);
    if (rule.accepts(x)) number_out = x;
    return {};
  }
  if (v && !v->is_null() && !v->is_string()) {
    mark_known(key);
    wrong_type(key, "one of " + join_choices(choices) + " or a number (" + rule.describe() + ")", *v);
    return {};
  }
  return choice(key, choices, default_value);
}

ObjectReader ObjectReader::object(const std::string& key, bool required) {
  mark_known(key);
  const Json* v = find(key);
  Json& slot = resolved_[key];
  if (!v || v->is_null()) {  // null = absent
    if (required) errors_.add(child_pointer(key), "is required (an object)");
    return ObjectReader(nullptr, child_pointer(key), errors_, slot);
  }
  if (!v->is_object()) {
    wrong_type(key, "an object", *v);
    return ObjectReader(nullptr, child_pointer(key), errors_, slot);
  }
  return ObjectReader(v, child_pointer(key), errors_, slot);
}

const Json* ObjectReader::raw(const std::string& key) {
  mark_known(key);
  return find(key);
}

std::vector<const Json*> ObjectReader::array(const std::string& key, bool required) {
  mark_known(key);
  std::vector<const Json*> out;
  const Json* v = find(key);
  if (!v || v->is_null()) {  // null = absent
    if (required) errors_.add(child_pointer(key), "is required (an array)");
    return out;
  }
  if (!v->is_array()) {
    wrong_type(key, "an array", *v);
    return out;
  }
  for (const auto& e : *v) out.push_back(&e);
  return out;
}

void ObjectReader::finish() {
  if (!node_ || !node_->is_object()) return;
  // A key may be marked known more than once (e.g. looked at, then read): list it once.
  std::vector<std::string> known;
  for (const auto& k : known_)
    if (std::find(known.begin(), known.end(), k) == known.end()) known.push_back(k);
  for (auto it = node_->begin(); it != node_->end(); ++it) {
    const std::string& k = it.key();
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    std::string msg = "unknown key";
    if (auto hint = did_you_mean(k, known)) msg += " (did you mean \"" + *hint + "\"?)";
    else {
      msg += "; allowed here: ";
      for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : "") + known[i];
    }
    errors_.add(child_pointer(k), msg);
  }
}

Json parse_json_text(const std::string& text, const std::string& source, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw InputError(source + ": file is " + std::to_string(text.size()) + " bytes, above the " +
                     std::to_string(limits.max_bytes) + "-byte limit for a config");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(source + ": file is empty; a config is one JSON object, e.g. {\"kind\": \"design\", ...}");
  }
  bool too_deep = false;
  auto cb = [&](int depth, nlohmann::json::parse_event_t, Json&) {
    if (depth > limits.max_depth) too_deep = true;
    return !too_deep;
  };
  Json doc;
  try {
    doc = Json::parse(text, cb, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const nlohmann::json::parse_error& e) {
    if (too_deep) {
      throw InputError(source + ": nesting deeper than " + std::to_string(limits.max_depth) + " levels");
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    const JsonErrorSite where = locate_json_error(text);  // the field being read, if any
    if (!where.pointer.empty()) what += " (in " + where.pointer + ")";
    throw InputError(source + ":" + line_col(text, e.byte) + ": malformed JSON: " + what);
  } catch (const nlohmann::json::out_of_range&) {
    // A number beyond double range (1e999): name the field, the DOM parser cannot.
    const JsonErrorSite where = locate_json_error(text);
    throw InputError(source + ":" + line_col(text, where.position) + ": " +
                     (where.pointer.empty() ? std::string("(document)") : where.pointer) + ": number " +
                     where.token + " is out of range (must be a finite number)");
  }
  if (too_deep) {
    throw InputError(source + ": nesting deeper than " + std::to_string(limits.max_depth) + " levels");
  }
  if (!doc.is_object()) {
    throw InputError(source + ": a config must be a JSON object, got " + type_name(doc));
  }
  return doc;
}

Json load_json_file(const std::string& path, const JsonLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file (check the path)");
  // Read in chunks rather than seeking: pipes and process substitutions cannot seek,
  // and reading at most max_bytes + 1 keeps a huge file from being loaded whole.
  std::string text;
  char buf[1 << 16];
  while (in && text.size() <= limits.max_bytes) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > limits.max_bytes) {
    throw InputError(path + ": file is larger than the " + std::to_string(limits.max_bytes) +
                     "-byte limit for a config");
  }
  return parse_json_text(text, path, limits);
}

std::string dotted_to_pointer(const std::string& dotted) {
  std::string p = "/";
  for (char c : dotted) p += (c == '.') ? '/' : c;
  return p;
}

}  // namespace voidspan::cli
