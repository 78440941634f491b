// `voidspan compare CFG.json [--out DIR] [--json] [--threads N]`: the analytical design
// and the FEM-DEM model of one case, side by side (docs/compare.md).
//
// Order: read and derive everything (input errors leave no files), write the two
// derived documents, run the design, run the staged scene (its own outputs go to
// DIR/simulation), extract, compare, then write the comparison's files atomically.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "command_options.h"
#include "commands.h"
#include "compare_config.h"
#include "compare_fill.h"
#include "compare_output.h"
#include "compare_run.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/strain/strain_report.h"
#include "design_config.h"
#include "design_output.h"
#include "output_files.h"
#include "plot_writer.h"
#include "profile_writer.h"
#include "scene_config.h"
#include "simulate_observer.h"
#include "time_step_report.h"

namespace voidspan::cli {
namespace {

namespace fs = std::filesystem;
namespace an = voidspan::analytical;

struct CompareOptions {
  std::string config;
  std::string out;
  bool json = false;
  int threads = 0;
};

std::string dump(const Json& j) { return j.dump(2) + "\n"; }

/// Fill height and porosity as deposited (the fill bodies at the collapse's start, before
/// the settlement over the cavity lowers the top): the surface estimate of
/// fill_surface_m above the sheet's mid-surface, and the clusters' solid volume over the
/// box's L W height (the whole layer, walls and surface included).
void deposited_fill(const dem::Simulation& sim, const CompareCase& c, const CompareRun& run, NumericalExtras& x) {
  const dem::ClusterView cl = dem::clusters(sim);
  double solid = 0;
  for (std::size_t k = 0; k < cl.size(); ++k) solid += cl.mass[k] / c.grain_density_kg_per_m3;
  x.fill_height_m = fill_surface_m(run.fill_reference, c, c.length_m);
  x.porosity = 1.0 - solid / (c.length_m * c.width_m * x.fill_height_m);
}

int run_compare(const CompareOptions& o) {
  CompareConfig cfg = read_compare_config(load_json_file(o.config), o.config);
  if (o.threads > 0) {
    cfg.threads = o.threads;
    cfg.scene_doc["threads"] = o.threads;
  }
  const std::string out = fs::absolute(o.out.empty() ? fs::path(o.config).stem().string() + "_out" : o.out)
                              .lexically_normal()
                              .string();
  const DesignConfig dcfg = read_design_config(cfg.design_doc, (fs::path(out) / "design_input.json").string());
  const std::string scene_path = (fs::path(out) / "scene.json").string();
  SceneConfig scfg = read_scene_config(cfg.scene_doc, scene_path);
  dem::Simulation sim = build_scene(scfg.def, scene_path);
  // The deposition friction that reaches fill.porosity, searched on a column of the fill
  // before anything is written (a target out of reach is an input error).
  FillSearch search;
  if (cfg.c.deposition_friction_auto && cfg.c.prepared_from.empty()) {
    search = search_deposition_friction(cfg, config_dir(o.config), dem::time_step_s(sim));
    set_deposition_friction(cfg, scfg.def, search.friction);
  } else if (cfg.c.deposition_friction_auto) {  // prepared: the friction its run found (reported, not rerun)
    if (const double mu_g = prepared_deposition_friction(cfg.c.prepared_from); std::isfinite(mu_g))
      set_deposition_friction(cfg, scfg.def, mu_g);
  }

  // The derived documents first: a failed run still leaves what it ran.
  fs::create_directories(out);
  write_file_atomic(fs::path(out) / "design_input.json", dump(cfg.design_doc));
  write_file_atomic(fs::path(out) / "scene.json", dump(cfg.scene_doc));
  // Before the run too: a later run reusing this one's prepared embankment checks its
  // fields against it (compare_prepared.h), even when this run's collapse fails.
  write_file_atomic(fs::path(out) / "resolved_config.json", dump(cfg.resolved));

  std::vector<an::DesignResult> results;
  for (const auto& in : dcfg.runs) {
    try {
      results.push_back(an::run_design(in));
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("the ") + an::to_string(in.method) + " design rejected the input: " + e.what());
    }
  }
  const Json analytical = design_document_json(dcfg, results);
  const Json primary = design_result_json(results.front());

  const dem::SceneDef& def = scfg.def;
  fs::create_directories(def.output.directory);
  SimulateObserver observer(def, def.output.directory, 0, isatty(STDERR_FILENO) == 1 && !o.json);
  CompareRun run;
  FillPorosity fill;
  try {
    run = run_compare_stages(sim, def, cfg.c.collapse_stage, 0, observer,
                             [&](const dem::Simulation& at) { fill = measure_fill_porosity(at, cfg.c, cfg.c.length_m); });
  } catch (const dem::SimulationFailure& e) {
    return observer.report_failure(sim, e);
  } catch (const dem::SceneError& e) {
    throw InputError(scene_path + ": " + e.what());
  }

  // Extraction.
  const CompareCase& c = cfg.c;
  const dem::SheetOutput sheet = dem::sheets(sim);
  SheetProfileSpec spec{c.sheet_left_m, c.width_m, c.profile_bin_m, c.fibre_orientations_deg};
  const SheetProfile profile = extract_sheet_profile(sheet, dem::contacts(sim), spec, run.sheet_reference);
  NumericalExtras x;
  x.surface_settlement_m = surface_settlement(run.fill_reference, body_positions(sim, 0), c.cavity_centre_m(),
                                              0.5 * c.profile_bin_m, c.diameter_max_m);
  // The expansion of the collapsed zone: the fill over the cavity (docs/strain.md).
  namespace st = dem::strain;
  const st::MatchedCentres matched = st::match(run.fill_centres, st::body_centres(sim, 0));
  st::StrainReportOptions so;
  if (c.circular) {
    so.zone.kind = st::Region::Kind::vertical_cylinder;
    so.zone.centre_m = {c.cavity_centre_m(), c.cavity_centre_y_m};
    so.zone.radius_m = 0.5 * c.cavity_width_m;
  } else {
    so.zone.kind = st::Region::Kind::box;
    so.zone.min_m = {c.cavity_left_m, -c.width_m, -1e300};
    so.zone.max_m = {c.cavity_right_m(), 2 * c.width_m, 1e300};
  }
  so.zone.z_min_m = 0.0;
  Json strain_json;
  try {
    const st::StrainSummary ss = st::delaunay_strain_report(matched.reference, matched.current, so, out);
    x.expansion_coefficient = ss.in_zone.expansion_coefficient;
    strain_json = st::to_json(ss);
  } catch (const std::invalid_argument& e) {  // too few or degenerate bodies: reported, not fatal
    x.expansion_coefficient = std::nan("");
    x.expansion_note = std::string("no Delaunay strain: ") + e.what();
  }
  deposited_fill(sim, c, run, x);
  x.fill = fill;
  x.fill_search = search;
  x.preparation_wall_s = run.preparation_wall_s + search.wall_s;
  x.fill_warning = fill_porosity_warning(c, fill.porosity, search);
  if (!x.fill_warning.empty()) run.warnings.push_back(x.fill_warning);
  x.dt_s = dem::time_step_s(sim);
  x.sheet_mass_scaling = sheet.mass_scaling.empty() ? 1.0 : sheet.mass_scaling.front();
  x.particles = dem::particles(sim).size();
  x.clusters = dem::clusters(sim).size();
  Json numerical = numerical_json(c, profile, run, x);
  numerical["time_step"] = time_step_json(sim);
  if (!c.prepared_from.empty()) numerical["prepared_from"] = c.prepared_from;
  numerical["cavity"] = {{"left_edge_m", c.cavity_left_m},
                         {"width_m", c.cavity_width_m},
                         {"given_left_edge_m", c.given_cavity_left_m},
                         {"given_width_m", c.given_cavity_width_m},
                         {"subsoil_layout", c.subsoil_per_segment ? "per_segment" : "uniform"},
                         {"subsoil_spacing_m", c.subsoil_spacing_m}};
  if (!strain_json.is_null()) numerical["delaunay_strain"] = strain_json;
  Json given = primary;  // C_e is an input of the design, measured in the model
  given["expansion_coefficient"] = c.expansion_coefficient;
  const Json differences = differences_json(given, numerical);
  Json doc = Json::object();
  doc["analytical"] = analytical;
  doc["numerical"] = numerical;
  doc["differences"] = differences;
  doc["differences_method"] = an::to_string(results.front().method);
  doc["warnings"] = run.warnings;

  // Files.
  OutputSet files;
  files.add("result.json", dump(doc));
  files.add("resolved_config.json", dump(cfg.resolved));
  files.add("sheet_profile.csv", sheet_profile_csv(c, profile));
  files.add("profile_numerical.csv", numerical_profile_csv(c, profile));
  std::vector<ProfileSeries> series = {{"profile_numerical.csv", "FEM-DEM"}};
  for (const auto& r : results) {
    if (r.profile.x_m.empty()) continue;
    const std::string name = std::string("profile_") + an::to_string(r.method) + ".csv";
    files.add(name, profile_csv(r.profile));
    series.push_back({name, an::to_string(r.method)});
  }
  std::vector<PlotJob> plots = {profile_plot_job("compare_profiles", series,
                                                 (c.title.empty() ? std::string() : c.title + ": ") + "analytical and FEM-DEM",
                                                 c.cavity_width_m)};
  for (auto& p : stress_plot_jobs(c, profile, results.front())) plots.push_back(std::move(p));
  for (const auto& p : plots) files.add(p.script_name, p.script);
  std::vector<std::string> names = {"design_input.json", "scene.json", "simulation/", "delaunay_strain.vtu"};
  for (const auto& n : files.names()) names.push_back(n);
  names.emplace_back("report.md");
  for (const auto& p : plots) names.insert(names.end(), p.outputs.begin(), p.outputs.end());
  files.add("report.md", compare_report_md(cfg, o.config, primary, numerical, differences, names));
  files.write(out);
  std::vector<std::string> warnings = run_plot_jobs(out, plots);
  warnings.insert(warnings.end(), run.warnings.begin(), run.warnings.end());

  if (o.json) {
    std::cout << dump(doc);
  } else {
    std::cout << "voidspan compare: " << (c.title.empty() ? o.config : c.title) << "\n";
    for (auto it = differences.begin(); it != differences.end(); ++it)
      std::cout << "  " << it.key() << ": analytical " << (*it)["analytical"].dump() << ", numerical "
                << (*it)["numerical"].dump() << "\n";
    std::cout << "outputs in " << out << '\n';
  }
  for (const auto& w : warnings) std::cerr << "voidspan: warning: " << w << '\n';
  return kExitOk;
}

constexpr const char* kCompareHelp = R"(
The config (JSON, "kind": "compare"; docs/compare.md lists every key):
  geometry {length_m, width_m, fill_height_m, wall_friction_angle_deg, sheet_start_m, sheet_length_m,
            cavity {shape strip|circular, width_m, left_edge_m | centre_m}}
  fill {porosity, unit_weight_kN_per_m3 | grain_density_kg_per_m3, friction_angle_deg, expansion_coefficient}
  sheet {fibres[] {count|orientations_deg, stiffness_kN_per_m, in_design_stiffness}, thickness_m, ...}
  interfaces {upper/lower_friction_angle_deg, mobilisation_displacement_m, E_ti_N_per_m3}
  anchorage {left_end, right_end: free|fixed}; subsoil {modulus_Pa, thickness_m, sphere_diameter_m, layout}
  analytical {method, arching, options, checks}     (the design config's keys)
  numerical {particles, micro_parameters, stages (deposition, equilibrium, collapse), ...}
Outputs of --out DIR: design_input.json, scene.json (rerun alone with voidspan design /
simulate), simulation/ (the scene's outputs), result.json, sheet_profile.csv, profile_*.csv,
compare_*.gp/.svg/.png, report.md.
Exit codes: 0 success, 1 runtime failure (e.g. a stage criterion not met), 2 invalid input.)";

}  // namespace

void add_compare_command(CLI::App& app, Action& action) {
  static CompareOptions o;
  auto* cmd = add_run_command(app, {"compare", "Analytical design and FEM-DEM model of one case, side by side",
                                    {"JSON compare config",
                                     "output directory (default ./<config stem>_out)",
                                     "print one JSON object {analytical, numerical, differences}"}},
                              o.config, o.out, o.json);
  add_threads_option(*cmd, o.threads, "threads of the FEM-DEM run (overrides numerical.threads)");
  cmd->footer(kCompareHelp);
  cmd->callback([&action] { action = [] { return run_compare(o); }; });
}

}  // namespace voidspan::cli
