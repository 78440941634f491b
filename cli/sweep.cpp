#include "sweep.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "design_config.h"
#include "design_output.h"

namespace voidspan::cli {
namespace {

namespace an = voidspan::analytical;

constexpr long long kMaxValuesPerAxis = 100000;
constexpr std::size_t kMaxPoints = 1000000;  // ~ minutes of work; beyond is a typo

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end && std::isfinite(out);
}

void leaf_paths(const Json& node, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) leaf_paths(*it, path, out);
    else out.push_back(path);
  }
}

/// PARAM must name a value the config reader may accept as a number.
void check_param(const SweepAxis& a, const Json& resolved) {
  const Json* v = nullptr;
  try {
    const Json::json_pointer ptr(a.pointer);
    if (resolved.contains(ptr)) v = &resolved.at(ptr);
  } catch (const nlohmann::json::exception&) {
    v = nullptr;
  }
  if (v && !v->is_object() && !v->is_array() && !v->is_boolean()) return;
  std::string msg = "--sweep " + a.param + ": ";
  if (v) {
    msg += "is not a numeric config field";
  } else {
    std::vector<std::string> paths;
    leaf_paths(resolved, "", paths);
    msg += "is not a field of the config";
    if (auto hint = did_you_mean(a.param, paths)) msg += " (did you mean " + *hint + "?)";
    else msg += "; use a dotted path such as cavity.width_m, fill.height_m or sheet.stiffness_kN_per_m";
  }
  throw InputError(msg);
}

std::vector<double> numeric_values(const an::DesignResult& r) {
  std::vector<double> v;
  v.reserve(sweep_numeric_columns().size());
  double min_margin = std::numeric_limits<double>::quiet_NaN();
  for (const auto& c : r.checks) min_margin = std::isnan(min_margin) ? c.margin : std::min(min_margin, c.margin);
  v.push_back(min_margin);
  for (const auto& f : design_scalar_fields()) v.push_back(field_value(f, r));
  for (const auto* side : {&r.left, &r.right})
    for (const auto& f : side_scalar_fields()) v.push_back(side_value(f, *side));
  return v;
}

std::string csv_number(double v) { return std::isnan(v) ? "" : format_number(v); }

std::string point_text(const std::vector<SweepAxis>& axes, const std::vector<std::size_t>& index) {
  std::string s;
  for (std::size_t a = 0; a < axes.size(); ++a)
    s += (a ? ", " : "") + axes[a].param + "=" + format_number(axes[a].values[index[a]]);
  return s;
}

}  // namespace

SweepAxis parse_sweep_axis(const std::string& spec) {
  const std::string usage = "--sweep \"" + spec + "\": expected PARAM=LO:HI:N, e.g. fill.height_m=0.3:1.5:25";
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(usage);
  SweepAxis a;
  a.param = spec.substr(0, eq);
  a.pointer = dotted_to_pointer(a.param);
  std::vector<std::string> parts;
  std::stringstream range(spec.substr(eq + 1));
  for (std::string p; std::getline(range, p, ':');) parts.push_back(p);
  double lo = 0, hi = 0, n = 0;
  if (parts.size() != 3 || !parse_double(parts[0], lo) || !parse_double(parts[1], hi) ||
      !parse_double(parts[2], n)) {
    throw InputError(usage);
  }
  if (n < 1 || n > kMaxValuesPerAxis || std::floor(n) != n) {
    throw InputError("--sweep " + a.param + ": N must be a whole number in [1, " +
                     std::to_string(kMaxValuesPerAxis) + "], got " + parts[2]);
  }
  const auto count = static_cast<std::size_t>(n);
  for (std::size_t i = 0; i < count; ++i) {
    // The last value is HI exactly (no accumulated rounding).
    a.values.push_back(count == 1 ? lo : (i + 1 == count ? hi : lo + (hi - lo) * double(i) / double(count - 1)));
  }
  return a;
}

const std::vector<std::string>& sweep_numeric_columns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c = {"min_check_margin"};
    for (const auto& f : design_scalar_fields()) c.emplace_back(f.key);
    for (const char* side : {"left_", "right_"})
      for (const auto& f : side_scalar_fields()) c.push_back(side + std::string(f.key));
    return c;
  }();
  return cols;
}

const std::vector<std::string>& default_chart_keys() {
  static const std::vector<std::string> keys = {"sag_m", "T_max_kN_per_m", "strain_max",
                                                "surface_settlement_m"};
  return keys;
}

void check_chart_keys(const std::vector<std::string>& keys) {
  const auto& cols = sweep_numeric_columns();
  for (const auto& k : keys) {
    if (std::find(cols.begin(), cols.end(), k) != cols.end()) continue;
    std::string msg = "--chart " + k + ": not an output column";
    if (auto hint = did_you_mean(k, cols)) msg += " (did you mean " + *hint + "?)";
    throw InputError(msg + "; the columns are those of sweep.csv");
  }
}

SweepResult run_sweep(const Json& resolved, const std::vector<SweepAxis>& axes) {
  SweepResult s;
  s.axes = axes;
  s.points = 1;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    check_param(axes[a], resolved);
    for (std::size_t b = 0; b < a; ++b)
      if (axes[b].pointer == axes[a].pointer) throw InputError("--sweep " + axes[a].param + ": given twice");
    s.points *= axes[a].values.size();
    if (s.points > kMaxPoints)
      throw InputError("--sweep: the grid has more than " + std::to_string(kMaxPoints) + " points");
  }
  const auto t0 = std::chrono::steady_clock::now();
  Json doc = resolved;
  std::vector<std::size_t> index(axes.size(), 0);
  for (std::size_t k = 0; k < s.points; ++k) {
    // Mixed radix, last axis fastest: rows come out sorted by the first parameter.
    for (std::size_t a = axes.size(), rest = k; a-- > 0;) {
      index[a] = rest % axes[a].values.size();
      rest /= axes[a].values.size();
      doc[Json::json_pointer(axes[a].pointer)] = axes[a].values[index[a]];
    }
    try {
      const DesignConfig cfg = read_design_config(doc, "design");
      for (an::DesignInput in : cfg.runs) {
        in.options.profiles = false;  // sweep.csv holds no profile: do not pay for one per design
        const an::DesignResult r = an::run_design(in);
        s.rows.push_back({index, r.method, r.status, r.left.regime, r.right.regime,
                          std::all_of(r.checks.begin(), r.checks.end(), [](const auto& c) { return c.passed; }),
                          numeric_values(r)});
      }
    } catch (const InputError& e) {
      throw InputError("--sweep at " + point_text(axes, index) + ": " + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError("--sweep at " + point_text(axes, index) + ": the design rejected the input: " + e.what());
    }
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

std::string sweep_csv(const SweepResult& s) {
  std::ostringstream out;
  for (const auto& a : s.axes) out << a.param << ',';
  out << "method,status,left_regime,right_regime,checks_passed";
  for (const auto& c : sweep_numeric_columns()) out << ',' << c;
  out << '\n';
  for (const auto& row : s.rows) {
    for (std::size_t a = 0; a < s.axes.size(); ++a) out << format_number(s.axes[a].values[row.index[a]]) << ',';
    out << an::to_string(row.method) << ',' << an::to_string(row.status) << ',' << an::to_string(row.left_regime)
        << ',' << an::to_string(row.right_regime) << ',' << (row.checks_passed ? "true" : "false");
    for (double v : row.values) out << ',' << csv_number(v);
    out << '\n';
  }
  return out.str();
}

std::vector<PlotJob> sweep_chart_jobs(const SweepResult& s, const std::vector<std::string>& keys,
                                      const std::string& title) {
  if (s.axes.empty() || s.axes.size() > 2) return {};
  std::vector<an::Method> methods;
  for (const auto& r : s.rows)
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
  const auto& cols = sweep_numeric_columns();
  const bool two = s.axes.size() == 2;
  const std::size_t n_lines = two ? s.axes[1].values.size() : 1;
  std::vector<PlotJob> jobs;
  for (const auto& key : keys) {
    const auto col = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), key) - cols.begin());
    for (auto m : methods) {
      std::vector<ChartLine> lines(n_lines);
      for (std::size_t l = 0; l < n_lines; ++l) {
        if (!two) continue;
        lines[l].colour = s.axes[1].values[l];
        lines[l].label = s.axes[1].param + " = " + format_number(lines[l].colour);
      }
      for (const auto& r : s.rows) {
        // Failed designs (no equilibrium) have no value: the line has a gap there.
        if (r.method != m || !std::isfinite(r.values[col])) continue;
        lines[two ? r.index[1] : 0].points.emplace_back(s.axes[0].values[r.index[0]], r.values[col]);
      }
      // Lines without a single value (every design of them failed) would only make
      // gnuplot complain; a chart without any line is not drawn.
      std::erase_if(lines, [](const ChartLine& l) { return l.points.empty(); });
      if (lines.empty()) continue;
      std::string stem = "chart_" + key;
      std::string what = key;
      if (methods.size() > 1) {
        stem += std::string("_") + an::to_string(m);
        what += std::string(" (") + an::to_string(m) + ")";
      }
      jobs.push_back(chart_plot_job(stem, title.empty() ? what : title + ": " + what, s.axes[0].param, key,
                                    two ? s.axes[1].param : "", lines));
    }
  }
  return jobs;
}

}  // namespace voidspan::cli
