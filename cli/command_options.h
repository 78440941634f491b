// The options the run commands share (CONFIG, --out, --json, --threads), declared in one
// place so that their names, checks and help read the same in every command.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace voidspan::cli {

/// What the shared options say in one command's --help.
struct RunOptionHelp {
  std::string config, out, json;
};

/// A run command's name, description and the help of its shared options.
struct RunCommandText {
  std::string name, description;
  RunOptionHelp help;
  std::string positional = "CONFIG";
};

/// Adds the subcommand with the config file (positional, required), --out DIR and --json.
CLI::App* add_run_command(CLI::App& app, const RunCommandText& text, std::string& config, std::string& out,
                          bool& json);

/// --threads N, checked against the engine's bound (dem::kMaxThreads).
void add_threads_option(CLI::App& cmd, int& threads, const std::string& help);

}  // namespace voidspan::cli
