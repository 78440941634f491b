// `voidspan calibrate CFG.json [--out DIR] [--json] [--resume]`: fits k_n, k_t/k_n, mu to
// triaxial targets with the Calibrator (docs/calibration.md). Under `mpirun -n R` the
// runs spread over the ranks (rank 0 drives NLopt and owns the store); otherwise over
// local threads. Exit 3 when a target is not met on the fresh verification seeds.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <numbers>

#include "command_options.h"
#include "calibrate_config.h"
#include "calibration/errors.h"
#include "calibration/eval_store.h"
#include "calibration/local_evaluator.h"
#include "calibration/triaxial_dem.h"
#include "commands.h"
#include "scene_memory.h"
#include "output_files.h"
#include "plot_writer.h"
#ifdef VOIDSPAN_HAVE_MPI
#include "calibration/mpi_evaluator.h"
#endif

namespace voidspan::cli {
namespace {

/// Exit status of a calibration that ended without meeting its targets (README).
constexpr int kExitNotMet = 3;

struct CalibrateOptions {
  std::string config, out;
  bool json = false, resume = false;
};

/// Angles are reported in degrees, as the config gives them.
double report_value(const std::string& target, double v) {
  return target.rfind("phi_", 0) == 0 || target.rfind("psi", 0) == 0 ? v * 180.0 / std::numbers::pi : v;
}

Json summary_json(const calib::CalibrationSummary& s) {
  Json j;
  j["status"] = s.status;
  j["triaxial_runs"] = s.triaxial_runs;
  j["runs_executed"] = s.runs_executed;
  j["runs_replayed"] = s.runs_replayed;
  j["runs_failed"] = s.runs_failed;
  j["optimizer"] = s.optimizer;
  j["optimizer_stop"] = s.optimizer_stop;
  j["objective"] = s.objective;
  Json params = Json::object();
  for (const auto& p : s.parameters)
    params[p.name] = {{"value", p.value}, {"ci_low", p.ci_low}, {"ci_high", p.ci_high}, {"fitted", p.fitted},
                      {"active_bound", p.active_bound}, {"not_determined", p.not_determined}, {"unit", p.unit}};
  j["parameters"] = params;
  Json targets = Json::object();
  for (const auto& t : s.targets) {
    Json values = Json::array();
    for (double v : t.values) values.push_back(report_value(t.name, v));
    targets[t.name] = {{"target", report_value(t.name, t.target)}, {"tolerance", report_value(t.name, t.tolerance)},
                       {"mean", report_value(t.name, t.mean)}, {"std", report_value(t.name, t.std)},
                       {"fit_mean", report_value(t.name, t.fit_mean)}, {"noise_sigma", report_value(t.name, t.noise_sigma)},
                       {"values", values}, {"met", t.met}};
  }
  j["targets"] = targets;
  j["fit_seeds"] = s.fit_seeds;
  j["verify_seeds"] = s.verify_seeds;
  j["warnings"] = s.warnings;
  return j;
}

PlotJob convergence_plot(const calib::CalibrationSummary& s) {
  ChartLine line;
  for (const auto& h : s.history)
    if (std::isfinite(h.objective)) line.points.emplace_back(h.runs_used, h.objective);
  return chart_plot_job("convergence", "calibration: objective J against triaxial runs", "triaxial runs", "J", "", {line});
}

int run_calibrate(const CalibrateOptions& o) {
  CalibrateConfig cfg = read_calibrate_config(load_json_file(o.config), o.config);
  const calib::DemTriaxialRunner runner = cfg.reuse_preparation
                                             ? calib::DemTriaxialRunner(cfg.triaxial.protocol, cfg.triaxial.micro)
                                             : calib::DemTriaxialRunner(cfg.triaxial.protocol);
  // Before any DEM step: the workers' samples side by side must fit (issue 15 finding 4).
  check_scene_memory(calib::triaxial_scene(cfg.triaxial.protocol, cfg.triaxial.micro, cfg.triaxial.seed), o.config,
                     cfg.workers);
  calib::EvalFunction fn;
  std::unique_ptr<calib::ParamSpace> space;
  try {
    space = std::make_unique<calib::ParamSpace>(cfg.parameters);
    fn = calib::make_triaxial_evaluation(*space, runner, cfg.triaxial.analysis);
  } catch (const calib::CalibInputError& e) {
    throw InputError(o.config + ": /" + e.field() + ": " + e.what());
  }
#ifdef VOIDSPAN_HAVE_MPI
  // Declared before the evaluator, so destroyed after it: the evaluator releases the
  // workers (also when the calibration throws) before MPI_Finalize.
  std::unique_ptr<calib::MpiSession> mpi;
#endif
  std::unique_ptr<calib::BatchEvaluator> evaluator;
#ifdef VOIDSPAN_HAVE_MPI
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE")) {
    int argc = 0;
    char** argv = nullptr;
    mpi = std::make_unique<calib::MpiSession>(argc, argv);
    if (mpi->rank() != 0) {
      calib::serve_mpi_requests(fn);
      return kExitOk;
    }
    evaluator = std::make_unique<calib::MpiEvaluator>(fn);
  }
#endif
  if (!evaluator) evaluator = std::make_unique<calib::LocalEvaluator>(fn, cfg.workers);
  std::unique_ptr<calib::EvalStore> store =
      o.out.empty() ? std::make_unique<calib::EvalStore>()
                    : std::make_unique<calib::EvalStore>((std::filesystem::path(o.out) / calib::kStoreFileName).string(),
                                                         o.resume ? calib::StoreMode::resume : calib::StoreMode::overwrite);
  calib::CalibrationSummary s;
  try {
    calib::Calibrator c(*space, calib::TargetSet(cfg.targets), cfg.options, *evaluator, *store);
    s = c.run();
  } catch (const calib::CalibInputError& e) {
    throw InputError(o.config + ": " + triaxial_field_pointer(e.field()) + ": " + e.what());
  }
  Json j = summary_json(s);
  j["config"] = o.config;
  if (!o.out.empty()) {
    OutputSet files;
    const PlotJob plot = convergence_plot(s);
    files.add(plot.script_name, plot.script);
    files.add("calibration_summary.json", j.dump(2) + "\n");
    files.add("resolved_config.json", cfg.resolved.dump(2) + "\n");
    files.write(o.out);
    for (const auto& w : run_plot_jobs(o.out, {plot})) std::cerr << "voidspan: warning: " << w << '\n';
  }
  if (o.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "calibration " << o.config << ": " << s.status << " after " << s.triaxial_runs << " triaxial runs\n";
    for (const auto& p : s.parameters)
      std::cout << "  " << p.name << " = " << format_number(p.value) << " [" << format_number(p.ci_low) << ", "
                << format_number(p.ci_high) << "]" << (p.active_bound ? " (on a bound)" : "")
                << (p.not_determined ? " (not determined by the targets)" : "") << '\n';
    for (const auto& t : s.targets)
      std::cout << "  " << t.name << ": target " << format_number(report_value(t.name, t.target)) << ", fresh seeds "
                << format_number(report_value(t.name, t.mean)) << " +- " << format_number(report_value(t.name, t.std))
                << (t.met ? " met" : " NOT met") << '\n';
  }
  return s.status == "met" ? kExitOk : kExitNotMet;
}

}  // namespace

void add_calibrate_command(CLI::App& app, Action& action) {
  static CalibrateOptions o;
  auto* cmd = add_run_command(app, {"calibrate", "Fit DEM micro-parameters (k_n, k_t/k_n, mu) to triaxial targets",
                                    {"JSON config of kind \"calibration\"",
                                     "output folder (evaluation store, summary, convergence plot)",
                                     "print the summary as JSON"}},
                              o.config, o.out, o.json);
  cmd->add_flag("--resume", o.resume, "replay the store in --out and continue");
  cmd->callback([&action] { action = [] { return run_calibrate(o); }; });
}

}  // namespace voidspan::cli
