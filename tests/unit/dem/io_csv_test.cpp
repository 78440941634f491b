// CSV time series: a header naming every column with its unit, one row per append.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dem_fem/io/csv_series.h"

namespace voidspan::dem::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

TEST(IoCsv, HeaderNamesUnitsAndRowsMatchIt) {
  const fs::path path = fs::temp_directory_path() / "voidspan_io_test_series.csv";
  std::vector<Vec3d> forces{{0, 0, -1.5}, {0.25, 0, 0}};
  {
    TimeSeriesCsv csv(path.string(), {"box.zmin", "piston"});
    TimeSeriesRow row;
    row.step = 100;
    row.time_s = 1e-3;
    row.kinetic_energy_J = 0.5;
    row.contacts = 42;
    row.wall_forces_N = forces;
    csv.append(row);
    row.step = 200;
    csv.append(row);
  }
  std::ifstream in(path);
  std::string header, first, second, extra;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_FALSE(std::getline(in, extra));
  const auto cols = split(header);
  ASSERT_EQ(cols.size(), 11u + 6u);
  EXPECT_EQ(cols[0], "step");
  EXPECT_EQ(cols[1], "time_s");
  EXPECT_EQ(cols[2], "kinetic_energy_J");
  EXPECT_EQ(cols[16], "wall_piston_force_z_N");
  // Every physical column carries its unit (or is a ratio/count by name).
  for (const auto& c : cols) {
    const bool unit = c.ends_with("_J") || c.ends_with("_N") || c.ends_with("_s");
    const bool pure = c == "step" || c == "contacts" || c == "unbalanced_force_ratio" || c == "coordination_number";
    EXPECT_TRUE(unit || pure) << c;
  }
  const auto row = split(first);
  ASSERT_EQ(row.size(), cols.size());
  EXPECT_EQ(row[0], "100");
  EXPECT_EQ(row[1], "0.001");
  EXPECT_EQ(row[10], "42");
  EXPECT_EQ(row[13], "-1.5");
  EXPECT_EQ(row[14], "0.25");
  EXPECT_EQ(split(second)[0], "200");
}

TEST(IoCsv, WrongNumberOfWallForcesIsRejected) {
  const fs::path path = fs::temp_directory_path() / "voidspan_io_test_bad.csv";
  TimeSeriesCsv csv(path.string(), {"floor"});
  TimeSeriesRow row;
  EXPECT_THROW(csv.append(row), std::invalid_argument);
}

}  // namespace
}  // namespace voidspan::dem::io
