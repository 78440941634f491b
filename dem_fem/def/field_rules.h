// How a field's value is checked and how the problem is worded, shared by the engine's
// validate_scene and every config reader of the CLI (cli/config_reader.h). It sits in
// def/, the lowest layer both see, so that "/materials/0/normal_stiffness_N_per_m: must
// be a finite number > 0 N/m, got -1" is written by one piece of code whichever of the
// two finds the problem.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace voidspan::dem {

/// One problem of an input: the JSON pointer of the field as the config spells it
/// ("" = the whole document) and what is wrong, with the value and the fix.
struct FieldProblem {
  std::string pointer;
  std::string message;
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
  /// A whole number >= min_value (counts, step intervals).
  static NumberRule count(double min_value = 0.0) { return {min_value, kInf, false, false, true}; }
  /// Any whole number (the reader's type check; the range is the engine's).
  static NumberRule whole() { return {-kInf, kInf, false, false, true}; }

  bool accepts(double v) const;
  std::string describe() const;  ///< e.g. "must be in (0, 90)" or "must be a finite number > 0"

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// Formats a number the way a user wrote it (shortest round-trip form).
std::string format_number(double v);

/// Closest candidate by edit distance, if close enough to be a plausible typo.
std::optional<std::string> did_you_mean(const std::string& key, const std::vector<std::string>& candidates);

/// "\"a\", \"b\" or \"c\"" (`last` = "and": "\"a\", \"b\" and \"c\"").
std::string quoted_list(const std::vector<std::string>& choices, const std::string& last = "or");

/// Collects problems; the checks return whether the value passed.
class FieldProblems {
 public:
  void add(std::string pointer, std::string message);
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  const std::vector<FieldProblem>& all() const { return problems_; }

  /// `v` must obey `rule`: "<rule> <unit>, got <v>". NaN is a field that was never
  /// set (SceneDef keeps no made-up value for a field the config requires).
  bool number(const std::string& pointer, double v, const NumberRule& rule, const std::string& unit);
  /// Every component finite: "<pointer>/<axis>: must be a finite number <unit>".
  bool finite3(const std::string& pointer, const std::array<double, 3>& v, const std::string& unit);
  /// An axis-aligned box: each axis where max <= min is reported at max_pointer/<axis>.
  bool box(const std::string& min_pointer, const std::string& max_pointer, const std::array<double, 3>& lo,
           const std::array<double, 3>& hi, const std::string& unit);
  /// `name` must be one of `names` (what = "material", "wall", ...), with a suggestion.
  bool name_in(const std::string& pointer, const std::string& name, const std::vector<std::string>& names,
               const std::string& what, const std::string& where);
  /// `name` must not be in `seen` (name -> its pointer); then adds it. A map: a config
  /// of 1e5 walls made a list of names quadratic (the malformed-config test's time limit).
  bool unique_name(const std::string& pointer, const std::string& name, const std::string& what,
                   std::unordered_map<std::string, std::string>& seen);

 private:
  std::vector<FieldProblem> problems_;
};

}  // namespace voidspan::dem
