// `voidspan triaxial CFG.json [--out DIR] [--json] [--threads N] [--seeds K]`: a drained
// DEM triaxial test (docs/triaxial.md). K seeds run K packings (seed, seed+1, ...) on
// parallel threads and report mean, std and the K values of every summary number.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <thread>

#include "command_options.h"
#include "calibration/errors.h"
#include "commands.h"
#include "dem_fem/def/validate_scene.h"
#include "output_files.h"
#include "scene_memory.h"
#include "triaxial_config.h"
#include "triaxial_output.h"

namespace voidspan::cli {
namespace {

struct TriaxialOptions {
  std::string config;
  std::string out;
  bool json = false;
  int threads = 0;  ///< 0 = the config's value
  int seeds = 1;
};

/// The driver's input errors carry the library field; the user sees the JSON pointer.
[[noreturn]] void rethrow_as_input(const calib::CalibInputError& e, const std::string& source) {
  const std::string what = e.what();
  const std::string msg = what.substr(std::min(what.size(), e.field().size() + 2));
  throw InputError(source + ": " + triaxial_field_pointer(e.field()) + ": " + msg);
}

int run_triaxial_command(const TriaxialOptions& o) {
  TriaxialConfig cfg = read_triaxial_config(load_json_file(o.config), o.config);
  if (o.threads > 0) cfg.protocol.threads = o.threads;
  if (o.seeds > 1 && !cfg.protocol.sample.packing_path.empty())
    throw InputError(o.config + ": /sample/packing: --seeds " + std::to_string(o.seeds) +
                     " needs independent packings; a packing file is one sample (run without --seeds)");
  const auto k = static_cast<std::size_t>(o.seeds);
  // Seeds share the cores: each test gets its share of the thread budget.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int per_run = std::max(1, cfg.protocol.threads / static_cast<int>(k));
  std::vector<calib::TriaxialResult> results(k);
  std::vector<std::exception_ptr> errors(k);
  auto job = [&](std::size_t i) {
    try {
      calib::TriaxialProtocol p = cfg.protocol;
      p.threads = per_run;
      if (!o.out.empty()) {
        std::filesystem::create_directories(o.out);
        const std::string name = k == 1 ? "consolidated.ckpt" : "consolidated_seed" + std::to_string(cfg.seed + i) + ".ckpt";
        p.checkpoint_path = (std::filesystem::path(o.out) / name).string();
        const std::string packing = k == 1 ? "consolidated_packing.txt" : "consolidated_packing_seed" + std::to_string(cfg.seed + i) + ".txt";
        p.packing_out_path = (std::filesystem::path(o.out) / packing).string();
      }
      results[i] = calib::run_triaxial(p, cfg.micro, cfg.seed + i, cfg.from_checkpoint);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  const std::size_t parallel = std::min<std::size_t>(k, cores);
  // Before any DEM step: the samples built side by side must fit (issue 15 finding 4).
  check_scene_memory(calib::triaxial_scene(cfg.protocol, cfg.micro, cfg.seed), o.config, static_cast<int>(parallel));
  for (std::size_t start = 0; start < k; start += parallel) {
    std::vector<std::thread> pool;
    for (std::size_t i = start; i < std::min(k, start + parallel); ++i) pool.emplace_back(job, i);
    for (auto& t : pool) t.join();
  }
  for (auto& e : errors) {
    if (!e) continue;
    try {
      std::rethrow_exception(e);
    } catch (const calib::CalibInputError& ce) {
      rethrow_as_input(ce, o.config);
    }
  }

  std::vector<Json> summaries;
  for (std::size_t i = 0; i < k; ++i) summaries.push_back(triaxial_summary(results[i], cfg.analysis, cfg.seed + i));
  Json summary = k == 1 ? summaries.front() : Json{{"seeds", k}, {"statistics", triaxial_seed_statistics(summaries)}, {"runs", summaries}};
  summary["config"] = o.config;
  if (!o.out.empty()) {
    OutputSet files;
    for (std::size_t i = 0; i < k; ++i)
      files.add(k == 1 ? "history.csv" : "history_seed" + std::to_string(cfg.seed + i) + ".csv", triaxial_history_csv(results[i]));
    const auto plots = triaxial_plot_jobs(results.front(), "triaxial seed " + std::to_string(cfg.seed));
    for (const auto& p : plots) files.add(p.script_name, p.script);
    files.add("summary.json", summary.dump(2) + "\n");
    files.add("resolved_config.json", cfg.resolved.dump(2) + "\n");
    files.write(o.out);
    for (const auto& w : run_plot_jobs(o.out, plots)) std::cerr << "voidspan: warning: " << w << '\n';
  }
  if (o.json) {
    std::cout << summary.dump(2) << '\n';
  } else {
    const Json& s = k == 1 ? summary : summary["statistics"];
    auto val = [&](const char* key) -> std::string {
      if (!s.contains(key)) return "n/a";
      const Json& v = k == 1 ? s[key] : s[key]["mean"];
      return v.is_number() ? format_number(v.get<double>()) : "n/a";
    };
    std::cout << "triaxial " << o.config << (k > 1 ? " (mean of " + std::to_string(k) + " seeds)" : "") << '\n'
              << "  porosity after preparation  " << val("porosity_after_preparation") << '\n'
              << "  porosity after consolidation " << val("porosity_after_consolidation") << '\n'
              << "  phi_peak " << val("phi_peak_deg") << " deg at axial strain " << val("axial_strain_at_peak") << '\n'
              << "  phi_residual " << val("phi_residual_deg") << " deg, E50 " << val("E50_Pa") << " Pa, nu "
              << val("poisson_ratio") << ", psi " << val("dilatancy_angle_deg") << " deg\n"
              << "  steps " << val("steps") << ", wall time " << val("wall_time_s") << " s\n";
    if (!o.out.empty()) std::cout << "  outputs in " << o.out << '\n';
  }
  return kExitOk;
}

}  // namespace

void add_triaxial_command(CLI::App& app, Action& action) {
  static TriaxialOptions o;
  auto* cmd = add_run_command(app, {"triaxial", "DEM drained triaxial test: REDF preparation, consolidation, shear",
                                    {"JSON config of kind \"triaxial\"",
                                     "output folder (history.csv, summary.json, plots, checkpoint)",
                                     "print the summary as JSON"}},
                              o.config, o.out, o.json);
  add_threads_option(*cmd, o.threads, "threads (shared by the seeds)");
  cmd->add_option("--seeds", o.seeds, "independent packings: mean, std and values of each output")->check(CLI::Range(1, 1000));
  cmd->callback([&action] { action = [] { return run_triaxial_command(o); }; });
}

}  // namespace voidspan::cli
