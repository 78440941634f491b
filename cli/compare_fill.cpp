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

/// The column's scene: the derived scene cut to column_length_m, the sheet replaced by
/// a rigid floor at its upper face, the deposition and equilibrium stages only.
Json column_scene(const CompareConfig& cfg, double mu_g, double dt_s) {
  const CompareCase& c = cfg.c;
  const Json& sc = cfg.scene_doc;
  const double l = c.column_length_m;
  Json col = sc;
  for (const char* k : {"sheets", "restart_from", "start_stage"}) col.erase(k);
  col["description"] = "porosity search column of the compare fill (" + fmt(l) + " m of the box)";
  Json src = sc["sources"][cfg.fill_source];
  src["count"] = std::max<long long>(1, std::llround(static_cast<double>(c.cluster_count) * l / c.length_m));
  src["box_max_m"][0] = l - src["box_min_m"][0].get<double>();
  col["sources"] = Json::array({src});
  const Json& fill = sc["materials"][0];
  col["materials"].push_back({{"name", "floor"}, {"density_kg_per_m3", fill["density_kg_per_m3"]},
                              {"normal_stiffness_N_per_m", fill["normal_stiffness_N_per_m"]},
                              {"tangential_stiffness_N_per_m", fill["tangential_stiffness_N_per_m"]},
                              {"friction_coefficient", std::tan(c.upper_friction_deg * std::acos(-1.0) / 180.0)}});
  for (Json& w : col["walls"])
    if (w["name"] == "right") w["point_m"][0] = l;
  col["walls"].push_back({{"kind", "plane"}, {"name", "floor"}, {"material", "floor"},
                          {"point_m", {0, 0, 0.5 * c.sheet_thickness_m}}, {"normal", {0, 0, 1}}});
  Json stages = Json::array({sc["stages"][0], sc["stages"][1]});
  stages[0]["actions"][0]["friction_coefficient"] = mu_g;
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
    throw std::runtime_error("the porosity search's column (deposition friction " + fmt(mu_g) + ") failed: " + e.what() +
                             "; give /numerical/deposition/friction_coefficient a number to skip the search");
  }
  clusters = static_cast<long long>(dem::clusters(sim).size());
  t.porosity = measure_fill_porosity(sim, cfg.c, cfg.c.column_length_m).porosity;
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!std::isfinite(t.porosity))
    throw InputError("/numerical/fill_porosity/inset_D: the control volume of the search column is empty (inset " +
                     fmt(cfg.c.fill_inset_D) + " D_max from the walls, floor and surface); lower it");
  return t;
}

std::string list_trials(const std::vector<FillTrial>& trials) {
  std::ostringstream o;
  for (const auto& t : trials) o << (&t == &trials.front() ? "" : ", ") << "n(" << fmt(t.friction) << ") = " << fmt(t.porosity);
  return o.str();
}

}  // namespace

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
  // A column is accepted within half the tolerance: the other half is left to the
  // scene's difference from it (its sheet and subsoil instead of a floor, its own noise).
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
  const double fa = trial(0.0);
  if (std::abs(fa) <= tol) return finish(0.0, true);
  if (fa > 0)
    throw InputError("/fill/porosity: " + fmt(target) + " is below the densest fill the deposition gives: n = " +
                     fmt(s.trials[0].porosity) + " at zero friction on a " + fmt(c.column_length_m) + " m column of " +
                     std::to_string(s.column_clusters) + " clusters (in the control volume of docs/compare.md); raise it to at least " +
                     fmt(s.trials[0].porosity - 2 * tol) + ", or prepare the fill otherwise (not available yet)");
  const double fb = trial(c.mu);
  if (std::abs(fb) <= tol) return finish(c.mu, true);
  if (fb < 0)
    throw InputError("/fill/porosity: " + fmt(target) + " is above the loosest fill the deposition gives: n = " +
                     fmt(s.trials[1].porosity) + " at the fill's friction " + fmt(c.mu) +
                     " (/numerical/micro_parameters); lower it to at most " + fmt(s.trials[1].porosity + 2 * tol));
  if (const auto mu_g = calib::illinois_search(trial, 0.0, fa, c.mu, fb, tol, c.porosity_max_trials - 2))
    return finish(*mu_g, true);
  const auto best = std::min_element(s.trials.begin(), s.trials.end(), [&](const FillTrial& a, const FillTrial& b) {
    return std::abs(a.porosity - target) < std::abs(b.porosity - target);
  });
  return finish(best->friction, false);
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
