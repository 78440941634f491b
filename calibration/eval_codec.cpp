#include "calibration/eval_codec.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace voidspan::calib {
namespace {

using Json = nlohmann::ordered_json;

Json outcome_json(const EvalOutcome& o) {
  Json outputs = Json::object();
  for (const auto& [name, v] : o.outputs)
    if (std::isfinite(v)) outputs[name] = v;
  return Json{{"outputs", outputs}, {"ok", o.ok}, {"error", o.error}, {"wall_s", o.wall_s}};
}

EvalOutcome outcome_from(const Json& j) {
  EvalOutcome o;
  for (const auto& [name, v] : j.at("outputs").items()) o.outputs[name] = v.get<double>();
  o.ok = j.at("ok").get<bool>();
  o.error = j.at("error").get<std::string>();
  o.wall_s = j.at("wall_s").get<double>();
  return o;
}

Json named_values(const std::vector<std::string>& names, const std::vector<double>& values) {
  Json j = Json::object();
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) j[names[i]] = values[i];
  return j;
}

void read_named(const Json& j, std::vector<std::string>& names, std::vector<double>& values) {
  for (const auto& [name, v] : j.items()) {
    names.push_back(name);
    values.push_back(v.get<double>());
  }
}

template <class F>
auto parse_or_throw(const std::string& text, const char* what, F&& f) {
  try {
    return f(Json::parse(text));
  } catch (const Json::exception& e) {
    throw std::runtime_error(std::string("malformed ") + what + " message: " + e.what());
  }
}

}  // namespace

std::string encode_request(std::size_t index, const EvalRequest& r) {
  return Json{{"index", index}, {"theta", r.theta_physical}, {"seed", r.seed}}.dump();
}

std::pair<std::size_t, EvalRequest> decode_request(const std::string& text) {
  return parse_or_throw(text, "request", [](const Json& j) {
    EvalRequest r;
    r.theta_physical = j.at("theta").get<std::vector<double>>();
    r.seed = j.at("seed").get<std::uint64_t>();
    return std::pair{j.at("index").get<std::size_t>(), r};
  });
}

std::string encode_outcome(const WireOutcome& w) {
  Json j = outcome_json(w.outcome);
  j["index"] = w.index;
  j["abort"] = w.abort;
  return j.dump();
}

WireOutcome decode_outcome(const std::string& text) {
  return parse_or_throw(text, "outcome", [](const Json& j) {
    return WireOutcome{j.at("index").get<std::size_t>(), outcome_from(j), j.at("abort").get<std::string>()};
  });
}

std::string encode_record(const StoreRecord& r) {
  Json j{{"key", r.key}, {"protocol", r.protocol}, {"seed", r.seed}, {"theta", named_values(r.names, r.theta)},
         {"unit", named_values(r.fitted, r.unit)}};
  const Json outcome = outcome_json(r.outcome);  // named: a range-for over a temporary's items() dangles
  for (const auto& [k, v] : outcome.items()) j[k] = v;
  j["version"] = r.version;
  return j.dump();
}

std::optional<StoreRecord> decode_record(const std::string& line, std::string* why) {
  try {
    const Json j = Json::parse(line);
    StoreRecord r;
    r.key = j.at("key").get<std::string>();
    r.protocol = j.at("protocol").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    read_named(j.at("theta"), r.names, r.theta);
    read_named(j.at("unit"), r.fitted, r.unit);
    r.outcome = outcome_from(j);
    r.version = j.at("version").get<std::string>();
    return r;
  } catch (const Json::exception& e) {
    if (why) *why = e.what();
    return std::nullopt;
  }
}

}  // namespace voidspan::calib
