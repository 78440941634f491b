#include "profile_writer.h"

#include <sstream>

#include "config_reader.h"

namespace voidspan::cli {

std::string profile_csv(const analytical::Profile& p) {
  std::ostringstream out;
  out << "x_m,strain,tension_kN_per_m,horizontal_displacement_m,sag_m\n";
  for (std::size_t i = 0; i < p.x_m.size(); ++i) {
    const auto at = [i](const std::vector<double>& v) { return i < v.size() ? format_number(v[i]) : ""; };
    out << at(p.x_m) << ',' << at(p.strain) << ','
        << (i < p.tension_N_per_m.size() ? format_number(p.tension_N_per_m[i] * 1e-3) : "") << ','
        << at(p.horizontal_displacement_m) << ',' << at(p.sag_m) << '\n';
  }
  return out.str();
}

}  // namespace voidspan::cli
