// voidspan: one program, subcommands design | simulate | check | triaxial | calibrate | compare.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.h"
#include "calibrate_config.h"
#include "triaxial_config.h"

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
  add_triaxial_command(app, action);
  add_calibrate_command(app, action);
  add_compare_command(app, action);
  // After the subcommands: CLI11 copies the footer into subcommands created later.
  app.footer(
      "\nCommands:\n"
      "  design CONFIG.json [--out DIR] [--json] [--sweep PARAM=LO:HI:N ...]\n"
      "      analytical design of the geosynthetic sheet (Briancon-Villard, fixed ends, Giroud,\n"
      "      BS 8006, RAFAEL-style inverse design, or all); see: voidspan design --help\n"
      "  check CONFIG.json   validate a config of any kind and print it with defaults filled in\n"
      "  simulate SCENE.json FEM-DEM simulation of a scene\n"
      "  triaxial CONFIG.json [--out DIR] [--json] [--threads N] [--seeds K]\n"
      "      DEM drained triaxial test (REDF preparation, consolidation, shear); docs/triaxial.md\n"
      "  calibrate CONFIG.json [--out DIR] [--json] [--resume]\n"
      "      fit k_n, k_t/k_n, mu to triaxial targets (mpirun -n R voidspan calibrate ... spreads the runs)\n"
      "  compare CONFIG.json [--out DIR] [--json] [--threads N]\n"
      "      the analytical design and the FEM-DEM model of one case side by side; docs/compare.md\n"
      "Configs are strict JSON: unknown keys, wrong types and out-of-range values are reported\n"
      "together, each with its JSON pointer. See README.md and docs/config-design.md.\n"
      "Exit codes: 0 success, 1 runtime failure, 2 invalid input, 3 calibration targets not met.");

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
