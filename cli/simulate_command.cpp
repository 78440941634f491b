// `voidspan simulate SCENE.json [--out DIR] [--threads N] [--json] [--steps N]`:
// read and validate the scene, build the engine, run it with the output observer,
// report how it ended. Exit codes: 0 ok, 1 runtime failure, 2 invalid input.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "command_options.h"
#include "commands.h"
#include "dem_fem/io/atomic_file.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/def/validate_scene.h"
#include "dem_fem/scene/simulation.h"
#include "dem_fem/scene/memory_estimate.h"
#include "scene_config.h"
#include "scene_memory.h"
#include "simulate_observer.h"
#include "time_step_report.h"

namespace voidspan::cli {

namespace {

namespace fs = std::filesystem;

struct SimulateOptions {
  std::string scene;
  std::string out;
  int threads = 0;          // 0 = as in the scene
  std::int64_t steps = -1;  // -1 = as in the scene
  bool json = false;
};

/// Command-line overrides win over the scene; the resolved config records what ran.
void apply_overrides(const SimulateOptions& o, SceneConfig& cfg) {
  if (o.threads > 0) {
    cfg.def.threads = o.threads;
    cfg.resolved["threads"] = o.threads;
  }
  if (o.steps >= 0) {
    cfg.def.run = dem::RunDef{};
    cfg.def.run.steps = o.steps;
    cfg.def.stages.clear();  // exactly N steps, whatever the stages
    cfg.def.start_stage.reset();
    cfg.resolved.erase("stages");
    cfg.resolved.erase("start_stage");
    cfg.resolved["run"] = Json{{"steps", o.steps}, {"time_s", nullptr},
                               {"unbalanced_force_ratio", nullptr}, {"max_steps", cfg.def.run.max_steps}};
  }
  std::string dir = o.out;
  if (dir.empty()) dir = cfg.def.output.directory;
  if (dir.empty()) dir = fs::path(o.scene).stem().string() + "_out";  // in the working directory
  cfg.def.output.directory = fs::absolute(dir).lexically_normal().string();
  cfg.resolved["output"]["directory"] = cfg.def.output.directory;
}

std::int64_t planned_steps(const dem::RunDef& run, double dt) {
  if (run.steps) return *run.steps;
  if (!run.time_s || !(dt > 0)) return 0;
  // Only shown as progress: a time far beyond what the steps can count (time_s / dt past
  // int64, converting which would be undefined behaviour) shows as "unknown" (0).
  const double steps = std::ceil(*run.time_s / dt - 1e-9);
  return steps < 9.2e18 ? static_cast<std::int64_t>(steps) : 0;
}

const char* reason_name(dem::StopReason r) { return dem::stop_reason_name(r); }

/// The stages of a staged run, for the --json summary ("run_stages") and the report.
Json stages_json(const std::vector<dem::StageSummary>& stages) {
  Json a = Json::array();
  for (const auto& st : stages)
    a.push_back({{"name", st.name},
                 {"steps", st.steps},
                 {"time_s", st.simulated_time_s},
                 {"stop_reason", reason_name(st.reason)},
                 {"unbalanced_force_ratio", st.final_unbalanced_force_ratio},
                 {"max_particle_speed_m_per_s", st.max_particle_speed_m_per_s},
                 {"max_sheet_speed_m_per_s", st.max_sheet_speed_m_per_s},
                 {"sheet_sag_rate_m_per_s", std::isfinite(st.sheet_sag_rate_m_per_s) ? Json(st.sheet_sag_rate_m_per_s) : Json()},
                 {"removed_particles", st.removed_particles},
                 {"wall_time_s", st.wall_seconds}});
  return a;
}

/// One RunSummary over the stages (the totals of the single-run summary).
dem::RunSummary combined(const dem::Simulation& sim, const std::vector<dem::StageSummary>& stages) {
  dem::RunSummary r;
  double sphere_steps = 0.0;
  for (const auto& st : stages) {
    r.steps_run += st.steps;
    r.wall_seconds += st.wall_seconds;
    sphere_steps += st.run.particle_steps_per_s * st.run.wall_seconds;
    r.warnings = st.run.warnings;  // every warning so far
  }
  if (!stages.empty()) r.reason = stages.back().reason;
  r.final_step = dem::step_count(sim);
  r.simulated_time_s = dem::time_s(sim);
  r.particle_steps_per_s = r.wall_seconds > 0 ? sphere_steps / r.wall_seconds : 0.0;
  r.final_unbalanced_force_ratio = dem::unbalanced_force_ratio(sim);
  r.energies = dem::energies(sim);
  r.timings = dem::stage_timings(sim);
  return r;
}

Json summary_json(const dem::Simulation& sim, const dem::RunSummary& s, int threads, bool ledger,
                  const std::string& out_dir) {
  const auto p = dem::particles(sim);
  double max_z = p.size() ? -1e300 : 0.0;
  for (double z : p.z) max_z = std::max(max_z, z);
  const auto& e = s.energies;
  Json j;
  j["steps"] = s.final_step;
  j["steps_run"] = s.steps_run;
  j["time_s"] = s.simulated_time_s;
  j["dt_s"] = dem::time_step_s(sim);
  j["time_step"] = time_step_json(sim);
  j["particles"] = p.size();
  j["clusters"] = dem::clusters(sim).size();
  j["contacts"] = dem::contact_count(sim);
  j["coordination_number"] = dem::coordination_number(sim);
  j["kinetic_energy_J"] = e.kinetic();
  j["kinetic_translational_J"] = e.kinetic_translational;
  j["elastic_energy_J"] = e.elastic_contact;
  // Without the ledger the dissipation terms are not tracked: no residual to report.
  j["energy_relative_residual"] = ledger ? Json(e.relative_residual()) : Json(nullptr);
  j["unbalanced_force_ratio"] = s.final_unbalanced_force_ratio;
  j["max_z_m"] = max_z;
  j["stop_reason"] = reason_name(s.reason);
  j["wall_time_s"] = s.wall_seconds;
  j["particle_steps_per_s"] = s.particle_steps_per_s;
  j["threads"] = threads;
  j["output_dir"] = out_dir;
  j["warnings"] = s.warnings;
  Json stages = Json::array();
  for (const auto& t : s.timings) stages.push_back({{"name", t.name}, {"seconds", t.seconds}, {"calls", t.calls}});
  j["stages"] = stages;
  const dem::SheetOutput sh = dem::sheets(sim);
  if (sh.size() > 0) {  // only scenes with sheets: the summary of the others is unchanged
    Json js;
    js["count"] = sh.size();
    js["names"] = sh.names;
    js["mass_scaling"] = sh.mass_scaling;
    js["nodes"] = sh.position.size();
    js["elements"] = sh.triangles.size();
    js["dt_limit_s"] = sh.sheet_dt_limit_s;
    js["contact_dt_limit_s"] = sh.contact_dt_limit_s;
    js["contacts"] = sh.contacts;
    double min_uz = 0.0;
    for (const auto& u : sh.displacement) min_uz = std::min(min_uz, u[2]);
    js["min_displacement_z_m"] = min_uz;
    js["kinetic_energy_J"] = e.sheet_kinetic;
    js["elastic_energy_J"] = e.sheet_elastic;
    js["dissipation_J"] = e.sheet_dissipation;
    js["load_work_J"] = e.work_sheet_loads;
    js["contact_elastic_J"] = e.sheet_contact_elastic;
    js["contact_friction_J"] = e.sheet_contact_friction;
    Json breaks = Json::array();
    for (const auto& b : sh.breaks)
      breaks.push_back({{"sheet", b.sheet}, {"element", b.element}, {"family", b.family}, {"step", b.step},
                        {"time_s", b.time_s}, {"strain", b.strain}, {"tension_N_per_m", b.tension_N_per_m}});
    js["breaks"] = breaks;
    j["sheets"] = js;
  }
  return j;
}

int simulate(const SimulateOptions& opt) {
  const Json doc = load_json_file(opt.scene);
  SceneConfig cfg = read_scene_config(doc, opt.scene);
  apply_overrides(opt, cfg);
  const dem::SceneDef& def = cfg.def;
  const std::string& dir = def.output.directory;
  dem::Simulation sim = build_scene(def, opt.scene);
  // Only a scene that builds gets an output directory: invalid input leaves no files.
  fs::create_directories(dir);
  // The resolved config carries "voidspan_version" (set by the reader) and can be fed
  // back to check/simulate as it is.
  dem::io::write_file_atomically((fs::path(dir) / "resolved_config.json").string(),
                                 [&](std::ostream& os) { os << cfg.resolved.dump(2) << '\n'; });
  SimulateObserver observer(def, dir, planned_steps(def.run, dem::time_step_s(sim)), isatty(STDERR_FILENO) == 1);
  dem::RunSummary summary;
  std::vector<dem::StageSummary> stages;
  try {
    if (def.stages.empty()) {
      summary = dem::run(sim, def.run, observer);
    } else {
      stages = dem::run_stages(sim, def, observer);
      summary = combined(sim, stages);
    }
  } catch (const dem::SimulationFailure& e) {
    return observer.report_failure(sim, e);
  } catch (const dem::SceneError& e) {  // e.g. a checkpoint rejected when the run starts
    throw InputError(opt.scene + ": " + e.what());
  }

  Json j = summary_json(sim, summary, def.threads, def.output.energy_ledger, dir);
  // The estimate the scene was admitted with beside what the run took (docs/config-scene.md, "Memory").
  j["memory"] = {{"estimated_bytes", static_cast<std::int64_t>(dem::estimate_scene_memory(def).bytes)},
                 {"peak_rss_bytes", static_cast<std::int64_t>(peak_rss_bytes())}};
  if (!def.stages.empty()) j["run_stages"] = stages_json(stages);  // "stages" is the timing table
  // With --json stdout carries only the summary object; the human report goes to stderr.
  std::ostream& report = opt.json ? std::cerr : std::cout;
  report << "voidspan: " << j["steps_run"] << " steps (stop: " << j["stop_reason"].get<std::string>()
         << "), t = " << summary.simulated_time_s << " s, " << j["particles"] << " spheres, "
         << j["contacts"] << " contacts, E_kin = " << j["kinetic_energy_J"].get<double>() << " J, "
         << summary.wall_seconds << " s wall, " << summary.particle_steps_per_s << " particle-steps/s on "
         << def.threads << (def.threads == 1 ? " thread\n" : " threads\n");
  if (j.contains("sheets")) {
    const Json& js = j["sheets"];
    report << "voidspan: " << js["count"] << " sheet(s), " << js["elements"] << " elements, " << js["contacts"]
           << " particle-sheet contacts, lowest node moved " << js["min_displacement_z_m"].get<double>()
           << " m, sheet dt limit " << js["dt_limit_s"].get<double>() << " s (contact "
           << js["contact_dt_limit_s"].get<double>() << " s), mass scaling " << js["mass_scaling"].dump() << ", "
           << js["breaks"].size() << " fibre break(s)\n";
  }
  for (const auto& st : stages)
    report << "voidspan: stage " << st.name << ": " << st.steps << " steps (stop: " << reason_name(st.reason)
           << "), t = " << st.simulated_time_s << " s, unbalanced force ratio " << st.final_unbalanced_force_ratio
           << ", max speed " << st.max_particle_speed_m_per_s << " m/s (sheet " << st.max_sheet_speed_m_per_s
           << " m/s), " << st.removed_particles << " particle(s) removed, " << st.wall_seconds << " s wall\n";
  for (const auto& w : summary.warnings) report << "voidspan: warning: " << w << '\n';
  report << dem::format_stage_table(summary.timings);
  report << "voidspan: outputs in " << dir << '\n';
  if (opt.json) std::cout << j.dump(2) << '\n';
  return kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& app, Action& action) {
  static SimulateOptions opt;
  auto* cmd = add_run_command(app, {"simulate", "Run a DEM scene (kind \"scene\"); writes outputs and a run summary",
                                    {"JSON scene file",
                                     "output directory (default: the scene's output.directory, else ./<scene>_out)",
                                     "print one JSON summary object on stdout at the end"}, "SCENE"},
                              opt.scene, opt.out, opt.json);
  add_threads_option(*cmd, opt.threads, "threads (overrides the scene's \"threads\")");
  cmd->add_option("--steps", opt.steps, "run exactly N steps (overrides the scene's \"run\")")->check(CLI::NonNegativeNumber);
  cmd->callback([&action] { action = [] { return simulate(opt); }; });
}

}  // namespace voidspan::cli
