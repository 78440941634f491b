#include "compare_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <utility>

#include "commands.h"
#include "compare_prepared.h"
#include "design_config.h"
#include "scene_config.h"
#include "version.h"

namespace voidspan::cli {
namespace {

constexpr double kG = 9.81;  // the scene's default gravity: gamma = (1 - n) rho_s g with it
constexpr double kDegToRad = std::numbers::pi / 180.0;

const NumberRule kFraction = NumberRule::open(0, 1);
const NumberRule kAngle = NumberRule::right_open(0, 90);
const NumberRule kAlpha = NumberRule::right_open(0, 1);

/// A fibre group as written (kN/m), kept to build the scene's fibres[] and J.
struct FibreGroup {
  Json scene;               ///< the scene's fibres[] entry (N/m)
  double plane_strain_N_per_m = 0;  ///< its wide-width stiffness along x
  bool in_design = true;
  std::vector<double> orientations_deg;
};

/// Sum of cos^4 over the group's orientations relative to x, over the one along its
/// first orientation: the plane-strain mapping of docs/sheet.md applied along x.
double stiffness_along_x(double J, const std::vector<double>& theta_deg, bool per_orientation) {
  double s_x = 0, s_0 = 0;
  for (double t : theta_deg) {
    s_x += std::pow(std::cos(t * kDegToRad), 4);
    s_0 += std::pow(std::cos((t - theta_deg.front()) * kDegToRad), 4);
  }
  const double J_f = per_orientation ? J : J / s_0;
  return J_f * s_x;
}

FibreGroup read_fibre_group(ObjectReader& r, std::size_t index) {
  FibreGroup g;
  g.scene["name"] = r.string("name", "group" + std::to_string(index));
  const double J = 1e3 * r.number("stiffness_kN_per_m", "kN/m", NumberRule::positive());
  const bool explicit_list = r.given("orientations_deg");
  if (explicit_list) {
    const Json* list = r.raw("orientations_deg");
    if (!list->is_array() || list->empty()) {
      r.errors().add(r.child_pointer("orientations_deg"), "must be a non-empty array of angles in deg");
    } else {
      for (const auto& v : *list) {
        if (!v.is_number()) {
          r.errors().add(r.child_pointer("orientations_deg"), "must hold numbers (deg)");
          break;
        }
        g.orientations_deg.push_back(v.get<double>());
      }
    }
    r.resolved()["orientations_deg"] = *list;
    g.scene["orientations_deg"] = *list;
  } else {
    const long long n = r.integer("count", NumberRule::closed(1, 64), 8);
    const double start = r.number("start_deg", "deg", NumberRule::any(), 0.0);
    for (long long k = 0; k < n; ++k) g.orientations_deg.push_back(start + 180.0 * static_cast<double>(k) / n);
    g.scene["count"] = n;
    g.scene["start_deg"] = start;
  }
  const std::string meaning = r.choice("meaning", {"plane_strain", "per_orientation"}, "plane_strain");
  g.in_design = r.boolean("in_design_stiffness", true);
  g.scene["stiffness_N_per_m"] = J;
  g.scene["meaning"] = meaning;
  g.scene["compression_ratio"] = r.number("compression_ratio", "", NumberRule::closed(0, 1), 0.0);
  r.finish();
  if (!g.orientations_deg.empty() && std::isfinite(J))
    g.plane_strain_N_per_m = stiffness_along_x(J, g.orientations_deg, meaning == "per_orientation");
  return g;
}

/// Micro-parameters with where they come from: given values with a stated source, or a
/// calibration result (calibration_summary.json of `voidspan calibrate`).
void read_micro(ObjectReader r, const std::string& base_dir, CompareCase& c) {
  if (r.given("calibration_file")) {
    const std::string ptr = r.child_pointer("calibration_file");
    const std::string path = resolve_path(r.errors(), ptr, base_dir, r.string("calibration_file"), true);
    r.finish();
    if (!std::filesystem::exists(path)) return;  // reported
    try {
      const Json cal = load_json_file(path);
      const auto value = [&](const char* name) {
        const Json* p = cal.contains("parameters") && cal["parameters"].contains(name) ? &cal["parameters"][name] : nullptr;
        if (!p || !p->contains("value") || !(*p)["value"].is_number())
          throw InputError(std::string("has no parameters/") + name + "/value (not a calibration_summary.json?)");
        return (*p)["value"].get<double>();
      };
      c.k_n = value("k_n");
      c.k_t = value("kt_over_kn") * c.k_n;
      c.mu = value("mu");
      std::ostringstream s;
      s << "calibration result " << path;
      if (cal.contains("status") && cal["status"].is_string()) s << " (status " << cal["status"].get<std::string>() << ")";
      c.micro_provenance = s.str();
    } catch (const InputError& e) {
      r.errors().add(ptr, std::string(e.what()));
    }
    return;
  }
  c.k_n = r.number("normal_stiffness_N_per_m", "N/m", NumberRule::positive());
  c.k_t = r.number("tangential_stiffness_N_per_m", "N/m", NumberRule::non_negative());
  c.mu = r.number("friction_coefficient", "", NumberRule::non_negative());
  c.micro_provenance = r.string("source");
  if (r.given("source") && c.micro_provenance.empty())
    r.errors().add(r.child_pointer("source"), "must say where the values come from (e.g. \"values used, from ...\")");
  r.finish();
}

/// A stage's damping and run criterion (unbalanced force ratio or rest, with a guard).
struct StageSettings {
  double alpha = 0;
  std::optional<double> sheet_alpha;  ///< the sheet nodes' own damping; unset: they follow alpha
  Json run;
  double lowering_speed = 0, lowering_depth = 0;  ///< the collapse's support_lowering (0: none)
};

/// `friction`: the stage also sets the fill's friction (deposition): a number, or
/// "auto" (the default: NaN here), found by the porosity search (cli/compare_fill.h).
StageSettings read_stage(ObjectReader r, double alpha_default, bool rest, double max_time_default_s,
                         double* friction = nullptr) {
  StageSettings s;
  s.alpha = r.number("local_alpha", "", kAlpha, alpha_default);
  s.sheet_alpha = r.optional_number("sheet_local_alpha", "", kAlpha);
  if (friction) {
    const Json* v = r.raw("friction_coefficient");
    if (!v || (v->is_string() && v->get<std::string>() == "auto")) {
      *friction = std::nan("");
      r.mark_known("friction_coefficient");
      r.resolved()["friction_coefficient"] = "auto";
    } else {
      *friction = r.number("friction_coefficient", "", NumberRule::non_negative());
    }
  }
  if (rest) {
    // The trapdoor lowered at a controlled rate before it goes (null: removed at once).
    if (r.given("support_lowering")) {
      ObjectReader l = r.object("support_lowering", true);
      s.lowering_speed = l.number("speed_m_per_s", "m/s", NumberRule::positive());
      s.lowering_depth = l.number("depth_m", "m", NumberRule::positive());
      l.finish();
    } else {
      if (r.present("support_lowering")) r.mark_known("support_lowering");
      r.resolved()["support_lowering"] = nullptr;
    }
    ObjectReader q = r.object("rest", false);
    Json crit = Json::object();
    crit["unbalanced_force_ratio"] = q.number("unbalanced_force_ratio", "", kFraction, 0.01);
    crit["max_particle_speed_m_per_s"] = q.number("max_particle_speed_m_per_s", "m/s", NumberRule::positive(), 0.01);
    // null leaves the sheet out of the rest criterion: a tension-only sheet can keep a
    // high-frequency ringing of micrometres (docs/compare.md "Rest of the collapse").
    if (const Json* v = q.raw("max_sheet_speed_m_per_s"); v && v->is_null()) {
      q.resolved()["max_sheet_speed_m_per_s"] = nullptr;
    } else {
      crit["max_sheet_speed_m_per_s"] = q.number("max_sheet_speed_m_per_s", "m/s", NumberRule::positive(), 0.001);
    }
    // The sag at rest instead (not checked unless given): robust to the ringing when the
    // checks are several of its periods apart.
    if (const auto v = q.optional_number("max_sheet_sag_rate_m_per_s", "m/s", NumberRule::positive()))
      crit["max_sheet_sag_rate_m_per_s"] = *v;
    crit["check_every_steps"] = q.integer("check_every_steps", NumberRule::count(1), 100);
    crit["hold_checks"] = q.integer("hold_checks", NumberRule::count(1), 3);
    q.finish();
    s.run["rest"] = crit;
  } else {
    s.run["unbalanced_force_ratio"] = r.number("unbalanced_force_ratio", "", kFraction, 0.01);
  }
  // The guard: in simulated time (the default: it does not move with the safety
  // factor) or in steps; the porosity search's column inherits it.
  if (r.given("max_steps")) {
    s.run["max_steps"] = r.integer("max_steps", NumberRule::count(1), 1);
    if (r.given("max_time_s")) {
      r.mark_known("max_time_s");
      r.errors().add(r.child_pointer("max_time_s"), "give the guard once: \"max_steps\" or \"max_time_s\", not both");
    }
  } else {
    s.run["max_time_s"] = r.number("max_time_s", "s", NumberRule::positive(), max_time_default_s);
  }
  r.finish();
  return s;
}

Json stage_json(const std::string& name, Json actions, const StageSettings& s, bool reference) {
  Json j = Json::object();
  j["name"] = name;
  if (reference) j["reference_positions"] = true;
  j["actions"] = std::move(actions);
  j["damping"] = {{"local_alpha", s.alpha}};
  if (s.sheet_alpha) j["damping"]["sheet_local_alpha"] = *s.sheet_alpha;
  j["run"] = s.run;
  return j;
}

/// Rewrites the pointers of a derived document's error lines to the compare field
/// they come from (longest prefix first), naming the document.
std::string remap_errors(const std::string& text, const std::string& document,
                         const std::vector<std::pair<std::string, std::string>>& map) {
  std::istringstream in(text);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    const auto start = line.find("  /");
    const auto colon = start == std::string::npos ? std::string::npos : line.find(':', start + 2);
    if (start != 0 || colon == std::string::npos) {
      out << line << '\n';
      continue;
    }
    const std::string ptr = line.substr(2, colon - 2);
    std::string from;
    std::size_t best = 0;
    for (const auto& [prefix, target] : map) {
      const bool match = ptr.compare(0, prefix.size(), prefix) == 0 && (ptr.size() == prefix.size() || ptr[prefix.size()] == '/');
      if (match && prefix.size() >= best) {
        best = prefix.size();
        from = target + ptr.substr(prefix.size());
      }
    }
    out << "  " << (from.empty() ? document + ptr : from + " (" + document + ptr + ")") << line.substr(colon) << '\n';
  }
  return out.str();
}

/// A length for a message: 12 significant digits (0.35 + 0.3 shows as 0.65).
std::string len(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

void check_inside(ConfigErrors& e, const std::string& ptr, const std::string& what, double lo, double hi,
                  double box_lo, double box_hi, const std::string& box_name) {
  if (lo < box_lo - 1e-12 || hi > box_hi + 1e-12) {
    e.add(ptr, what + " [" + len(lo) + ", " + len(hi) + "] m must lie inside " + box_name + " [" +
                   len(box_lo) + ", " + len(box_hi) + "] m");
  }
}

/// Subsoil spheres along x over [lo, hi]: `count` of them at `spacing` >= D, sphere j
/// centred in its cell [lo + j spacing, lo + (j + 1) spacing] (count 0: shorter than D).
struct Columns {
  double lo = 0, spacing = 0;
  long long count = 0;
};

Columns columns_over(double lo, double hi, double D) {
  Columns k;
  k.lo = lo;
  k.count = static_cast<long long>(std::floor((hi - lo) / D));
  if (k.count > 0) k.spacing = (hi - lo) / static_cast<double>(k.count);
  return k;
}

}  // namespace

double cluster_volume_m3(double d) { return 2.25 * std::numbers::pi * std::pow(0.5 * d, 3); }

double mean_cluster_volume_m3(double d_min, double d_max) {
  if (d_max <= d_min) return cluster_volume_m3(d_min);
  // E[D^3] for D uniform in [a, b] = (b^4 - a^4) / (4 (b - a)).
  const double m3 = (std::pow(d_max, 4) - std::pow(d_min, 4)) / (4.0 * (d_max - d_min));
  return 2.25 * std::numbers::pi * m3 / 8.0;
}

CompareConfig read_compare_config(const Json& doc, const std::string& source, bool validate_scene) {
  const auto kind = doc.find("kind");
  if (kind != doc.end() && kind->is_string() && kind->get<std::string>() != "compare")
    throw InputError(source + ": /kind: must be \"compare\" for the compare command, got \"" + kind->get<std::string>() + "\"");
  ConfigErrors errors;
  CompareConfig cfg;
  CompareCase& c = cfg.c;
  const std::string base_dir = config_dir(source);
  ObjectReader top(&doc, "", errors, cfg.resolved);
  top.choice("kind", {"compare"});
  top.string("voidspan_version", kVersion);
  cfg.resolved["voidspan_version"] = kVersion;
  c.title = top.string("title", "");

  // --- geometry --------------------------------------------------------------------
  ObjectReader g = top.object("geometry", true);
  c.length_m = g.number("length_m", "m", NumberRule::positive());
  c.width_m = g.number("width_m", "m", NumberRule::positive());
  c.fill_height_m = g.number("fill_height_m", "m", NumberRule::positive());
  c.wall_friction_deg = g.number("wall_friction_angle_deg", "deg", kAngle);
  c.sheet_left_m = g.number("sheet_start_m", "m", NumberRule::non_negative(), 0.0);
  c.sheet_length_m = g.number("sheet_length_m", "m", NumberRule::positive(), std::isfinite(c.length_m) ? c.length_m - c.sheet_left_m : 1.0);
  {
    ObjectReader cav = g.object("cavity", true);
    c.circular = cav.choice("shape", {"strip", "circular"}) == "circular";
    c.cavity_width_m = cav.number("width_m", "m", NumberRule::positive());
    if (c.circular) {
      const auto centre = cav.raw("centre_m");
      if (!centre || !centre->is_array() || centre->size() != 2 || !(*centre)[0].is_number() || !(*centre)[1].is_number()) {
        errors.add(cav.child_pointer("centre_m"), "is required for a circular cavity: [x, y] in m");
      } else {
        c.cavity_left_m = (*centre)[0].get<double>() - 0.5 * c.cavity_width_m;
        c.cavity_centre_y_m = (*centre)[1].get<double>();
        cav.resolved()["centre_m"] = *centre;
      }
    } else {
      c.cavity_left_m = cav.number("left_edge_m", "m", NumberRule::non_negative());
    }
    cav.finish();
  }
  g.finish();

  // --- fill ------------------------------------------------------------------------
  ObjectReader f = top.object("fill", true);
  c.porosity = f.number("porosity", "", kFraction);
  const bool has_gamma = f.given("unit_weight_kN_per_m3"), has_rho = f.given("grain_density_kg_per_m3");
  if (has_gamma == has_rho) {
    errors.add(f.pointer(), "must give exactly one of unit_weight_kN_per_m3 (gamma of the fill) and "
                            "grain_density_kg_per_m3 (rho_s): gamma = (1 - porosity) rho_s g");
    f.mark_known("unit_weight_kN_per_m3");
    f.mark_known("grain_density_kg_per_m3");
  } else if (has_gamma) {
    c.unit_weight_N_per_m3 = 1e3 * f.number("unit_weight_kN_per_m3", "kN/m3", NumberRule::left_open(0, 100));
    c.grain_density_kg_per_m3 = c.unit_weight_N_per_m3 / ((1 - c.porosity) * kG);
  } else {
    c.grain_density_kg_per_m3 = f.number("grain_density_kg_per_m3", "kg/m3", NumberRule::positive());
    c.unit_weight_N_per_m3 = (1 - c.porosity) * c.grain_density_kg_per_m3 * kG;
  }
  const double phi = f.number("friction_angle_deg", "deg", NumberRule::open(0, 90));
  c.expansion_coefficient = f.number("expansion_coefficient", "", NumberRule::right_open(1, 2));
  f.finish();

  // --- sheet -----------------------------------------------------------------------
  ObjectReader s = top.object("sheet", true);
  std::vector<FibreGroup> groups;
  s.for_each_object("fibres", true, [&](ObjectReader& r, std::size_t i) { groups.push_back(read_fibre_group(r, i)); });
  if (groups.empty() && s.given("fibres")) errors.add(s.child_pointer("fibres"), "must hold at least one fibre group");
  const double thickness = s.number("thickness_m", "m", NumberRule::positive(), 0.005);
  const double areal_mass = s.number("areal_mass_kg_per_m2", "kg/m2", NumberRule::positive(), 0.5);
  const auto strength = s.optional_number("tensile_strength_kN_per_m", "kN/m", NumberRule::positive());
  const auto strain_break = s.optional_number("strain_at_break", "", NumberRule::left_open(0, 1));
  s.finish();
  for (const auto& grp : groups) {
    c.sheet_plane_strain_stiffness_N_per_m += grp.plane_strain_N_per_m;
    if (grp.in_design) c.design_stiffness_N_per_m += grp.plane_strain_N_per_m;
    c.fibre_orientations_deg.insert(c.fibre_orientations_deg.end(), grp.orientations_deg.begin(), grp.orientations_deg.end());
  }
  if (!groups.empty() && c.design_stiffness_N_per_m <= 0)
    errors.add("/sheet/fibres", "no group counts in the design stiffness: set \"in_design_stiffness\": true on at least one");

  // --- interfaces, anchorage, subsoil ------------------------------------------------
  ObjectReader itf = top.object("interfaces", true);
  c.upper_friction_deg = itf.number("upper_friction_angle_deg", "deg", kAngle);
  c.lower_friction_deg = itf.number("lower_friction_angle_deg", "deg", kAngle);
  c.mobilisation_displacement_m = itf.number("mobilisation_displacement_m", "m", NumberRule::left_open(0, 1));
  c.E_ti_N_per_m3 = itf.number("E_ti_N_per_m3", "N/m3", NumberRule::positive());
  c.E_ni_N_per_m3 = itf.number("E_ni_N_per_m3", "N/m3", NumberRule::positive(), c.E_ti_N_per_m3);
  itf.finish();

  ObjectReader anc = top.object("anchorage", true);
  c.left_end_fixed = anc.choice("left_end", {"free", "fixed"}) == "fixed";
  c.right_end_fixed = anc.choice("right_end", {"free", "fixed"}) == "fixed";
  anc.finish();

  ObjectReader sub = top.object("subsoil", true);
  c.subsoil_modulus_Pa = sub.number("modulus_Pa", "Pa", NumberRule::positive());
  c.subsoil_thickness_m = sub.number("thickness_m", "m", NumberRule::positive());
  c.subsoil_diameter_m = sub.number("sphere_diameter_m", "m", NumberRule::positive());
  const double subsoil_density = sub.number("density_kg_per_m3", "kg/m3", NumberRule::positive(), 2650.0);
  c.subsoil_per_segment = sub.choice("layout", {"uniform", "per_segment"}, "uniform") == "per_segment";
  sub.finish();

  // --- analytical: the design config's own option blocks -----------------------------
  ObjectReader an = top.object("analytical", true);
  const std::string method = an.choice("method", design_method_names());
  Json an_blocks = Json::object();
  for (const char* key : {"arching", "options", "checks"}) {
    const Json* v = an.raw(key);
    if (v && !v->is_null()) an_blocks[key] = *v;
    an.resolved()[key] = v ? *v : Json(nullptr);
  }
  an.finish();

  // --- numerical -------------------------------------------------------------------
  ObjectReader num = top.object("numerical", true);
  ObjectReader part = num.object("particles", true);
  const bool by_count = part.given("count");
  const bool by_gradation = part.given("diameter_min_m") || part.given("diameter_max_m");
  double ratio = 1.333;
  if (by_count == by_gradation) {
    errors.add(part.pointer(), "must give either count (clusters scaled to fill the layer, decision 1) or "
                               "diameter_min_m and diameter_max_m (the gradation; the count is derived)");
    for (const char* k : {"count", "diameter_min_m", "diameter_max_m", "diameter_ratio"}) part.mark_known(k);
  } else if (by_count) {
    c.cluster_count = part.integer("count", NumberRule::closed(1, 1e7));
    ratio = part.number("diameter_ratio", "", NumberRule::closed(1, 10), 1.333);
  } else {
    c.diameter_min_m = part.number("diameter_min_m", "m", NumberRule::positive());
    c.diameter_max_m = part.number("diameter_max_m", "m", NumberRule::positive(), c.diameter_min_m);
    if (c.diameter_max_m < c.diameter_min_m)
      errors.add(part.child_pointer("diameter_max_m"), "must be >= diameter_min_m (" + format_number(c.diameter_min_m) + " m)");
  }
  const long long seed = part.integer("seed", NumberRule::count(0), 1);
  const double cloud_fraction = part.number("cloud_solid_fraction", "", NumberRule::closed(0.05, 0.4), 0.15);
  part.finish();
  read_micro(num.object("micro_parameters", true), base_dir, c);
  c.element_size_m = num.number("sheet_element_size_m", "m", NumberRule::positive(), 0.05);
  Json mass_scaling = "auto";
  if (num.given("sheet_mass_scaling")) {
    const Json* m = num.raw("sheet_mass_scaling");
    if (!(m->is_string() && m->get<std::string>() == "auto") && !(m->is_number() && m->get<double>() > 0))
      errors.add(num.child_pointer("sheet_mass_scaling"), "must be \"auto\" or a factor > 0");
    mass_scaling = *m;
  }
  num.resolved()["sheet_mass_scaling"] = mass_scaling;
  const double safety = num.number("time_step_safety_factor", "", NumberRule::left_open(0, 1), 0.2);
  c.profile_bin_m = num.number("profile_bin_m", "m", NumberRule::positive(), 0.1);
  double mu_deposition = 0;
  StageSettings deposition = read_stage(num.object("deposition", false), 0.3, false, 30.0, &mu_deposition);
  c.deposition_friction_auto = std::isnan(mu_deposition);
  c.deposition_friction = c.deposition_friction_auto ? 0.0 : mu_deposition;  // auto: set by the search
  {
    ObjectReader fp = num.object("fill_porosity", false);
    c.fill_inset_D = fp.number("inset_D", "", NumberRule::closed(0, 10), 1.0);
    c.porosity_tolerance = fp.number("tolerance", "", NumberRule::open(0, 0.1), 0.005);
    c.porosity_max_trials = static_cast<int>(fp.integer("max_trials", NumberRule::closed(2, 20), 6));
    const auto column = fp.optional_number("column_length_m", "m", NumberRule::positive());
    if (column) c.column_length_m = *column;
    if (const Json* v = fp.raw("column_sheet"); v && !v->is_null()) {
      if (v->is_boolean()) c.column_sheet = v->get<bool>() ? CompareCase::ColumnSheet::always : CompareCase::ColumnSheet::never;
      else if (!(v->is_string() && v->get<std::string>() == "auto"))
        errors.add(fp.child_pointer("column_sheet"), "must be \"auto\", true or false");
      fp.resolved()["column_sheet"] = *v;
    } else {
      fp.mark_known("column_sheet");
      fp.resolved()["column_sheet"] = "auto";
    }
    fp.finish();
  }
  StageSettings equilibrium = read_stage(num.object("equilibrium", false), 0.3, false, 30.0);
  StageSettings collapse = read_stage(num.object("collapse", false), 0.05, true, 30.0);
  cfg.threads = static_cast<int>(num.integer("threads", NumberRule::closed(1, 1024), 1));
  // A prepared embankment (the deposition and equilibrium of an earlier run of this
  // case, DIR/simulation/stage_equilibrium.checkpoint): the scene restarts from it at the
  // collapse, so collapse settings, trapdoor and sheet parameters can be rerun cheaply.
  if (num.given("prepared_from")) {
    const std::string p = resolve_path(errors, num.child_pointer("prepared_from"), base_dir, num.string("prepared_from"), true);
    if (!p.empty()) c.prepared_from = std::filesystem::absolute(p).lexically_normal().string();
  }
  ObjectReader out = num.object("output", false);
  const long long vtu_every = out.integer("vtu_every_steps", NumberRule::count(0), 0);
  const long long csv_every = out.integer("csv_every_steps", NumberRule::count(0), 0);
  out.finish();
  num.finish();
  top.finish();
  errors.throw_if_any(source);

  // --- cross-field rules: the cavity on the sheet, both in the box ---------------------
  const double sheet_right = c.sheet_left_m + c.sheet_length_m;
  check_inside(errors, "/geometry/sheet_length_m", "the sheet", c.sheet_left_m, sheet_right, 0, c.length_m, "the box");
  check_inside(errors, c.circular ? "/geometry/cavity/centre_m" : "/geometry/cavity/left_edge_m", "the cavity",
               c.cavity_left_m, c.cavity_right_m(), 0, c.length_m, "the box");
  if (c.circular)
    check_inside(errors, "/geometry/cavity/centre_m/1", "the cavity across", c.cavity_centre_y_m - 0.5 * c.cavity_width_m,
                 c.cavity_centre_y_m + 0.5 * c.cavity_width_m, 0, c.width_m, "the box's width");
  if (c.sheet_length_m <= c.cavity_width_m) {
    errors.add("/geometry/sheet_length_m", "the sheet (" + len(c.sheet_length_m) + " m) must be longer than the cavity (" +
                                               len(c.cavity_width_m) + " m): it spans the cavity and anchors on both sides");
  } else if (c.cavity_left_m <= c.sheet_left_m || c.cavity_right_m() >= sheet_right) {
    errors.add(c.circular ? "/geometry/cavity/centre_m" : "/geometry/cavity/left_edge_m",
               "the cavity [" + len(c.cavity_left_m) + ", " + len(c.cavity_right_m()) +
                   "] m must lie on the sheet [" + len(c.sheet_left_m) + ", " + len(sheet_right) +
                   "] m with an anchorage on each side");
  }
  const double D = c.subsoil_diameter_m;
  if (D > 0.5 * std::min(c.length_m, c.width_m))
    errors.add("/subsoil/sphere_diameter_m", "must be at most half the box's width (" + format_number(c.width_m) + " m)");
  errors.throw_if_any(source);

  // --- the subsoil lattice and the model's cavity -------------------------------------
  // Uniform (default): one lattice over the box, clear of the frictional walls by `gap`,
  // independent of the cavity, so one prepared embankment serves every cavity. The
  // collapse removes the spheres whose centre lies over the cavity, so each strip edge
  // moves to the nearest cell boundary (at most spacing / 2); both sides then use that
  // cavity. Per segment: lattices that end on the cavity edges (exact, not reusable).
  const double gap = 0.05 * D;  // subsoil spheres clear of the frictional walls
  c.given_cavity_left_m = c.cavity_left_m;
  c.given_cavity_width_m = c.cavity_width_m;
  std::vector<std::pair<double, double>> segments;
  if (c.subsoil_per_segment && !c.circular)
    segments = {{0.0, c.cavity_left_m}, {c.cavity_left_m, c.cavity_right_m()}, {c.cavity_right_m(), c.length_m}};
  else segments = {{0.0, c.length_m}};
  if (!c.subsoil_per_segment) {
    const Columns k = columns_over(gap, c.length_m - gap, D);
    c.subsoil_spacing_m = k.spacing;
    if (!c.circular) {
      const double n = static_cast<double>(k.count);
      const double j0 = std::clamp(std::ceil((c.given_cavity_left_m - k.lo) / k.spacing - 0.5), 0.0, n);
      const double j1 = std::clamp(std::floor((c.cavity_right_m() - k.lo) / k.spacing - 0.5), -1.0, n - 1);
      if (j1 < j0) {
        errors.add("/geometry/cavity/width_m", "the cavity [" + len(c.cavity_left_m) + ", " + len(c.cavity_right_m()) +
                                                   "] m holds no centre of the subsoil lattice (spacing " +
                                                   len(k.spacing) + " m): widen it or use smaller subsoil spheres");
      } else {
        c.cavity_left_m = k.lo + j0 * k.spacing;
        c.cavity_width_m = (j1 + 1 - j0) * k.spacing;
        if (c.cavity_left_m <= c.sheet_left_m || c.cavity_right_m() >= sheet_right)
          errors.add("/geometry/cavity/left_edge_m",
                     "the model's cavity [" + len(c.cavity_left_m) + ", " + len(c.cavity_right_m()) +
                         "] m (the edges on the subsoil lattice's cells, spacing " + len(k.spacing) +
                         " m) must lie on the sheet [" + len(c.sheet_left_m) + ", " + len(sheet_right) +
                         "] m with an anchorage on each side");
      }
    }
  }
  errors.throw_if_any(source);

  // --- the particle model (decision 1) ----------------------------------------------
  const double fill_volume = c.length_m * c.width_m * c.fill_height_m;
  const double solid = (1 - c.porosity) * fill_volume;
  if (by_count) {
    c.scaled_particles = true;
    const double per_dmin3 = mean_cluster_volume_m3(1.0, ratio);
    c.diameter_min_m = std::cbrt(solid / (static_cast<double>(c.cluster_count) * per_dmin3));
    c.diameter_max_m = ratio * c.diameter_min_m;
  } else {
    c.cluster_count = std::max<long long>(1, std::llround(solid / mean_cluster_volume_m3(c.diameter_min_m, c.diameter_max_m)));
  }
  const double V_mean = mean_cluster_volume_m3(c.diameter_min_m, c.diameter_max_m);
  const double cloud_height = static_cast<double>(c.cluster_count) * V_mean / (cloud_fraction * c.length_m * c.width_m);
  // The column of the porosity search: twice the larger of the width and the height by
  // default (a slice of the fill wide enough for its control volume), at most the box.
  if (c.column_length_m <= 0) c.column_length_m = std::min(c.length_m, 2 * std::max(c.width_m, c.fill_height_m));
  if (c.column_length_m > c.length_m)
    errors.add("/numerical/fill_porosity/column_length_m", "the column (" + len(c.column_length_m) +
                                                               " m) must not be longer than the box (" + len(c.length_m) + " m)");
  if (c.diameter_max_m * 1.5 > std::min(c.width_m, c.fill_height_m))
    errors.add("/numerical/particles", "clusters of length " + format_number(1.5 * c.diameter_max_m) +
                                           " m do not fit the box's width or the fill height; use more, smaller clusters");
  errors.throw_if_any(source);

  // --- the design input -------------------------------------------------------------
  const auto left_len = c.cavity_left_m - c.sheet_left_m;
  const auto right_len = sheet_right - c.cavity_right_m();
  Json& d = cfg.design_doc;
  d["kind"] = "design";
  d["title"] = c.title;
  d["method"] = method;
  d["cavity"] = {{"width_m", c.cavity_width_m}, {"shape", c.circular ? "circular" : "strip"}};
  d["fill"] = {{"height_m", c.fill_height_m}, {"unit_weight_kN_per_m3", c.unit_weight_N_per_m3 * 1e-3},
               {"friction_angle_deg", phi}, {"cohesion_kPa", 0.0}, {"surcharge_kPa", 0.0},
               {"expansion_coefficient", c.expansion_coefficient}};
  if (an_blocks.contains("arching")) d["arching"] = an_blocks["arching"];
  Json sh = {{"stiffness_kN_per_m", c.design_stiffness_N_per_m * 1e-3}};
  if (strength) sh["tensile_strength_kN_per_m"] = *strength;
  if (strain_break) sh["strain_at_break"] = *strain_break;
  d["sheet"] = sh;
  d["interfaces"] = {{"upper_friction_angle_deg", c.upper_friction_deg},
                     {"lower_friction_angle_deg", c.lower_friction_deg},
                     {"mobilisation_displacement_m", c.mobilisation_displacement_m}};
  // A fixed end has no analytical counterpart: the nearest is an infinite anchorage
  // (u -> 0 far from the edge); the report says so.
  d["anchorage"] = {{"left_length_m", c.left_end_fixed ? Json(nullptr) : Json(left_len)},
                    {"right_length_m", c.right_end_fixed ? Json(nullptr) : Json(right_len)}};
  if (an_blocks.contains("options")) d["options"] = an_blocks["options"];
  if (an_blocks.contains("checks")) d["checks"] = an_blocks["checks"];
  try {
    (void)read_design_config(d, "design_input.json");
  } catch (const InputError& e) {
    throw InputError(source + ": the derived design input is invalid:\n" +
                     remap_errors(e.what(), "design_input.json",
                                  {{"/method", "/analytical/method"}, {"/arching", "/analytical/arching"},
                                   {"/options", "/analytical/options"}, {"/checks", "/analytical/checks"},
                                   {"/fill/friction_angle_deg", "/fill/friction_angle_deg"},
                                   {"/fill/unit_weight_kN_per_m3", "/fill"},
                                   {"/sheet", "/sheet"}, {"/interfaces", "/interfaces"}}));
  }

  // --- the staged scene -------------------------------------------------------------
  const double e = thickness;
  c.sheet_thickness_m = e;
  // Subsoil columns per segment along x (above), each filling its segment at a spacing
  // s >= D (clear of the frictional walls by `gap`), so that the sheet is supported up to
  // the walls (and, per segment, the cavity edges) and no sphere centre lies on a cavity
  // edge. s^2 is the tributary area of each sphere.
  const double z_sub = -(0.5 * D + 0.5 * e + 1e-7 * D);
  Json& sc = cfg.scene_doc;
  sc["kind"] = "scene";
  sc["description"] = "Derived by voidspan compare from " + std::filesystem::path(source).filename().string() +
                      (c.title.empty() ? std::string() : ": " + c.title);
  const double mu_wall = std::tan(c.wall_friction_deg * kDegToRad);
  sc["materials"] = Json::array({
      {{"name", "fill"}, {"density_kg_per_m3", c.grain_density_kg_per_m3}, {"normal_stiffness_N_per_m", c.k_n},
       {"tangential_stiffness_N_per_m", c.k_t}, {"friction_coefficient", c.mu}},
      {{"name", "subsoil"}, {"density_kg_per_m3", subsoil_density}, {"normal_stiffness_N_per_m", c.k_n},
       {"tangential_stiffness_N_per_m", c.k_t}, {"friction_coefficient", std::tan(c.lower_friction_deg * kDegToRad)}},
      {{"name", "wall"}, {"density_kg_per_m3", c.grain_density_kg_per_m3}, {"normal_stiffness_N_per_m", c.k_n},
       {"tangential_stiffness_N_per_m", c.k_t}, {"friction_coefficient", mu_wall}}});
  const double dz = 0.01 * c.diameter_min_m;
  sc["sources"] = Json::array();
  for (const auto& [a, b] : segments) {
    const Columns k = columns_over(a + (a <= 0 ? gap : 0.0), b - (b >= c.length_m ? gap : 0.0), D);
    if (k.count < 1) continue;  // shorter than one sphere: the sheet spans it
    const long long nx = k.count;
    const double lo = k.lo, spacing = k.spacing;
    const long long ny = std::max<long long>(1, static_cast<long long>(std::floor((c.width_m - 2 * gap) / spacing)));
    const double y0 = 0.5 * (c.width_m - static_cast<double>(ny - 1) * spacing);
    sc["sources"].push_back({{"kind", "lattice"}, {"material", "subsoil"}, {"mobility", "vertical_only"},
                             {"origin_m", {lo + 0.5 * spacing, y0, z_sub}}, {"counts", {nx, ny, 1}},
                             {"spacing_m", spacing}, {"diameter_m", D},
                             {"elastic_support", {{"modulus_Pa", c.subsoil_modulus_Pa}, {"thickness_m", c.subsoil_thickness_m}}}});
  }
  const std::size_t fill_source = sc["sources"].size();
  cfg.fill_source = fill_source;
  sc["sources"].push_back({{"kind", "random_cloud"}, {"material", "fill"}, {"shape", "cluster"}, {"seed", seed},
                           {"count", c.cluster_count}, {"box_min_m", {dz, dz, 0.5 * e + dz}},
                           {"box_max_m", {c.length_m - dz, c.width_m - dz, 0.5 * e + dz + cloud_height}},
                           {"diameter_min_m", c.diameter_min_m}, {"diameter_max_m", c.diameter_max_m}});
  sc["walls"] = Json::array({
      {{"kind", "plane"}, {"name", "left"}, {"material", "wall"}, {"point_m", {0, 0, 0}}, {"normal", {1, 0, 0}}},
      {{"kind", "plane"}, {"name", "right"}, {"material", "wall"}, {"point_m", {c.length_m, 0, 0}}, {"normal", {-1, 0, 0}}},
      {{"kind", "plane"}, {"name", "front"}, {"material", "wall"}, {"point_m", {0, 0, 0}}, {"normal", {0, 1, 0}}},
      {{"kind", "plane"}, {"name", "back"}, {"material", "wall"}, {"point_m", {0, c.width_m, 0}}, {"normal", {0, -1, 0}}}});
  Json fibres = Json::array();
  for (auto grp : groups) {
    if (strain_break) grp.scene["strain_at_break"] = *strain_break;
    fibres.push_back(grp.scene);
  }
  Json supports = Json::array({{{"nodes", "all"}, {"dofs", {"y"}}, {"motion", "fixed"}}});
  if (c.left_end_fixed) supports.push_back({{"nodes", "edge"}, {"edge", "xmin"}, {"motion", "fixed"}});
  if (c.right_end_fixed) supports.push_back({{"nodes", "edge"}, {"edge", "xmax"}, {"motion", "fixed"}});
  sc["sheets"] = Json::array({{{"name", "geosynthetic"},
                               {"mesh", {{"kind", "rectangle"}, {"origin_m", {c.sheet_left_m, 0, 0}},
                                         {"size_m", {c.sheet_length_m, c.width_m}}, {"element_size_m", c.element_size_m}}},
                               {"fibres", fibres},
                               {"areal_mass_kg_per_m2", areal_mass},
                               {"thickness_m", e},
                               {"mass_scaling", mass_scaling},
                               {"supports", supports},
                               {"interface", {{"upper_friction_angle_deg", c.upper_friction_deg},
                                              {"lower_friction_angle_deg", c.lower_friction_deg},
                                              {"E_ni_N_per_m3", c.E_ni_N_per_m3}, {"E_ti_N_per_m3", c.E_ti_N_per_m3}}}}});
  sc["time_step"] = {{"safety_factor", safety}};
  Json region;
  if (c.circular) {
    region = {{"kind", "vertical_cylinder"}, {"centre_m", {c.cavity_centre_m(), c.cavity_centre_y_m}},
              {"radius_m", 0.5 * c.cavity_width_m}};
  } else {
    region = {{"kind", "box"}, {"min_m", {c.cavity_left_m, -D, z_sub - D}},
              {"max_m", {c.cavity_right_m(), c.width_m + D, z_sub + D}}};
  }
  c.lowering_speed_m_per_s = collapse.lowering_speed;
  c.lowering_depth_m = collapse.lowering_depth;
  const bool lowered = c.lowering_speed_m_per_s > 0;
  c.stage_names = {"deposition", "equilibrium", "collapse"};
  c.stage_damping = {deposition.alpha, equilibrium.alpha, collapse.alpha};
  if (lowered) {
    c.stage_names.insert(c.stage_names.begin() + 2, "lowering");
    c.stage_damping.insert(c.stage_damping.begin() + 2, collapse.alpha);
  }
  c.collapse_damping = collapse.alpha;
  c.collapse_stage = lowered ? "lowering" : "collapse";
  // A scene stage's damping holds until a later stage sets it, the sheet's own too: when
  // one compare stage gives sheet_local_alpha, the others say theirs (their local_alpha),
  // so that "unset" means "as the particles" in every stage, not "as the stage before".
  if (deposition.sheet_alpha || equilibrium.sheet_alpha || collapse.sheet_alpha)
    for (StageSettings* st : {&deposition, &equilibrium, &collapse})
      if (!st->sheet_alpha) st->sheet_alpha = st->alpha;
  sc["stages"] = Json::array({
      stage_json("deposition", Json::array({{{"kind", "set_friction"}, {"material", "fill"}, {"friction_coefficient", c.deposition_friction}}}),
                 deposition, false),
      stage_json("equilibrium", Json::array({{{"kind", "set_friction"}, {"material", "fill"}, {"friction_coefficient", c.mu}}}),
                 equilibrium, false)});
  Json removal_region = region;
  if (lowered) {
    // The lowering: the supports go down at the given speed for depth / speed, the
    // collapse's damping; then the collapse removes them where they went (the box
    // reaches the depth) and runs to rest. Displacements are measured from its start.
    StageSettings lowering = collapse;
    lowering.run = {{"time_s", c.lowering_depth_m / c.lowering_speed_m_per_s}};
    sc["stages"].push_back(stage_json("lowering",
                                      Json::array({{{"kind", "lower_support"}, {"material", "subsoil"}, {"region", region},
                                                    {"speed_m_per_s", c.lowering_speed_m_per_s},
                                                    {"depth_m", c.lowering_depth_m}}}),
                                      lowering, true));
    if (!c.circular) removal_region["min_m"][2] = z_sub - D - c.lowering_depth_m;  // a cylinder has no height
  }
  sc["stages"].push_back(stage_json(
      "collapse", Json::array({{{"kind", "remove_particles"}, {"material", "subsoil"}, {"region", removal_region}}}),
      collapse, !lowered));
  sc["threads"] = cfg.threads;
  if (!c.prepared_from.empty()) {
    sc["restart_from"] = c.prepared_from;
    sc["start_stage"] = c.collapse_stage;
  }
  sc["output"] = {{"directory", "simulation"}, {"vtu_every_steps", vtu_every}, {"csv_every_steps", csv_every}};

  check_prepared_embankment(cfg, errors);
  errors.throw_if_any(source);

  if (validate_scene) {
    try {
      (void)read_scene_config(sc, (std::filesystem::path(base_dir) / "scene.json").string());
    } catch (const InputError& ex) {
      throw InputError(source + ": the derived scene is invalid:\n" +
                       remap_errors(ex.what(), "scene.json",
                                    {{"/materials/0", "/numerical/micro_parameters"},
                                     {"/sources", "/subsoil"},
                                     {"/sources/" + std::to_string(fill_source), "/numerical/particles"},
                                     {"/sheets/0/fibres", "/sheet/fibres"},
                                     {"/sheets/0/interface", "/interfaces"},
                                     {"/sheets/0/mesh", "/numerical/sheet_element_size_m"},
                                     {"/time_step", "/numerical/time_step_safety_factor"},
                                     {"/restart_from", "/numerical/prepared_from"},
                                     {"/stages/0", "/numerical/deposition"},
                                     {"/stages/1", "/numerical/equilibrium"},
                                     {"/stages/2", "/numerical/collapse"},
                                     {"/stages/3", "/numerical/collapse"}}));
    }
  }
  return cfg;
}

Json resolve_compare_config_json(const Json& doc, const std::string& source) {
  return read_compare_config(doc, source).resolved;
}

}  // namespace voidspan::cli
