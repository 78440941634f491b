// The "calibration" config (docs/triaxial.md §Calibration): the triaxial protocol of a
// "triaxial" config (its material gives the density and the values of parameters that
// are not fitted), the parameters to fit with bounds, the targets, the budget.
#pragma once

#include <string>

#include "calibration/calibrator.h"
#include "calibration/param_space.h"
#include "calibration/targets.h"
#include "triaxial_config.h"

namespace voidspan::cli {

struct CalibrateConfig {
  TriaxialConfig triaxial;
  std::vector<calib::ParamDef> parameters;
  std::vector<calib::TargetDef> targets;
  calib::CalibratorOptions options;
  int workers = 1;  ///< local threads, one triaxial each
  /// Prepare each seed once with the material's values and reshear it at every theta.
  bool reuse_preparation = false;
  Json resolved;
};

CalibrateConfig read_calibrate_config(const Json& doc, const std::string& source);
Json resolve_calibrate_config_json(const Json& doc, const std::string& source);
void add_calibrate_command(CLI::App& app, Action& action);

}  // namespace voidspan::cli
