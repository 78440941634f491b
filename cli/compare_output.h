// The comparison's outputs: the numerical quantities from the extracted profile, the
// differences against the analytical design, sheet_profile.csv, the overlay plots and
// report.md (docs/compare.md).
#pragma once

#include <string>
#include <vector>

#include "analytical/design.h"
#include "compare_config.h"
#include "compare_fill.h"
#include "compare_run.h"
#include "config_reader.h"
#include "plot_writer.h"
#include "sheet_profile.h"

namespace voidspan::cli {

/// Everything measured on the model besides the profile.
struct NumericalExtras {
  double surface_settlement_m = 0;
  double expansion_coefficient = 0;  ///< NaN until the Delaunay strain is available
  std::string expansion_note;
  double fill_height_m = 0, porosity = 0;  ///< as deposited, the whole layer (estimates, see docs/compare.md)
  FillPorosity fill;                       ///< in the control volume, at the collapse's start
  FillSearch fill_search;                  ///< how the deposition friction was found (ran = false: given)
  std::string fill_warning;                ///< fill_porosity_warning, "" when within the tolerance
  double preparation_wall_s = 0;           ///< the search's columns and the stages before the collapse
  double dt_s = 0, sheet_mass_scaling = 1;
  std::size_t particles = 0, clusters = 0;
};

/// The "numerical" object: the quantities named like the design's keys, in its units.
Json numerical_json(const CompareCase& c, const SheetProfile& p, const CompareRun& run, const NumericalExtras& x);

/// {key: {analytical, numerical, absolute, relative}} for every key both sides have
/// (absolute = numerical - analytical, relative = absolute / |analytical|).
Json differences_json(const Json& analytical, const Json& numerical);

/// sheet_profile.csv: x from the sheet's left end and from the cavity centre, sag,
/// horizontal displacement, strain, tension (kN/m), stresses on each face (kPa).
std::string sheet_profile_csv(const CompareCase& c, const SheetProfile& p);
/// The numerical profile in the columns of profile_csv (x from the cavity centre), for
/// the overlay with the analytical profile (plot_writer's profile_plot_job).
std::string numerical_profile_csv(const CompareCase& c, const SheetProfile& p);

/// The stress charts: normal and shear stress on each face along the sheet, with
/// gamma H, q (Terzaghi) and gamma H tan(delta) of the analytical method.
std::vector<PlotJob> stress_plot_jobs(const CompareCase& c, const SheetProfile& p, const analytical::DesignResult& r);

std::string compare_report_md(const CompareConfig& cfg, const std::string& source, const Json& analytical,
                              const Json& numerical, const Json& differences, const std::vector<std::string>& files);

}  // namespace voidspan::cli
