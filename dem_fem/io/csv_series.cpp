#include "dem_fem/io/csv_series.h"

#include <charconv>
#include <stdexcept>

namespace voidspan::dem::io {

namespace {
void put(std::ofstream& os, double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  os << ',';
  os.write(buf, res.ptr - buf);
}
}  // namespace

std::vector<std::string> TimeSeriesCsv::header(const std::vector<std::string>& wall_names, bool sheet_columns,
                                               bool stage_column) {
  std::vector<std::string> cols = {"step", "time_s", "kinetic_energy_J", "elastic_energy_J",
                                   "friction_dissipation_J", "damping_dissipation_J", "gravity_work_J",
                                   "wall_work_J", "unbalanced_force_ratio", "coordination_number",
                                   "contacts"};
  for (const auto& w : wall_names)
    for (const char* axis : {"x", "y", "z"}) cols.push_back("wall_" + w + "_force_" + axis + "_N");
  if (sheet_columns)
    for (const char* c : kSheetColumns) cols.push_back(c);
  if (stage_column) cols.push_back("stage");
  return cols;
}

TimeSeriesCsv::TimeSeriesCsv(const std::string& path, std::vector<std::string> wall_names, bool sheet_columns,
                             bool stage_column)
    : path_(path), walls_(std::move(wall_names)), sheets_(sheet_columns), stage_(stage_column),
      out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + path + " (check the output directory)");
  const auto cols = header(walls_, sheets_, stage_);
  for (std::size_t i = 0; i < cols.size(); ++i) out_ << (i ? "," : "") << cols[i];
  out_ << '\n';
  out_.flush();
}

void TimeSeriesCsv::append(const TimeSeriesRow& r) {
  if (r.wall_forces_N.size() != walls_.size())
    throw std::invalid_argument("time series " + path_ + ": " + std::to_string(r.wall_forces_N.size()) +
                                " wall forces for " + std::to_string(walls_.size()) + " walls");
  out_ << r.step;
  for (double v : {r.time_s, r.kinetic_energy_J, r.elastic_energy_J, r.friction_dissipation_J,
                   r.damping_dissipation_J, r.gravity_work_J, r.wall_work_J, r.unbalanced_force_ratio,
                   r.coordination_number})
    put(out_, v);
  out_ << ',' << r.contacts;
  for (const auto& f : r.wall_forces_N)
    for (double c : f) put(out_, c);
  if (sheets_) {
    for (std::size_t k = 0; k + 1 < r.sheet.size(); ++k) put(out_, r.sheet[k]);
    out_ << ',' << static_cast<std::int64_t>(r.sheet.back());
  }
  if (stage_) out_ << ',' << r.stage;  // [a-z0-9_]+: no quoting needed
  out_ << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_ + " failed (disk full?)");
}

}  // namespace voidspan::dem::io
