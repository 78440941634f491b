#include "config_reader.h"

#include "json_position.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace voidspan::cli {

std::string ConfigErrors::format(const std::string& source) const {
  std::ostringstream out;
  out << source << ": " << size() << (size() == 1 ? " error" : " errors") << '\n';
  for (const auto& e : all()) {
    out << "  " << (e.pointer.empty() ? std::string("(document)") : e.pointer) << ": " << e.message << '\n';
  }
  return out.str();
}

void ConfigErrors::throw_if_any(const std::string& source) const {
  if (!empty()) throw InputError(format(source));
}

namespace {

/// `a` is `b` or an object/array above it ("/walls/0" above "/walls/0/max_m/1").
bool at_or_above(const std::string& a, const std::string& b) {
  return b.compare(0, a.size(), a) == 0 && (b.size() == a.size() || b[a.size()] == '/');
}

}  // namespace

bool ConfigErrors::covers(const std::string& pointer) const {
  auto related = [&](const std::string& p) { return at_or_above(p, pointer) || at_or_above(pointer, p); };
  return std::any_of(all().begin(), all().end(), [&](const ConfigError& e) { return related(e.pointer); }) ||
         std::any_of(unread_.begin(), unread_.end(), related);
}

void ConfigErrors::add_problems(const std::vector<dem::FieldProblem>& problems) {
  // covers() for each problem, with the marks in a sorted set: a scene of 1e5 walls has
  // 1e5 problems and as many errors, and the pairwise test took minutes.
  std::set<std::string> marks(unread_.begin(), unread_.end());
  for (const auto& e : all()) marks.insert(e.pointer);
  auto covered = [&](const std::string& pointer) {
    // At or above: every prefix of the pointer that ends at a '/' (the root "" too).
    for (std::size_t end = 0; end != std::string::npos; end = pointer.find('/', end + 1))
      if (marks.count(pointer.substr(0, end))) return true;
    if (marks.count(pointer)) return true;
    // Below: a mark that starts with pointer + "/".
    const std::string below = pointer + "/";
    const auto it = marks.lower_bound(below);
    return it != marks.end() && it->compare(0, below.size(), below) == 0;
  };
  std::vector<dem::FieldProblem> fresh;
  for (const auto& p : problems)
    if (!covered(p.pointer)) fresh.push_back(p);
  for (auto& p : fresh) add(std::move(p.pointer), std::move(p.message));
}

namespace {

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

std::string in_unit(const std::string& unit) { return unit.empty() ? "" : " in " + unit; }

/// What a missing key should have been: "must be a finite number > 0 kN/m", or for a
/// value any number will do (its range is a validator's), "a number in m".
std::string requirement(const NumberRule& rule, const std::string& unit) {
  const std::string d = rule.describe();
  if (d != NumberRule{-NumberRule::kInf, NumberRule::kInf, false, false, rule.integer}.describe())
    return d + (unit.empty() ? "" : " " + unit);
  return (rule.integer ? "a whole number" : "a number") + in_unit(unit);
}

}  // namespace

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
  if (!v || v->is_null()) {  // null = absent, for a required key too
    errors_.add(child_pointer(key), "is required (" + requirement(rule, unit) + ")");
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!v->is_number()) {
    wrong_type(key, "a number" + in_unit(unit), *v);
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double x = v->get<double>();
  errors_.number(child_pointer(key), x, rule, unit);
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
    errors_.add(child_pointer(key), "is required (" + requirement(rule, unit) + ", or null for " + null_meaning + ")");
    return std::nullopt;
  }
  if (find(key)->is_null()) {
    mark_known(key);
    resolved_[key] = nullptr;
    return std::nullopt;
  }
  return number(key, unit, rule);
}

long long ObjectReader::integer(const std::string& key, const NumberRule& rule) {
  return whole_number(key, rule, kInt64Type, "9007199254740992 = 2^53 (beyond, a JSON number no longer holds every whole number)");
}

int ObjectReader::integer32(const std::string& key, const NumberRule& rule, int default_value) {
  if (!given(key)) {
    mark_known(key);
    resolved_[key] = default_value;
    return default_value;
  }
  const std::size_t before = errors_.size();
  const long long n = whole_number(key, rule, kIntType, "2147483647 (the field is a C++ int)");
  return errors_.size() == before ? static_cast<int>(n) : default_value;
}

long long ObjectReader::whole_number(const std::string& key, const NumberRule& rule, const NumberRule& type,
                                     const std::string& type_limit) {
  NumberRule r = rule;
  r.integer = true;
  const double x = number(key, "", r);
  if (!r.accepts(x)) return 0;  // reported; a whole number outside `rule` may not fit the C++ type
  // A value the rule accepts but the type cannot hold is refused, never converted
  // (1e300 steps converted to int64 is undefined behaviour; the fuzzer found 3e31).
  if (!type.accepts(x)) {
    errors_.add(child_pointer(key), rule.describe() + " and at most " + type_limit + " in magnitude, got " + format_number(x));
    return 0;
  }
  resolved_[key] = static_cast<long long>(x);
  return static_cast<long long>(x);
}

long long ObjectReader::integer(const std::string& key, const NumberRule& rule, long long default_value) {
  if (!given(key)) {
    mark_known(key);
    resolved_[key] = default_value;
    return default_value;
  }
  const std::size_t before = errors_.size();
  const long long n = integer(key, rule);
  return errors_.size() == before ? n : default_value;
}

std::optional<long long> ObjectReader::optional_integer(const std::string& key, const NumberRule& rule) {
  if (!given(key)) {
    mark_known(key);
    resolved_[key] = nullptr;
    return std::nullopt;
  }
  const std::size_t before = errors_.size();
  const long long n = integer(key, rule);
  return errors_.size() == before ? std::optional<long long>(n) : std::nullopt;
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
    errors_.add(child_pointer(key), "is required (one of " + dem::quoted_list(choices) + ")");
    return {};
  }
  if (!v->is_string()) {
    wrong_type(key, "one of " + dem::quoted_list(choices), *v);
    return {};
  }
  const std::string s = v->get<std::string>();
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::string msg = "must be one of " + dem::quoted_list(choices) + ", got \"" + s + "\"";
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
    wrong_type(key, "one of " + dem::quoted_list(choices) + " or a number (" + rule.describe() + ")", *v);
    return {};
  }
  return choice(key, choices, default_value);
}

std::optional<Vec3> ObjectReader::vec3(const std::string& key, const std::string& unit, const NumberRule& rule,
                                       std::optional<Vec3> fallback) {
  const Json* v = raw(key);
  const std::string ptr = child_pointer(key);
  const std::string what = std::string(rule.integer ? "an array of 3 whole numbers" : "an array of 3 numbers") + in_unit(unit);
  if (!v || v->is_null()) {
    if (!fallback) {
      errors_.add(ptr, "is required (" + what + ")");
      return std::nullopt;
    }
    resolved_[key] = *fallback;
    return fallback;
  }
  if (!v->is_array() || v->size() != 3) {
    errors_.add(ptr, "must be " + what + ", got " + show(*v));
    return std::nullopt;
  }
  Vec3 out{};
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const Json& e = (*v)[i];
    const std::string eptr = ptr + "/" + std::to_string(i);
    if (!e.is_number()) {
      errors_.add(eptr, std::string(rule.integer ? "must be a whole number" : "must be a number") + in_unit(unit) +
                            ", got " + type_name(e) + " " + show(e));
      ok = false;
      continue;
    }
    out[i] = e.get<double>();
    ok = errors_.number(eptr, out[i], rule, unit) && ok;
  }
  if (!ok) return std::nullopt;
  resolved_[key] = out;
  return out;
}

std::optional<ObjectReader::Box> ObjectReader::box(const std::string& min_key, const std::string& max_key,
                                                   const std::string& unit, bool required) {
  if (required) {
    auto lo = vec3(min_key, unit, std::nullopt);
    auto hi = vec3(max_key, unit, std::nullopt);
    if (!lo || !hi) return std::nullopt;
    return Box{*lo, *hi};
  }
  // null = absent (an automatic box), as a resolved config writes it.
  const bool has_min = given(min_key), has_max = given(max_key);
  mark_known(min_key);
  mark_known(max_key);
  resolved_[min_key] = nullptr;
  resolved_[max_key] = nullptr;
  if (has_min != has_max) {
    errors_.add(pointer_, "give both \"" + min_key + "\" and \"" + max_key + "\" or neither");
    return std::nullopt;
  }
  if (!has_min) return std::nullopt;
  return box(min_key, max_key, unit, true);
}

void ObjectReader::for_each_object(const std::string& key, bool required,
                                   const std::function<void(ObjectReader&, std::size_t)>& read) {
  const auto items = array(key, required);
  Json& slot = resolved_[key];
  slot = Json::array();
  for (std::size_t i = 0; i < items.size(); ++i) {
    slot.push_back(Json::object());
    const std::string eptr = child_pointer(key) + "/" + std::to_string(i);
    if (items[i]->is_object()) {
      ObjectReader r(items[i], eptr, errors_, slot.back());
      read(r, i);
      r.finish();
      continue;
    }
    errors_.add(eptr, "must be an object, got " + type_name(*items[i]) + " " + show(*items[i]));
    errors_.mark_unread(eptr);
    ConfigErrors dropped;  // every key of the placeholder would be "required"
    Json scratch = Json::object();
    ObjectReader r(nullptr, eptr, dropped, scratch);
    read(r, i);
  }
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

std::string config_dir(const std::string& source) {
  const std::filesystem::path dir = std::filesystem::path(source).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

std::string resolve_path(ConfigErrors& errors, const std::string& pointer, const std::string& base_dir,
                         const std::string& path, bool must_exist) {
  namespace fs = std::filesystem;
  if (path.empty()) return path;
  fs::path p(path);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  p = fs::absolute(p).lexically_normal();
  std::error_code ec;
  if (must_exist && !fs::is_regular_file(p, ec)) {
    errors.add(pointer, "file not found: \"" + path + "\" (resolved against the directory of the config to " +
                            p.string() + ")");
  }
  return p.string();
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
