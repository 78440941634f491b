// `voidspan design CONFIG.json [--out DIR] [--json] [--sweep PARAM=LO:HI:N ...]`
//
// Order of work: read and validate everything, compute everything, render every file
// in memory, and only then write (atomically) and print. A failure at any step
// before the write leaves the output folder untouched.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

#include "command_options.h"
#include "commands.h"
#include "design_config.h"
#include "design_output.h"
#include "output_files.h"
#include "plot_writer.h"
#include "profile_writer.h"
#include "report_writer.h"
#include "sweep.h"

namespace voidspan::cli {
namespace {

namespace an = voidspan::analytical;

struct DesignOptions {
  std::string config;
  std::string out;
  bool json = false;
  std::vector<std::string> sweeps;
  std::vector<std::string> charts;
};

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "voidspan: warning: " << w << '\n';
}

std::string dump(const Json& j) { return j.dump(2) + "\n"; }

/// Runs the design core; an input the validation let through is still an input error.
an::DesignResult design_or_input_error(const an::DesignInput& in) {
  try {
    return an::run_design(in);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("the ") + an::to_string(in.method) + " design rejected the input: " + e.what());
  }
}

std::vector<std::string> write_design_files(const DesignOptions& o, const DesignConfig& cfg,
                                            const std::vector<an::DesignResult>& results, const Json& doc) {
  OutputSet files;
  std::vector<PlotJob> plots;
  files.add("result.json", dump(doc));
  files.add("resolved_config.json", dump(cfg.resolved));
  const std::string prefix = cfg.title.empty() ? std::string() : cfg.title + ": ";
  const double width = cfg.runs.front().cavity.width_m;
  std::vector<ProfileSeries> all;
  for (const auto& r : results) {
    if (r.profile.x_m.empty()) continue;  // no equilibrium: nothing to draw
    const std::string stem = std::string("profile_") + an::to_string(r.method);
    files.add(stem + ".csv", profile_csv(r.profile));
    all.push_back({stem + ".csv", an::to_string(r.method)});
    plots.push_back(profile_plot_job(stem, {all.back()},
                                     prefix + an::to_string(r.method) + " (" + an::to_string(r.status) + ")", width));
  }
  if (all.size() > 1) plots.push_back(profile_plot_job("profile_compare", all, prefix + "all methods", width));
  for (const auto& p : plots) files.add(p.script_name, p.script);
  std::vector<std::string> names = files.names();
  names.emplace_back("report.md");
  for (const auto& p : plots) names.insert(names.end(), p.outputs.begin(), p.outputs.end());
  files.add("report.md", design_report_md(cfg, o.config, results, names));
  files.write(o.out);
  return run_plot_jobs(o.out, plots);
}

int run_single(const DesignOptions& o, const DesignConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<an::DesignResult> results;
  for (const auto& in : cfg.runs) results.push_back(design_or_input_error(in));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const Json doc = design_document_json(cfg, results);
  std::vector<std::string> warnings;
  if (!o.out.empty()) warnings = write_design_files(o, cfg, results, doc);
  for (const auto& r : results) {
    if (!an::has_equilibrium(r.status))
      warnings.push_back(std::string(an::to_string(r.method)) + ": " + an::to_string(r.status) + ": " + r.status_reason);
  }
  if (o.json) {
    std::cout << dump(doc);
  } else {
    std::cout << design_summary_text(cfg, results);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g ms", seconds * 1e3);
    std::cout << "computed in " << buf;
    if (!o.out.empty()) std::cout << "; outputs in " << o.out;
    std::cout << '\n';
  }
  print_warnings(warnings);
  return kExitOk;
}

int run_grid(const DesignOptions& o, const DesignConfig& cfg) {
  if (o.out.empty()) throw InputError("--sweep needs --out DIR (the grid is written to DIR/sweep.csv)");
  const std::vector<std::string>& keys = o.charts.empty() ? default_chart_keys() : o.charts;
  check_chart_keys(keys);
  std::vector<SweepAxis> axes;
  for (const auto& spec : o.sweeps) axes.push_back(parse_sweep_axis(spec));
  const SweepResult s = run_sweep(cfg.resolved, axes);

  OutputSet files;
  files.add("resolved_config.json", dump(cfg.resolved));
  files.add("sweep.csv", sweep_csv(s));
  const std::vector<PlotJob> charts = sweep_chart_jobs(s, keys, cfg.title);
  for (const auto& c : charts) files.add(c.script_name, c.script);
  files.write(o.out);
  std::vector<std::string> warnings = run_plot_jobs(o.out, charts);
  if (axes.size() > 2) warnings.emplace_back("charts need 1 or 2 --sweep parameters; only sweep.csv was written");

  std::map<std::string, std::size_t> counts;
  for (const auto& r : s.rows) ++counts[an::to_string(r.status)];
  Json summary = Json::object();
  summary["points"] = s.points;
  summary["designs"] = s.rows.size();
  summary["seconds"] = s.seconds;
  summary["status_counts"] = counts;
  summary["axes"] = Json::array();
  for (const auto& a : axes)
    summary["axes"].push_back({{"param", a.param}, {"lo", a.values.front()}, {"hi", a.values.back()},
                               {"n", a.values.size()}});
  summary["out"] = o.out;
  if (o.json) {
    std::cout << dump(summary);
  } else {
    std::cout << "sweep: " << s.rows.size() << " designs (" << s.points << " grid points) in " << s.seconds
              << " s;";
    for (const auto& [status, n] : counts) std::cout << ' ' << status << ' ' << n;
    std::cout << "\nwrote " << o.out << "/sweep.csv and " << charts.size() << " chart(s)\n";
  }
  print_warnings(warnings);
  return kExitOk;
}

int run_design_command(const DesignOptions& o) {
  if (!o.charts.empty() && o.sweeps.empty()) throw InputError("--chart only applies with --sweep");
  const DesignConfig cfg = read_design_config(load_json_file(o.config), o.config);
  print_warnings(cfg.warnings);
  return o.sweeps.empty() ? run_single(o, cfg) : run_grid(o, cfg);
}

constexpr const char* kDesignHelp = R"(
The config (JSON; docs/config-design.md lists every key, unit, rule and default):
  kind "design"; method briancon_villard | fixed_ends | giroud | bs8006 | rafael_inverse | all
  cavity {width_m, shape strip|circular}
  fill {height_m, unit_weight_kN_per_m3, friction_angle_deg, expansion_coefficient,
        cohesion_kPa=0, surcharge_kPa=0}
  arching {model terzaghi|none, K one|rankine_active|jaky|krynine|number}      (optional)
  sheet {stiffness_kN_per_m, tensile_strength_kN_per_m?, strain_at_break?}
  interfaces {upper_friction_angle_deg, lower_friction_angle_deg, mobilisation_displacement_m}
  anchorage {left_length_m, right_length_m}   (null = infinite; both keys required)
  options {edge_friction, cavity_strain, settlement_rule, quadrature_points, profile_step_m}
  checks {load factors, ISO/TR 20432 RF_*, EBGEO A1..A5, limits, draw angle, ...}
Unknown keys, wrong types and out-of-range values are all reported together.

Outputs of --out DIR (written only when the run succeeded; each file atomically):
  result.json, resolved_config.json, report.md, profile_<method>.csv (+ .gp, .svg, .png),
  profile_compare.* when several methods ran
  with --sweep: resolved_config.json, sweep.csv, chart_<key>[_<method>].gp/.svg/.png
Plots need gnuplot (gnuplot-nox); without it they are skipped with a warning.

Exit codes: 0 success (also when the design itself fails, status
anchorage_failure or no_solution: that is a result, reported in the output and on stderr),
1 runtime failure, 2 invalid input (config, options, sweep parameters).

Examples:
  voidspan design data/examples/paper_sinkhole_design.json --out out/paper
  voidspan design data/examples/paper_sinkhole_design.json --json
  voidspan design CONFIG.json --out out/chart --sweep cavity.width_m=1:5:100 --sweep fill.height_m=0.3:1.5:5)";

}  // namespace

void add_design_command(CLI::App& app, Action& action) {
  static DesignOptions o;
  auto* cmd = add_run_command(app, {"design", "Run an analytical design (one method or all) from a JSON config",
                                    {"JSON design config",
                                     "Write result.json, resolved_config.json, report.md, profiles and plots to DIR",
                                     "Print the full result as one JSON object instead of the summary table"}},
                              o.config, o.out, o.json);
  cmd->add_option("--sweep", o.sweeps,
                  "Design chart over a dotted config path, repeatable (grid of all combinations), "
                  "e.g. cavity.width_m=1:5:50; needs --out")
      ->type_name("PARAM=LO:HI:N")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--chart", o.charts,
                  "Output column to chart against the first sweep parameter, repeatable "
                  "(default: sag_m, T_max_kN_per_m, strain_max, surface_settlement_m)")
      ->type_name("KEY")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->footer(kDesignHelp);
  cmd->callback([&action] { action = [] { return run_design_command(o); }; });
}

}  // namespace voidspan::cli
