#include "command_options.h"

#include "dem_fem/def/validate_scene.h"

namespace voidspan::cli {

void add_run_options(CLI::App& cmd, std::string& config, std::string& out, bool& json, const RunOptionHelp& help,
                     const std::string& positional) {
  cmd.add_option(positional, config, help.config)->required();
  cmd.add_option("--out", out, help.out)->type_name("DIR");
  cmd.add_flag("--json", json, help.json);
}

void add_threads_option(CLI::App& cmd, int& threads, const std::string& help) {
  cmd.add_option("--threads", threads, help)->check(CLI::Range(1, dem::kMaxThreads));
}

}  // namespace voidspan::cli
