// voidspan: one program, subcommands design | simulate | check.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.h"

int main(int argc, char** argv) {
  using namespace voidspan::cli;
  CLI::App app{"voidspan: design and check geosynthetic-reinforced embankments over sinkholes\n"
               "(analytical design methods, DEM calibration, FEM-DEM simulation).",
               "voidspan"};
  app.set_version_flag("--version", version_string());
  app.require_subcommand(1);

  Action action;
  add_design_command(app, action);
  add_simulate_command(app, action);
  add_check_command(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitInput;
  }
  try {
    return action ? action() : kExitInput;
  } catch (const InputError& e) {
    std::cerr << "voidspan: invalid input\n" << e.what();
    if (std::string(e.what()).back() != '\n') std::cerr << '\n';
    return kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "voidspan: error: " << e.what() << '\n';
    return kExitRuntime;
  }
}
