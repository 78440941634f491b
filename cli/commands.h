// Subcommand registration. Each subcommand lives in its own file and adds itself to
// the CLI11 app; main() only dispatches and maps exceptions to exit codes.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "config_reader.h"

namespace voidspan::cli {

/// Exit codes of the program (architecture.md): 0 ok, 1 runtime failure, 2 invalid input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitInput = 2;

/// A subcommand's action; returns the exit code. InputError -> 2, other exceptions -> 1.
using Action = std::function<int()>;

void add_design_command(CLI::App& app, Action& action);
void add_simulate_command(CLI::App& app, Action& action);
void add_check_command(CLI::App& app, Action& action);
void add_compare_command(CLI::App& app, Action& action);

/// Validates a config of any kind and returns it resolved with defaults.
/// Dispatches on the top-level "kind" key.
Json resolve_any_config(const Json& doc, const std::string& source);

/// Per-kind resolvers used by `check` (each throws InputError with all errors).
Json resolve_design_config_json(const Json& doc, const std::string& source);
Json resolve_scene_config_json(const Json& doc, const std::string& source);
Json resolve_compare_config_json(const Json& doc, const std::string& source);

std::string version_string();

}  // namespace voidspan::cli
