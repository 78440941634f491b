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

/// The config file (positional, required; named `positional`), --out DIR and --json.
void add_run_options(CLI::App& cmd, std::string& config, std::string& out, bool& json, const RunOptionHelp& help,
                     const std::string& positional = "CONFIG");

/// --threads N, checked against the engine's bound (dem::kMaxThreads).
void add_threads_option(CLI::App& cmd, int& threads, const std::string& help);

}  // namespace voidspan::cli
