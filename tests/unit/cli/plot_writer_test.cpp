// The plot jobs of one output folder run in one gnuplot, one script after the other:
// each must start from gnuplot's defaults. A profile plot (comma-separated CSV) before
// a chart (inline whitespace data) once made the chart read no point ("x range is
// invalid"), so every compare run lost its stress PNGs.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstdlib>
#include <fstream>

#include <unistd.h>

#include "plot_writer.h"

namespace voidspan::cli {
namespace {

namespace fs = std::filesystem;

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

TEST(PlotWriter, ScriptsAfterAProfilePlotStillReadTheirData) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = fs::temp_directory_path() / ("voidspan_plot_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "p.csv");
    csv << "x_m,strain,tension_kN_per_m,horizontal_displacement_m,sag_m\n-1,0.01,1,0.001,0\n0,0.02,2,0,0.1\n1,0.01,1,-0.001,0\n";
  }
  const std::vector<PlotJob> jobs = {
      profile_plot_job("profiles", {{"p.csv", "numerical"}}, "test", 1.0),
      chart_plot_job("chart", "test", "x", "y", "series", {{"a", 0, {{-1, 1}, {0, 2}, {1, 1}}}, {"b", 1, {{-1, 2}, {1, 3}}}})};
  for (const auto& j : jobs) std::ofstream(dir / j.script_name) << j.script;
  const auto warnings = run_plot_jobs(dir, jobs);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  for (const auto& j : jobs)
    for (const auto& image : j.outputs) EXPECT_TRUE(fs::exists(dir / image)) << image;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace voidspan::cli
