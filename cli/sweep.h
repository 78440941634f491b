// Design charts: `--sweep PARAM=LO:HI:N` over dotted config paths.
//
// Every grid point goes through the same path as a single design: the resolved
// config JSON is modified at PARAM and read again by read_design_config(), so a
// sweep can never bypass a validation rule or a unit conversion. (Measured: the
// re-read costs far less than the design itself.)
#pragma once

#include <string>
#include <vector>

#include "analytical/design.h"
#include "config_reader.h"
#include "plot_writer.h"

namespace voidspan::cli {

struct SweepAxis {
  std::string param;    ///< dotted path as typed, e.g. "cavity.width_m"
  std::string pointer;  ///< "/cavity/width_m"
  std::vector<double> values;
};

/// Parses "PARAM=LO:HI:N" (N evenly spaced values, ends included). Throws InputError.
SweepAxis parse_sweep_axis(const std::string& spec);

/// One design of the grid (one per method for method "all").
struct SweepRow {
  std::vector<std::size_t> index;  ///< position on each axis
  analytical::Method method{};
  analytical::Status status{};
  analytical::Regime left_regime{}, right_regime{};
  bool checks_passed = true;
  std::vector<double> values;  ///< numeric columns, in sweep_numeric_columns() order
};

struct SweepResult {
  std::vector<SweepAxis> axes;
  std::vector<SweepRow> rows;
  std::size_t points = 0;
  double seconds = 0;  ///< wall time of the evaluation
};

/// Evaluates the grid. Throws InputError naming PARAM (with a did-you-mean) when it is
/// not a field of the config, or naming the grid point when a value is invalid.
SweepResult run_sweep(const Json& resolved, const std::vector<SweepAxis>& axes);

/// Names of the numeric columns of sweep.csv (the chart keys).
const std::vector<std::string>& sweep_numeric_columns();
/// Charted when no --chart is given.
const std::vector<std::string>& default_chart_keys();
/// Throws InputError (with did-you-mean) for a key that is not a numeric column.
void check_chart_keys(const std::vector<std::string>& keys);

std::string sweep_csv(const SweepResult& s);
/// One chart per key (and per method when several ran); needs 1 or 2 axes.
std::vector<PlotJob> sweep_chart_jobs(const SweepResult& s, const std::vector<std::string>& keys,
                                      const std::string& title);

}  // namespace voidspan::cli
