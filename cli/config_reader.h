// Strict JSON config reading shared by every subcommand.
//
// Why hand-written instead of nlohmann's *_WITH_DEFAULT macros: those silently accept
// typos. Here every field is read once through an ObjectReader, which
//   - records each error with its JSON pointer, the bad value, the unit and the rule,
//   - keeps going so all errors are reported together,
//   - fills `resolved` with the value actually used (defaults included),
//   - reports unknown keys with a "did you mean" suggestion when finish() is called.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace voidspan::cli {

using Json = nlohmann::ordered_json;

struct ConfigError {
  std::string pointer;  ///< JSON pointer of the offending field ("" = whole document)
  std::string message;  ///< what is wrong and how to fix it
};

/// Collected input errors. Thrown as InputError once reading is complete.
class ConfigErrors {
 public:
  void add(std::string pointer, std::string message);
  bool empty() const { return errors_.empty(); }
  std::size_t size() const { return errors_.size(); }
  const std::vector<ConfigError>& all() const { return errors_; }
  /// One line per error: "/fill/friction_angle_deg: must be in (0, 90), got 95".
  std::string format(const std::string& source) const;
  /// Throws InputError when any error was recorded.
  void throw_if_any(const std::string& source) const;

 private:
  std::vector<ConfigError> errors_;
};

/// Invalid user input: the CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Numeric validity rule: an interval with open/closed ends (infinite ends allowed).
struct NumberRule {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool integer = false;

  static NumberRule any() { return {}; }
  static NumberRule positive() { return {0.0, kInf, true, false}; }
  static NumberRule non_negative() { return {0.0, kInf, false, false}; }
  static NumberRule open(double a, double b) { return {a, b, true, true}; }
  static NumberRule closed(double a, double b) { return {a, b, false, false}; }
  static NumberRule left_open(double a, double b) { return {a, b, true, false}; }
  static NumberRule right_open(double a, double b) { return {a, b, false, true}; }
  /// Whole numbers in [min_value, max_value]. The default maximum is 2^53: up to there a
  /// JSON number (a double) holds every whole number exactly, and it always converts to
  /// a 64-bit integer (1e300 would not: the conversion is undefined behaviour).
  static NumberRule count(double min_value = 0.0, double max_value = kMaxExactInteger) {
    return {min_value, max_value, false, false, true};
  }

  bool accepts(double v) const;
  std::string describe() const;  ///< e.g. "must be in (0, 90)" or "must be > 0"

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kMaxExactInteger = 9007199254740992.0;  // 2^53
};

/// Formats a number the way a user wrote it (shortest round-trip form).
std::string format_number(double v);

/// Closest candidate by edit distance, if close enough to be a plausible typo.
std::optional<std::string> did_you_mean(const std::string& key,
                                        const std::vector<std::string>& candidates);

/// Reads one JSON object. Every accessor records the key as known; finish() then
/// reports the keys nobody asked for.
class ObjectReader {
 public:
  /// `node` may be null/absent: then every required field is reported missing
  /// and every optional one takes its default.
  ObjectReader(const Json* node, std::string pointer, ConfigErrors& errors, Json& resolved);

  bool present(const std::string& key) const;
  /// Present with a non-null value: for an optional key, null means absent.
  bool given(const std::string& key) const;
  const std::string& pointer() const { return pointer_; }
  std::string child_pointer(const std::string& key) const;

  /// Required number. `unit` is shown in messages ("m", "kPa", "deg", "" for none).
  double number(const std::string& key, const std::string& unit, const NumberRule& rule);
  /// Optional number with a default.
  double number(const std::string& key, const std::string& unit, const NumberRule& rule,
                double default_value);
  /// Optional number whose absence or null means "not given".
  std::optional<double> optional_number(const std::string& key, const std::string& unit,
                                        const NumberRule& rule);
  /// Number where JSON null is meaningful (e.g. infinite anchorage); the key is required.
  std::optional<double> nullable_number(const std::string& key, const std::string& unit,
                                        const NumberRule& rule, const std::string& null_meaning);
  /// Optional whole number; absence or null means `default_value`.
  long long integer(const std::string& key, const NumberRule& rule, long long default_value);
  bool boolean(const std::string& key, bool default_value);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& default_value);
  /// Required/optional string that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices);
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& default_value);
  /// Either one of `choices` or a number obeying `rule` (e.g. K: "one" | 0.5).
  /// Returns the string, or the number formatted as text in `number_out`.
  std::string choice_or_number(const std::string& key, const std::vector<std::string>& choices,
                               const NumberRule& rule, const std::string& default_value,
                               std::optional<double>& number_out);

  /// Sub-object reader; `required` reports a missing object.
  ObjectReader object(const std::string& key, bool required);
  /// Raw access for arrays (the caller validates elements with child pointers).
  const Json* raw(const std::string& key);
  /// Array of objects: returns the elements (null entries for non-objects are reported).
  std::vector<const Json*> array(const std::string& key, bool required);

  void mark_known(const std::string& key);
  /// Reports unknown keys. Call once after all fields were read.
  void finish();

  ConfigErrors& errors() { return errors_; }
  Json& resolved() { return resolved_; }

 private:
  const Json* find(const std::string& key) const;
  void wrong_type(const std::string& key, const std::string& expected, const Json& got);

  const Json* node_;
  std::string pointer_;
  ConfigErrors& errors_;
  Json& resolved_;
  std::vector<std::string> known_;
};

/// Limits on what a config file may be.
struct JsonLimits {
  std::size_t max_bytes = 16u << 20;  ///< 16 MiB
  int max_depth = 32;
};

/// Reads and parses a JSON file; malformed JSON, an empty or oversize file and
/// excessive nesting all throw InputError with a message naming the file and position.
Json load_json_file(const std::string& path, const JsonLimits& limits = {});
Json parse_json_text(const std::string& text, const std::string& source,
                     const JsonLimits& limits = {});

/// "a.b.c" -> "/a/b/c".
std::string dotted_to_pointer(const std::string& dotted);

}  // namespace voidspan::cli
