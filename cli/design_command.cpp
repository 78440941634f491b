// `voidspan design CONFIG.json`: placeholder, replaced by the design command work.
#include "commands.h"

namespace voidspan::cli {

Json resolve_design_config_json(const Json&, const std::string& source) {
  throw InputError(source + ": design configs are not supported yet by this build");
}

void add_design_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("design", "Run an analytical design");
  static std::string path;
  cmd->add_option("CONFIG", path, "JSON design config")->required();
  cmd->callback([&action] { action = [] { return kExitInput; }; });
}

}  // namespace voidspan::cli
