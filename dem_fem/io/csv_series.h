// CSV time series of a run's global quantities: one row per output interval, the
// header names every column with its unit, and every row is flushed so a running
// job can be plotted (gnuplot, pandas) while it goes.
#pragma once

#include <array>
#include <cstdint>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem::io {

/// Energies are cumulative since the start of the run; dissipations are positive.
struct TimeSeriesRow {
  std::int64_t step = 0;
  double time_s = 0;
  double kinetic_energy_J = 0;
  double elastic_energy_J = 0;          ///< stored in contact springs
  double friction_dissipation_J = 0;
  double damping_dissipation_J = 0;     ///< viscous + local damping
  double gravity_work_J = 0;
  double wall_work_J = 0;               ///< done by moving walls on the particles
  double unbalanced_force_ratio = 0;
  double coordination_number = 0;       ///< 2 N_c / N_bodies
  std::int64_t contacts = 0;            ///< particle-particle
  std::span<const Vec3d> wall_forces_N;  ///< one per wall, in the order given at construction
  /// Scenes with sheets only (columns "sheet_*", kSheetColumns): kinetic, elastic,
  /// dissipation, work of loads, contact elastic, contact friction [J], contacts.
  std::array<double, 7> sheet{};
  /// Staged scenes only (the last column, "stage"): the running stage's name.
  std::string stage;
};
inline constexpr const char* kSheetColumns[7] = {
    "sheet_kinetic_energy_J",  "sheet_elastic_energy_J",          "sheet_dissipation_J", "sheet_load_work_J",
    "sheet_contact_elastic_J", "sheet_contact_friction_J", "sheet_contacts"};

class TimeSeriesCsv {
 public:
  /// Creates (truncates) `path` and writes the header.
  TimeSeriesCsv(const std::string& path, std::vector<std::string> wall_names, bool sheet_columns = false,
                bool stage_column = false);
  void append(const TimeSeriesRow& row);
  static std::vector<std::string> header(const std::vector<std::string>& wall_names, bool sheet_columns = false,
                                         bool stage_column = false);

 private:
  std::string path_;
  std::vector<std::string> walls_;
  bool sheets_ = false;
  bool stage_ = false;
  std::ofstream out_;
};

}  // namespace voidspan::dem::io
