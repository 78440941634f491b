// Files of `voidspan triaxial`: history.csv, summary.json, the q and volumetric plots.
#pragma once

#include <string>
#include <vector>

#include "calibration/triaxial_dem.h"
#include "config_reader.h"
#include "output_files.h"
#include "plot_writer.h"

namespace voidspan::cli {

/// Every TriaxialRow column, units in the header.
std::string triaxial_history_csv(const calib::TriaxialResult& r);
/// The summary of one test (analysis of its history plus the preparation facts).
Json triaxial_summary(const calib::TriaxialResult& r, const calib::TriaxialAnalysisOptions& opt, std::uint64_t seed);
/// Mean, std and values of each numeric summary entry over several seeds.
Json triaxial_seed_statistics(const std::vector<Json>& summaries);
/// q(eps_a) and eps_v(eps_a) plot jobs, "<stem>q_axial" and "<stem>volumetric_axial".
std::vector<PlotJob> triaxial_plot_jobs(const calib::TriaxialResult& r, const std::string& title);

}  // namespace voidspan::cli
