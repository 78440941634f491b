#include "dem_fem/sheet/fibre_families.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "dem_fem/sheet/sheet_error.h"

namespace voidspan::dem {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Two orientations closer than this (modulo 180 deg) are the same fibre direction.
constexpr double kSameOrientationDeg = 1e-9;

double radians(double deg) { return deg * (std::numbers::pi / 180.0); }

/// theta modulo 180 in [0, 180).
double orientation_mod_180(double deg) {
  double t = std::fmod(deg, 180.0);
  if (t < 0.0) t += 180.0;
  if (t >= 180.0) t -= 180.0;  // fmod of a tiny negative number rounds to 180
  return t;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// Distance of two orientations on the 180 deg circle.
double orientation_distance(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 180.0 - d);
}

std::vector<double> group_orientations(const FibreGroupDef& g, const std::string& f) {
  std::vector<double> t;
  if (!g.orientations_deg.empty()) {
    for (std::size_t k = 0; k < g.orientations_deg.size(); ++k) {
      const double deg = g.orientations_deg[k];
      if (!std::isfinite(deg)) throw SheetError(f + ".orientations_deg[" + std::to_string(k) + "]", "must be finite");
      const double m = orientation_mod_180(deg);
      for (std::size_t j = 0; j < t.size(); ++j)
        if (orientation_distance(m, t[j]) < kSameOrientationDeg)
          throw SheetError(f + ".orientations_deg[" + std::to_string(k) + "]",
                           num(deg) + " deg duplicates orientations_deg[" + std::to_string(j) +
                               "] = " + num(g.orientations_deg[j]) +
                               " deg: orientations are taken modulo 180 deg (N directions spread over 360 deg "
                               "give only N/2 orientations, each counted twice)");
      t.push_back(m);
    }
    return t;
  }
  if (g.count < 1) throw SheetError(f + ".count", std::to_string(g.count) + ": must be >= 1");
  if (!std::isfinite(g.start_deg)) throw SheetError(f + ".start_deg", "must be finite");
  for (int k = 0; k < g.count; ++k) t.push_back(orientation_mod_180(g.start_deg + 180.0 * k / g.count));
  return t;
}

/// sum_k cos^4(theta_k - theta_0): the plane-strain stiffness of unit families along
/// the first orientation. Exactly 3N/8 for N >= 3 equally spaced orientations (the
/// closed form is used then, so J_f = J / (3N/8) holds to the last bit).
double plane_strain_sum(const FibreGroupDef& g, const std::vector<double>& t) {
  if (g.orientations_deg.empty()) return g.count >= 3 ? 3.0 * g.count / 8.0 : 1.0;
  double s = 0.0;
  for (double th : t) s += std::pow(std::cos(radians(th - t[0])), 4);
  return s;
}

double positive_optional(const std::optional<double>& v, const std::string& f) {
  if (!v) return kInf;
  if (!(*v > 0.0) || !std::isfinite(*v)) throw SheetError(f, num(*v) + ": must be > 0 and finite");
  return *v;
}

}  // namespace

std::vector<FibreFamily> resolve_fibre_families(const std::vector<FibreGroupDef>& groups, const std::string& context) {
  if (groups.empty()) throw SheetError(context, "a sheet needs at least one fibre group");
  std::vector<FibreFamily> out;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const FibreGroupDef& g = groups[gi];
    const std::string f = context + "[" + std::to_string(gi) + "]";
    if (!(g.stiffness_N_per_m > 0.0) || !std::isfinite(g.stiffness_N_per_m))
      throw SheetError(f + ".stiffness_N_per_m", num(g.stiffness_N_per_m) + ": must be > 0 and finite [N/m]");
    if (!(g.compression_ratio >= 0.0 && g.compression_ratio <= 1.0))
      throw SheetError(f + ".compression_ratio", num(g.compression_ratio) +
                                                     ": must be in [0, 1] (J_c = ratio J_f; fibres are not stiffer "
                                                     "in compression, and the time-step bound assumes it)");
    const double strength = positive_optional(g.strength_N_per_m, f + ".strength_N_per_m");
    const double strain = positive_optional(g.strain_at_break, f + ".strain_at_break");
    const std::vector<double> t = group_orientations(g, f);
    const double jf = g.meaning == StiffnessMeaning::plane_strain ? g.stiffness_N_per_m / plane_strain_sum(g, t)
                                                                  : g.stiffness_N_per_m;
    for (double th : t) {
      FibreFamily fam;
      fam.orientation_deg = th;
      fam.stiffness_N_per_m = jf;
      fam.compression_stiffness_N_per_m = g.compression_ratio * jf;
      fam.strength_N_per_m = strength;
      fam.strain_at_break = strain;
      fam.group = static_cast<int>(gi);
      out.push_back(fam);
    }
  }
  return out;
}

double plane_strain_stiffness(const std::vector<FibreFamily>& families, double phi_deg) {
  double s = 0.0;
  for (const FibreFamily& f : families)
    s += f.stiffness_N_per_m * std::pow(std::cos(radians(f.orientation_deg - phi_deg)), 4);
  return s;
}

}  // namespace voidspan::dem
