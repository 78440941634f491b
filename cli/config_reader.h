// Strict JSON config reading shared by every subcommand's reader (design, scene, and
// the triaxial, calibration and compare readers to come).
//
// Why hand-written instead of nlohmann's *_WITH_DEFAULT macros: those silently accept
// typos. Here every field is read once through an ObjectReader, which
//   - records each error with its JSON pointer, the bad value, the unit and the rule,
//   - keeps going so all errors are reported together,
//   - fills `resolved` with the value actually used (defaults included),
//   - reports unknown keys with a "did you mean" suggestion when finish() is called.
//
// Who checks what: a reader owns the JSON shape (types, unknown keys, required keys,
// enum names, null = absent, units in the key names, paths). Where an engine has a
// validator for the typed input (dem::scene_problems for a SceneDef), the ranges are
// the engine's, so a C++ caller gets the same messages; the reader then reads numbers
// with their unit only and adds the engine's problems (add_problems). Where there is
// no such validator (design configs), the reader checks ranges with a NumberRule. The
// rule and the wording come from dem_fem/def/field_rules.h in both cases.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_fem/def/field_rules.h"

namespace voidspan::cli {

using Json = nlohmann::ordered_json;
using Vec3 = std::array<double, 3>;

using dem::did_you_mean;
using dem::format_number;
using dem::NumberRule;
using ConfigError = dem::FieldProblem;

/// Whole-number types of the typed inputs: the reader's type rule for a field of that
/// C++ type (the physical range, e.g. threads >= 1, is the validator's).
inline const NumberRule kIntType = NumberRule{-2147483648.0, 2147483647.0, false, false, true};
/// Whole numbers a double holds exactly (|n| <= 2^53): counts, step numbers.
inline const NumberRule kInt64Type = NumberRule{-9007199254740992.0, 9007199254740992.0, false, false, true};
inline const NumberRule kUnsignedType = NumberRule{0.0, 9007199254740992.0, false, false, true};

/// Collected input errors. Thrown as InputError once reading is complete.
class ConfigErrors : public dem::FieldProblems {
 public:
  /// One line per error: "/fill/friction_angle_deg: must be in (0, 90), got 95".
  std::string format(const std::string& source) const;
  /// Throws InputError when any error was recorded.
  void throw_if_any(const std::string& source) const;

  /// `pointer` could not be read (e.g. an element that is not an object, or whose
  /// "kind" is unknown): what the typed input holds there is a placeholder.
  void mark_unread(std::string pointer) { unread_.push_back(std::move(pointer)); }
  /// Whether a recorded error or an unread mark is at `pointer`, above it or below it:
  /// a validator's problem there is about a value the reader could not give it.
  bool covers(const std::string& pointer) const;
  /// Adds a validator's problems, except those `covers` (reported already).
  void add_problems(const std::vector<dem::FieldProblem>& problems);

 private:
  std::vector<std::string> unread_;
};

/// Invalid user input: the CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One name of an enum-valued key ("strip" -> CavityShape::strip).
template <class E>
struct Named {
  const char* name;
  E value;
};

template <class E, std::size_t N>
std::vector<std::string> names_of(const std::array<Named<E>, N>& table) {
  std::vector<std::string> out;
  for (const auto& e : table) out.emplace_back(e.name);
  return out;
}

template <class E, std::size_t N>
std::optional<E> value_of(const std::array<Named<E>, N>& table, const std::string& name) {
  for (const auto& e : table)
    if (name == e.name) return e.value;
  return std::nullopt;
}

template <class E, std::size_t N>
std::string name_of(const std::array<Named<E>, N>& table, E value) {
  for (const auto& e : table)
    if (e.value == value) return e.name;
  return {};
}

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
  /// Required / optional number of any finite value (its range is a validator's).
  double number(const std::string& key, const std::string& unit) { return number(key, unit, NumberRule::any()); }
  double number(const std::string& key, const std::string& unit, double default_value) {
    return number(key, unit, NumberRule::any(), default_value);
  }
  /// Optional number whose absence or null means "not given".
  std::optional<double> optional_number(const std::string& key, const std::string& unit,
                                        const NumberRule& rule = NumberRule::any());
  /// Number where JSON null is meaningful (e.g. infinite anchorage); the key is required.
  std::optional<double> nullable_number(const std::string& key, const std::string& unit,
                                        const NumberRule& rule, const std::string& null_meaning);
  /// Whole numbers: required (0 when missing or wrong), optional with a default, or
  /// optional with absence or null meaning "not given". Whatever the rule, at most 2^53
  /// in magnitude (kInt64Type): a larger value is refused, never converted.
  long long integer(const std::string& key, const NumberRule& rule);
  long long integer(const std::string& key, const NumberRule& rule, long long default_value);
  std::optional<long long> optional_integer(const std::string& key, const NumberRule& rule);
  /// Optional whole number of a C++ int field: beyond the int range it is refused too.
  int integer32(const std::string& key, const NumberRule& rule, int default_value);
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
  /// An enum-valued key: one of the table's names, with a "did you mean" for a typo.
  /// nullopt when a required key is missing or the name is not in the table (reported).
  template <class E, std::size_t N>
  std::optional<E> enumeration(const std::string& key, const std::array<Named<E>, N>& table) {
    return value_of(table, choice(key, names_of(table)));
  }
  template <class E, std::size_t N>
  std::optional<E> enumeration(const std::string& key, const std::array<Named<E>, N>& table, E default_value) {
    return value_of(table, choice(key, names_of(table), name_of(table, default_value)));
  }

  /// An array of three numbers obeying `rule` ([x, y, z]; counts use a whole-number
  /// rule). Absent or null: `fallback`, or a "required" error when there is none.
  std::optional<Vec3> vec3(const std::string& key, const std::string& unit, const NumberRule& rule,
                           std::optional<Vec3> fallback);
  std::optional<Vec3> vec3(const std::string& key, const std::string& unit, std::optional<Vec3> fallback) {
    return vec3(key, unit, NumberRule::any(), fallback);
  }
  /// The two corners of an axis-aligned box. `required`: both keys must be there.
  /// Otherwise both or neither (null = absent; the resolved config then holds nulls).
  /// The order min < max is a validator's rule (dem::FieldProblems::box).
  struct Box {
    Vec3 min, max;
  };
  std::optional<Box> box(const std::string& min_key, const std::string& max_key, const std::string& unit,
                         bool required);

  /// Sub-object reader; `required` reports a missing object.
  ObjectReader object(const std::string& key, bool required);
  /// Raw access for arrays (the caller validates elements with child pointers).
  const Json* raw(const std::string& key);
  /// Array of objects: returns the elements (null entries for non-objects are reported).
  std::vector<const Json*> array(const std::string& key, bool required);
  /// Array of objects: calls `read` with a reader for every element, whose resolved copy
  /// lands in the same array of the resolved config. An element that is not an object
  /// is reported and marked unread, and `read` still gets a reader (over nothing, its
  /// errors dropped) so that the typed array keeps one entry per element and the
  /// indices of the later ones stay those of the config.
  void for_each_object(const std::string& key, bool required,
                       const std::function<void(ObjectReader&, std::size_t)>& read);

  void mark_known(const std::string& key);
  /// Reports unknown keys. Call once after all fields were read.
  void finish();

  ConfigErrors& errors() { return errors_; }
  Json& resolved() { return resolved_; }

 private:
  const Json* find(const std::string& key) const;
  void wrong_type(const std::string& key, const std::string& expected, const Json& got);
  /// A whole number obeying `rule` that `type` (kInt64Type, kIntType) holds, else 0 and reported.
  long long whole_number(const std::string& key, const NumberRule& rule, const NumberRule& type,
                         const std::string& type_limit);

  const Json* node_;
  std::string pointer_;
  ConfigErrors& errors_;
  Json& resolved_;
  std::vector<std::string> known_;
};

/// The directory relative paths in the config at `source` resolve against.
std::string config_dir(const std::string& source);

/// A path written in a config, resolved against `base_dir` (the config's directory);
/// with `must_exist`, a missing file is reported at `pointer`.
std::string resolve_path(ConfigErrors& errors, const std::string& pointer, const std::string& base_dir,
                         const std::string& path, bool must_exist);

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
