// `voidspan check CONFIG.json`: validate a config of any kind, print it resolved.
#include <iostream>

#include <filesystem>

#include "commands.h"
#include "compare_config.h"
#include "scene_config.h"
#include "time_step_report.h"
#include "dem_fem/model/cpu_target.h"
#include "calibrate_config.h"
#include "triaxial_config.h"
#include "version.h"

namespace voidspan::cli {

namespace fs = std::filesystem;

// The version and what the build assumed about the CPU (a bug report then says both).
std::string version_string() { return std::string("voidspan ") + kVersion + " (" + dem::cpu_target_summary() + ")"; }

Json resolve_any_config(const Json& doc, const std::string& source) {
  auto it = doc.find("kind");
  if (it == doc.end() || !it->is_string()) {
    throw InputError(source + ": /kind: is required (\"design\" or \"scene\"), it says what the config describes");
  }
  const std::string kind = it->get<std::string>();
  if (kind == "design") return resolve_design_config_json(doc, source);
  if (kind == "scene") return resolve_scene_config_json(doc, source);
  if (kind == "triaxial") return resolve_triaxial_config_json(doc, source);
  if (kind == "calibration") return resolve_calibrate_config_json(doc, source);
  if (kind == "compare") return resolve_compare_config_json(doc, source);
  std::string msg = source + ": /kind: must be \"design\", \"scene\", \"triaxial\", \"calibration\" or \"compare\", got \"" + kind + "\"";
  if (auto hint = did_you_mean(kind, {"design", "scene", "triaxial", "calibration", "compare"})) msg += " (did you mean \"" + *hint + "\"?)";
  throw InputError(msg);
}

void add_check_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("check", "Validate a config (any kind) and print it resolved with defaults");
  static std::string path;
  cmd->add_option("CONFIG", path, "JSON config file")->required();
  cmd->callback([&action] {
    action = [] {
      const Json doc = load_json_file(path);
      const Json resolved = resolve_any_config(doc, path);
      std::cout << resolved.dump(2) << '\n';
      // A compare config's run is long: say on stderr which part sets its time step
      // (the scene is built, not run; building costs well under a second).
      if (doc.value("kind", "") == "compare") {
        CompareConfig cfg = read_compare_config(doc, path);
        const std::string scene_path = (fs::path(path).parent_path() / "scene.json").string();
        SceneConfig scfg = read_scene_config(cfg.scene_doc, scene_path);
        const dem::Simulation sim = build_scene(scfg.def, scene_path);
        // The count a gradation derives (physics.md decision 1) sets the run's cost.
        std::cerr << "voidspan check: " << cfg.c.cluster_count << " fill clusters of D "
                  << cfg.c.diameter_min_m << "-" << cfg.c.diameter_max_m << " m, "
                  << dem::particles(sim).size() << " spheres in all; " << time_step_text(sim) << '\n';
        const CompareCase& c = cfg.c;
        if (!c.circular && !c.subsoil_per_segment)  // the edges moved onto the subsoil's cells
          std::cerr << "voidspan check: the model's cavity is [" << c.cavity_left_m << ", " << c.cavity_right_m()
                    << "] m (given [" << c.given_cavity_left_m << ", " << c.given_cavity_left_m + c.given_cavity_width_m
                    << "] m; subsoil cells of " << c.subsoil_spacing_m << " m); both sides use it\n";
      }
      return kExitOk;
    };
  });
}

}  // namespace voidspan::cli
