#include "compare_fill.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "calibration/bracket_search.h"
#include "calibration/control_volume.h"
#include "scene_config.h"
#include "sheet_profile.h"

namespace voidspan::cli {
namespace {

constexpr std::int32_t kFill = 0;  // the fill's material index in the derived scene

std::string fmt(double v, int digits = 4) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

/// No outputs, no contact forces: the column is measured at its end only.
class QuietObserver final : public dem::Observer {
 public:
  bool needs_contact_forces(const dem::Simulation&, std::int64_t) const override { return false; }
};

/// The column's length: column_length_m moved to the nearest cell boundary of the
/// subsoil lattice under it, plus the lattice's clearance from the walls (its first
/// column's offset from x = 0), so that the bed reaches the right wall as it reaches the
/// left one and no fill body falls through a gap.
double column_length(const CompareConfig& cfg) {
  const CompareCase& c = cfg.c;
  const double l = c.column_length_m;
  if (l >= c.length_m) return c.length_m;
  double clearance = 0;
  for (const Json& src : cfg.scene_doc["sources"])
    if (src.value("kind", "") == "lattice") {
      const double s = src["spacing_m"].get<double>(), lo = src["origin_m"][0].get<double>() - 0.5 * s;
      if (lo < 0.5 * s) clearance = lo;  // the lattice at the left wall
    }
  for (const Json& src : cfg.scene_doc["sources"]) {
    if (src.value("kind", "") != "lattice") continue;
    const double s = src["spacing_m"].get<double>(), lo = src["origin_m"][0].get<double>() - 0.5 * s;
    const auto n = src["counts"][0].get<long long>();
    if (l < lo || l > lo + static_cast<double>(n) * s) continue;
    const long long k = std::clamp<long long>(std::llround((l - lo) / s), 1, n);
    return std::min(c.length_m, lo + static_cast<double>(k) * s + clearance);
  }
  return l;
}

/// The column's scene: the derived scene cut to column_length(), the fill on the subsoil
/// bed (its springs included), with the sheet cut to the column when column_needs_sheet,
/// the deposition and equilibrium stages only.
Json column_scene(const CompareConfig& cfg, double mu_g, double dt_s) {
  const CompareCase& c = cfg.c;
  const Json& sc = cfg.scene_doc;
  const double l = column_length(cfg);
  Json col = sc;
  for (const char* k : {"restart_from", "start_stage"}) col.erase(k);
  if (column_needs_sheet(cfg) && sc.contains("sheets")) {
    Json sheets = Json::array();
    for (Json sh : sc["sheets"]) {
      Json& mesh = sh["mesh"];
      const double x0 = mesh["origin_m"][0].get<double>(), len = std::min(mesh["size_m"][0].get<double>(), l - x0);
      if (len < mesh["element_size_m"].get<double>()) continue;  // the sheet lies beyond the column
      mesh["size_m"][0] = len;
      sheets.push_back(std::move(sh));
    }
    col["sheets"] = std::move(sheets);
  } else {
    col.erase("sheets");
  }
  col["description"] = "porosity search column of the compare fill (" + fmt(l) + " m of the box)";
  col["sources"] = Json::array();
  for (std::size_t k = 0; k < sc["sources"].size(); ++k) {
    Json src = sc["sources"][k];
    if (k == cfg.fill_source) {
      src["count"] = std::max<long long>(1, std::llround(static_cast<double>(c.cluster_count) * l / c.length_m));
      src["box_max_m"][0] = l - src["box_min_m"][0].get<double>();
    } else if (src.value("kind", "") == "lattice") {  // the subsoil: the columns whose spheres lie within l
      const double x0 = src["origin_m"][0].get<double>(), s = src["spacing_m"].get<double>();
      const auto fit = static_cast<long long>(std::floor((l - x0) / s + 0.5));  // the cells left of l
      const long long nx = std::min(src["counts"][0].get<long long>(), fit);
      if (nx < 1) continue;
      src["counts"][0] = nx;
    }
    col["sources"].push_back(src);
  }
  for (Json& w : col["walls"])
    if (w["name"] == "right") w["point_m"][0] = l;
  Json stages = Json::array({sc["stages"][0], sc["stages"][1]});
  stages[0]["actions"][0]["friction_coefficient"] = mu_g;
  if (!col.contains("sheets"))  // the sheet's own damping has no sheet to damp here
    for (Json& st : stages) st["damping"].erase("sheet_local_alpha");
  col["stages"] = stages;
  col["time_step"] = {{"dt_s", dt_s}};  // the scene's: the same deposition dynamics
  col["output"] = {{"energy_ledger", false}};
  return col;
}

FillTrial run_column(const CompareConfig& cfg, const std::string& base_dir, double mu_g, double dt_s,
                     long long& clusters) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string path = (std::filesystem::path(base_dir) / "fill_column.json").string();
  const SceneConfig col = read_scene_config(column_scene(cfg, mu_g, dt_s), path);
  dem::Simulation sim = build_scene(col.def, path);
  QuietObserver quiet;
  FillTrial t;
  t.friction = mu_g;
  try {
    for (const auto& s : dem::run_stages(sim, col.def, quiet)) t.steps += s.steps;
  } catch (const dem::SimulationFailure& e) {
    const bool sheet = column_needs_sheet(cfg);
    throw std::runtime_error("the porosity search's column (deposition friction " + fmt(mu_g) + ", " +
                             (sheet ? "with" : "without") + " the sheet) failed: " + e.what() +
                             (sheet ? "" : "; if the fill fell through the subsoil bed, set /numerical/fill_porosity/column_sheet to true") +
                             "; or give /numerical/deposition/friction_coefficient a number to skip the search");
  }
  clusters = static_cast<long long>(dem::clusters(sim).size());
  t.porosity = measure_fill_porosity(sim, cfg.c, column_length(cfg)).porosity;
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!std::isfinite(t.porosity))
    throw InputError("/numerical/fill_porosity/inset_D: the control volume of the search column is empty (inset " +
                     fmt(cfg.c.fill_inset_D) + " D_max from the walls, the bed and the surface); lower it");
  return t;
}

std::string list_trials(const std::vector<FillTrial>& trials) {
  std::ostringstream o;
  for (const auto& t : trials) o << (&t == &trials.front() ? "" : ", ") << "n(" << fmt(t.friction) << ") = " << fmt(t.porosity);
  return o.str();
}

}  // namespace

double bed_gap_m(const CompareConfig& cfg) {
  double gap = 0;
  for (const Json& src : cfg.scene_doc["sources"]) {
    if (src.value("kind", "") != "lattice") continue;
    const double s = src["spacing_m"].get<double>(), r = 0.5 * src["diameter_m"].get<double>();
    gap = std::max(gap, std::sqrt(2.0) * s - 2 * r);  // the hole between four spheres of a square cell
    // The hole between two neighbours and a wall at distance w from their centres: the
    // sphere of radius q touching the wall and both, (s/2)^2 + (w - q)^2 = (r + q)^2.
    for (std::size_t a = 0; a < 2; ++a) {
      const double w = src["origin_m"][a].get<double>();
      gap = std::max(gap, 2 * (0.25 * s * s + w * w - r * r) / (2 * (w + r)));
    }
  }
  return gap;
}

bool column_needs_sheet(const CompareConfig& cfg) {
  switch (cfg.c.column_sheet) {
    case CompareCase::ColumnSheet::always: return true;
    case CompareCase::ColumnSheet::never: return false;
    case CompareCase::ColumnSheet::when_needed: break;
  }
  return cfg.c.diameter_min_m <= bed_gap_m(cfg);
}

double fill_surface_m(const std::map<std::int64_t, dem::Vec3d>& bodies, const CompareCase& c, double length_m) {
  const auto bins = static_cast<std::size_t>(std::max(1.0, std::floor(length_m / c.profile_bin_m)));
  std::vector<double> top(bins, -1e300);
  for (const auto& [id, r] : bodies) {
    const auto b = std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, r[0] / length_m * static_cast<double>(bins))));
    top[b] = std::max(top[b], r[2]);
  }
  double sum = 0, n = 0;
  for (double t : top)
    if (t > -1e299) sum += t, n += 1;
  return n > 0 ? sum / n + 0.125 * (c.diameter_min_m + c.diameter_max_m) : std::nan("");
}

FillPorosity measure_fill_porosity(const dem::Simulation& sim, const CompareCase& c, double length_m) {
  FillPorosity f;
  f.surface_m = fill_surface_m(body_positions(sim, kFill), c, length_m);
  const double inset = c.fill_inset_D * c.diameter_max_m;
  f.box.lo = {inset, inset, 0.5 * c.sheet_thickness_m + inset};
  f.box.hi = {length_m - inset, c.width_m - inset, f.surface_m - inset};
  for (std::size_t a = 0; a < 3; ++a)
    if (!(f.box.hi[a] > f.box.lo[a])) {
      f.porosity = std::nan("");
      return f;
    }
  f.porosity = calib::box_porosity(sim, c.grain_density_kg_per_m3, f.box, kFill);
  return f;
}

std::string fill_porosity_definition(const CompareCase& c) {
  return "1 - V_s/V in the box inset by " + fmt(c.fill_inset_D) + " D_max (" + fmt(c.fill_inset_D * c.diameter_max_m) +
         " m) from the four walls, from the sheet's upper face and from the free surface (the mean over profile_bin_m "
         "bins of the highest cluster centre + D_mean/4), V_s the exact union volume of the fill's clusters inside it, "
         "at the collapse's start";
}

FillSearch search_deposition_friction(const CompareConfig& cfg, const std::string& base_dir, double dt_s) {
  const CompareCase& c = cfg.c;
  const auto t0 = std::chrono::steady_clock::now();
  FillSearch s;
  s.ran = true;
  s.column_length_m = column_length(cfg);
  s.column_sheet = column_needs_sheet(cfg);
  s.bed_gap_m = bed_gap_m(cfg);
  // A column is accepted within half the tolerance: the other half is left to the
  // scene's difference from it (its sheet on the bed, its own noise).
  const double target = c.porosity, tol = 0.5 * c.porosity_tolerance;
  const auto trial = [&](double mu_g) {
    s.trials.push_back(run_column(cfg, base_dir, mu_g, dt_s, s.column_clusters));
    return s.trials.back().porosity - target;
  };
  const auto finish = [&](double mu_g, bool met) {
    s.friction = mu_g;
    s.met = met;
    s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  };
  // The loosest end first, then a tenth of it: the frictionless column, much the
  // slowest (it creeps long before its unbalanced-force ratio falls), only when the
  // target lies below n(mu/10) and so needs it as the bracket's end and n_min.
  const double fb = trial(c.mu);
  if (std::abs(fb) <= tol) return finish(c.mu, true);
  if (fb < 0)
    throw InputError("/fill/porosity: " + fmt(target) + " is above the loosest fill the deposition gives: n = " +
                     fmt(s.trials[0].porosity) + " at the fill's friction " + fmt(c.mu) +
                     " (/numerical/micro_parameters); lower it to at most " + fmt(s.trials[0].porosity + 2 * tol));
  double a = 0.1 * c.mu, b = c.mu, fa = trial(a), fbb = fb;
  if (std::abs(fa) <= tol) return finish(a, true);
  if (fa > 0) {
    b = a, fbb = fa, a = 0.0;
    fa = trial(0.0);
    if (std::abs(fa) <= tol) return finish(0.0, true);
    if (fa > 0)
      throw InputError("/fill/porosity: " + fmt(target) + " is below the densest fill the deposition gives: n = " +
                       fmt(s.trials.back().porosity) + " at zero friction on a " + fmt(column_length(cfg)) + " m column of " +
                       std::to_string(s.column_clusters) + " clusters (in the control volume of docs/compare.md); raise it to at least " +
                       fmt(s.trials.back().porosity - 2 * tol) + ", or prepare the fill otherwise (not available yet)");
  }
  const int left = c.porosity_max_trials - static_cast<int>(s.trials.size());
  if (const auto mu_g = calib::illinois_search(trial, a, fa, b, fbb, tol, left)) return finish(*mu_g, true);
  const auto best = std::min_element(s.trials.begin(), s.trials.end(), [&](const FillTrial& a, const FillTrial& b) {
    return std::abs(a.porosity - target) < std::abs(b.porosity - target);
  });
  return finish(best->friction, false);
}

double prepared_deposition_friction(const std::string& prepared_from) {
  const auto scene = std::filesystem::path(prepared_from).parent_path().parent_path() / "scene.json";
  try {
    return load_json_file(scene.string()).at("stages").at(0).at("actions").at(0).at("friction_coefficient").get<double>();
  } catch (const std::exception&) {
    return std::nan("");
  }
}

void set_deposition_friction(CompareConfig& cfg, dem::SceneDef& def, double friction) {
  cfg.c.deposition_friction = friction;
  cfg.scene_doc["stages"][0]["actions"][0]["friction_coefficient"] = friction;
  def.stages.at(0).actions.at(0).friction_coefficient = friction;
}

std::string fill_porosity_warning(const CompareCase& c, double porosity, const FillSearch& search) {
  if (!std::isfinite(porosity) || std::abs(porosity - c.porosity) <= c.porosity_tolerance) return "";
  std::ostringstream o;
  o << "the fill's porosity is " << fmt(porosity) << " in its control volume, not the " << fmt(c.porosity) << " +- "
    << fmt(c.porosity_tolerance) << " asked at /fill/porosity: ";
  if (!search.ran) {
    o << "it was deposited at the given friction " << fmt(c.deposition_friction)
      << " (/numerical/deposition/friction_coefficient); set it to \"auto\" to search the friction that reaches the target";
  } else {
    o << "the search's columns gave " << list_trials(search.trials) << (search.met ? "" : " (none within the tolerance)")
      << " and the scene was deposited at " << fmt(search.friction)
      << "; the column and the scene differ by their packing noise: lengthen /numerical/fill_porosity/column_length_m, "
         "use more clusters or widen /numerical/fill_porosity/tolerance";
  }
  o << ". The numbers below are those of the fill the model has";
  return o.str();
}

}  // namespace voidspan::cli
