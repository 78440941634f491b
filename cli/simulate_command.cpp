// `voidspan simulate SCENE.json`: placeholder until the DEM engine lands (issue 3).
#include "commands.h"

namespace voidspan::cli {

Json resolve_scene_config_json(const Json&, const std::string& source) {
  throw InputError(source + ": /kind: \"scene\" configs are not supported yet by this build");
}

void add_simulate_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("simulate", "Run a DEM / FEM-DEM scene");
  static std::string path;
  cmd->add_option("SCENE", path, "JSON scene file")->required();
  cmd->callback([&action] {
    action = [] {
      throw InputError(path + ": the simulate command is not available in this build yet");
      return kExitInput;
    };
  });
}

}  // namespace voidspan::cli
