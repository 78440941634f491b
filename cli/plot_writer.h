// Plots through gnuplot, run as a subprocess on generated scripts.
//
// Each plot is a self-contained script written next to the data (so a user can
// restyle and re-run it with `gnuplot NAME.gp` in the output folder). The images are
// rendered into a private staging folder and renamed into place, so a failed or
// missing gnuplot never leaves a half-written image; it only produces a warning.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace voidspan::cli {

struct PlotJob {
  std::string script_name;           ///< e.g. "profile_briancon_villard.gp"
  std::string script;                ///< gnuplot source
  std::vector<std::string> outputs;  ///< images it writes (svg + png)
};

/// One curve: a profile CSV with the columns written by profile_csv().
struct ProfileSeries {
  std::string csv_name;
  std::string label;  ///< legend entry (the legend is shown for several series)
};

/// Four panels (strain, tension, horizontal displacement, sag), one curve per series;
/// dashed lines mark the cavity edges. Labels must not contain spaces.
PlotJob profile_plot_job(const std::string& stem, const std::vector<ProfileSeries>& series,
                         const std::string& title, double cavity_width_m);

struct ChartLine {
  std::string label;   ///< legend entry ("" when only one line)
  double colour = 0;   ///< value of the second sweep parameter (colour scale)
  std::vector<std::pair<double, double>> points;
};

/// Lines of one output against the first sweep parameter, one line per value of the
/// second one (coloured by that value; a legend only while it stays readable).
PlotJob chart_plot_job(const std::string& stem, const std::string& title, const std::string& x_label,
                       const std::string& y_label, const std::string& colour_label,
                       const std::vector<ChartLine>& lines);

/// Runs every job with the scripts already written in `dir`. Returns warnings; empty
/// means every image was written. Honours $VOIDSPAN_GNUPLOT (path of the program).
std::vector<std::string> run_plot_jobs(const std::filesystem::path& dir, const std::vector<PlotJob>& jobs);

}  // namespace voidspan::cli
