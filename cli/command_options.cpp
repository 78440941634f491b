#include "command_options.h"

#include "dem_fem/def/validate_scene.h"

namespace voidspan::cli {

CLI::App* add_run_command(CLI::App& app, const RunCommandText& text, std::string& config, std::string& out,
                          bool& json) {
  CLI::App* cmd = app.add_subcommand(text.name, text.description);
  cmd->add_option(text.positional, config, text.help.config)->required();
  cmd->add_option("--out", out, text.help.out)->type_name("DIR");
  cmd->add_flag("--json", json, text.help.json);
  return cmd;
}

void add_threads_option(CLI::App& cmd, int& threads, const std::string& help) {
  cmd.add_option("--threads", threads, help)->check(CLI::Range(1, dem::kMaxThreads));
}

}  // namespace voidspan::cli
