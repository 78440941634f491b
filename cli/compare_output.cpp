#include "compare_output.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "design_output.h"

namespace voidspan::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = std::numbers::pi / 180.0;

double max_of(const std::vector<double>& v) {
  double m = -std::numeric_limits<double>::infinity();
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, x);
  return m;
}

/// The row quantity `v` at x (from the sheet's left end), and one bin into the anchorage.
struct EdgeValues {
  double left, right, left_anchor, right_anchor;
};
EdgeValues at_edges(const CompareCase& c, const SheetProfile& p, const std::vector<double>& v) {
  const double xl = c.cavity_left_m - c.sheet_left_m, xr = c.cavity_right_m() - c.sheet_left_m;
  return {p.at(v, xl), p.at(v, xr), p.at(v, xl - c.profile_bin_m), p.at(v, xr + c.profile_bin_m)};
}

/// Four significant digits, for the report's tables.
std::string sig(double v) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string num(double v) { return std::isfinite(v) ? format_number(v) : std::string(); }

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << v;
  return s.str();
}

}  // namespace

Json numerical_json(const CompareCase& c, const SheetProfile& p, const CompareRun& run, const NumericalExtras& x) {
  Json j = Json::object();
  double sag = 0;
  for (double s : p.node_sag_m) sag = std::max(sag, s);
  put_number(j, "sag_m", sag);
  put_number(j, "strain_max", max_of(p.strain));
  put_number(j, "strain_centre", p.at(p.strain, c.cavity_centre_m() - c.sheet_left_m));
  put_number(j, "T_max_kN_per_m", max_of(p.tension_N_per_m) * 1e-3);
  const EdgeValues T = at_edges(c, p, p.tension_N_per_m);
  put_number(j, "T_edge_left_kN_per_m", T.left * 1e-3);
  put_number(j, "T_edge_right_kN_per_m", T.right * 1e-3);
  put_number(j, "T_anchor_left_kN_per_m", T.left_anchor * 1e-3);
  put_number(j, "T_anchor_right_kN_per_m", T.right_anchor * 1e-3);
  // Towards the cavity positive, as the design's U_left and U_right.
  const EdgeValues u = at_edges(c, p, p.horizontal_displacement_m);
  put_number(j, "edge_displacement_left_m", u.left);
  put_number(j, "edge_displacement_right_m", -u.right);
  put_number(j, "surface_settlement_m", x.surface_settlement_m);
  put_number(j, "expansion_coefficient", x.expansion_coefficient);
  if (!x.expansion_note.empty()) j["expansion_coefficient_note"] = x.expansion_note;
  put_number(j, "preparation_wall_time_s", x.preparation_wall_s);
  put_number(j, "collapse_wall_time_s", run.collapse_wall_s);
  put_number(j, "fill_height_m", x.fill_height_m);
  put_number(j, "porosity", x.porosity);
  put_number(j, "fill_porosity", x.fill.porosity);
  j["fill_porosity_definition"] = fill_porosity_definition(c);
  j["fill_control_volume"] = {{"min_m", {x.fill.box.lo[0], x.fill.box.lo[1], x.fill.box.lo[2]}},
                              {"max_m", {x.fill.box.hi[0], x.fill.box.hi[1], x.fill.box.hi[2]}}};
  Json prep = {{"target_porosity", c.porosity}, {"tolerance", c.porosity_tolerance},
               {"deposition_friction", c.deposition_friction},
               {"method", x.fill_search.ran ? "searched on a column" : c.prepared_from.empty() ? "given" : "prepared_from"}};
  if (x.fill_search.ran) {
    Json trials = Json::array();
    for (const auto& t : x.fill_search.trials)
      trials.push_back({{"deposition_friction", t.friction}, {"porosity", t.porosity}, {"steps", t.steps}, {"wall_time_s", t.wall_s}});
    prep["column"] = {{"length_m", x.fill_search.column_length_m}, {"clusters", x.fill_search.column_clusters},
                      {"sheet", x.fill_search.column_sheet}, {"bed_gap_m", x.fill_search.bed_gap_m}, {"trials", trials},
                      {"met", x.fill_search.met}, {"wall_time_s", x.fill_search.wall_s}};
  }
  if (!x.fill_warning.empty()) prep["warning"] = x.fill_warning;
  j["fill_preparation"] = prep;
  put_number(j, "dt_s", x.dt_s);
  put_number(j, "sheet_mass_scaling", x.sheet_mass_scaling);
  j["particles"] = x.particles;
  j["clusters"] = x.clusters;
  j["sheet_contacts_upper"] = p.upper_contacts;
  j["sheet_contacts_lower"] = p.lower_contacts;
  Json stages = Json::array();
  for (const auto& s : run.stages)
    stages.push_back({{"name", s.name}, {"steps", s.steps}, {"simulated_time_s", s.simulated_s},
                      {"wall_time_s", s.wall_s}, {"stop_reason", s.stop_reason},
                      {"removed_particles", s.removed_particles}});
  j["stages"] = stages;
  j["micro_parameters"] = {{"normal_stiffness_N_per_m", c.k_n}, {"tangential_stiffness_N_per_m", c.k_t},
                           {"friction_coefficient", c.mu}, {"source", c.micro_provenance}};
  j["particle_model"] = {{"clusters", c.cluster_count}, {"diameter_min_m", c.diameter_min_m},
                         {"diameter_max_m", c.diameter_max_m}, {"scaled", c.scaled_particles}};
  Json damping = Json::object();
  for (std::size_t k = 0; k < c.stage_names.size(); ++k) damping[c.stage_names[k]] = c.stage_damping[k];
  j["local_damping"] = damping;
  // How the support went: lowered at a rate (its speed and depth), or removed at once.
  j["support_lowering"] = c.lowering_speed_m_per_s > 0
                              ? Json{{"speed_m_per_s", c.lowering_speed_m_per_s}, {"depth_m", c.lowering_depth_m}}
                              : Json(nullptr);
  return j;
}

Json differences_json(const Json& analytical, const Json& numerical) {
  Json d = Json::object();
  for (auto it = numerical.begin(); it != numerical.end(); ++it) {
    if (!it->is_number() || !analytical.contains(it.key()) || !analytical[it.key()].is_number()) continue;
    const double a = analytical[it.key()].get<double>(), n = it->get<double>();
    Json e = Json::object();
    e["analytical"] = a;
    e["numerical"] = n;
    put_number(e, "absolute", n - a);
    put_number(e, "relative", a != 0 ? (n - a) / std::abs(a) : kNaN);
    d[it.key()] = e;
  }
  return d;
}

std::string sheet_profile_csv(const CompareCase& c, const SheetProfile& p) {
  std::ostringstream out;
  out << "x_m,x_from_cavity_centre_m,sag_m,horizontal_displacement_m,strain,tension_kN_per_m,"
         "normal_stress_upper_kPa,shear_stress_upper_kPa,normal_stress_lower_kPa,shear_stress_lower_kPa\n";
  const double xc = c.cavity_centre_m() - c.sheet_left_m;
  for (std::size_t k = 0; k < p.x_m.size(); ++k) {
    out << num(p.x_m[k]) << ',' << num(p.x_m[k] - xc) << ',' << num(p.sag_m[k]) << ','
        << num(p.horizontal_displacement_m[k]) << ',' << num(p.strain[k]) << ',' << num(p.tension_N_per_m[k] * 1e-3)
        << ',' << num(p.normal_upper_Pa[k] * 1e-3) << ',' << num(p.shear_upper_Pa[k] * 1e-3) << ','
        << num(p.normal_lower_Pa[k] * 1e-3) << ',' << num(p.shear_lower_Pa[k] * 1e-3) << '\n';
  }
  return out.str();
}

std::string numerical_profile_csv(const CompareCase& c, const SheetProfile& p) {
  analytical::Profile q;
  const double xc = c.cavity_centre_m() - c.sheet_left_m;
  for (std::size_t k = 0; k < p.x_m.size(); ++k) {
    q.x_m.push_back(p.x_m[k] - xc);
    q.strain.push_back(p.strain[k]);
    q.tension_N_per_m.push_back(p.tension_N_per_m[k]);
    q.horizontal_displacement_m.push_back(p.horizontal_displacement_m[k]);
    q.sag_m.push_back(p.sag_m[k]);
  }
  std::ostringstream out;
  out << "x_m,strain,tension_kN_per_m,horizontal_displacement_m,sag_m\n";
  for (std::size_t i = 0; i < q.x_m.size(); ++i)
    out << num(q.x_m[i]) << ',' << num(q.strain[i]) << ',' << num(q.tension_N_per_m[i] * 1e-3) << ','
        << num(q.horizontal_displacement_m[i]) << ',' << num(q.sag_m[i]) << '\n';
  return out.str();
}

std::vector<PlotJob> stress_plot_jobs(const CompareCase& c, const SheetProfile& p, const analytical::DesignResult& r) {
  const double xc = c.cavity_centre_m() - c.sheet_left_m;
  const double x0 = -xc, x1 = c.sheet_length_m - xc, half = 0.5 * c.cavity_width_m;
  const auto series = [&](const std::string& label, double colour, const std::vector<double>& v) {
    ChartLine l{label, colour, {}};
    for (std::size_t k = 0; k < p.x_m.size(); ++k)
      if (std::isfinite(v[k])) l.points.emplace_back(p.x_m[k] - xc, v[k] * 1e-3);
    return l;
  };
  const auto level = [](const std::string& label, double colour, double a, double b, double y) {
    return ChartLine{label, colour, {{a, y * 1e-3}, {b, y * 1e-3}}};
  };
  const double q0 = r.q0_Pa, q = r.q_Pa;
  const double tu = std::tan(c.upper_friction_deg * kDeg), tl = std::tan(c.lower_friction_deg * kDeg);
  std::vector<ChartLine> normal = {series("numerical_upper", 0, p.normal_upper_Pa),
                                   series("numerical_lower", 1, p.normal_lower_Pa),
                                   level("gammaH_anchorages", 2, x0, -half, q0), level("gammaH_anchorages", 2, half, x1, q0),
                                   level("q_over_cavity_(Terzaghi)", 3, -half, half, q)};
  std::vector<ChartLine> shear = {series("numerical_upper", 0, p.shear_upper_Pa),
                                  series("numerical_lower", 1, p.shear_lower_Pa),
                                  level("+-gammaH_tan(delta_upper)", 2, x0, x1, q0 * tu),
                                  level("+-gammaH_tan(delta_upper)", 2, x0, x1, -q0 * tu),
                                  level("+-gammaH_tan(delta_lower)", 3, x0, x1, q0 * tl),
                                  level("+-gammaH_tan(delta_lower)", 3, x0, x1, -q0 * tl)};
  const std::string prefix = c.title.empty() ? std::string() : c.title + ": ";
  return {chart_plot_job("compare_normal_stress", prefix + "normal stress on each face of the sheet",
                         "x from the cavity centre (m)", "normal stress (kPa, compression)", "series", normal),
          chart_plot_job("compare_shear_stress", prefix + "shear stress on each face (force on the sheet along +x)",
                         "x from the cavity centre (m)", "shear stress (kPa)", "series", shear)};
}

std::string compare_report_md(const CompareConfig& cfg, const std::string& source, const Json& analytical,
                              const Json& numerical, const Json& differences, const std::vector<std::string>& files) {
  const CompareCase& c = cfg.c;
  std::ostringstream o;
  o << "# voidspan compare: " << (c.title.empty() ? source : c.title) << "\n\n"
    << "Config: `" << source << "`. The analytical design ran on `design_input.json`, the FEM-DEM model on "
    << "`scene.json` (both derived from the config; rerun either alone with `voidspan design` / "
    << "`voidspan simulate`).\n\n## Side by side\n\n"
    << "| quantity | analytical | numerical | numerical - analytical | relative |\n|---|---|---|---|---|\n";
  for (auto it = differences.begin(); it != differences.end(); ++it) {
    const Json& d = *it;
    const auto cell = [&](const char* k) { return d.contains(k) && d[k].is_number() ? sig(d[k].get<double>()) : "n/a"; };
    o << "| `" << it.key() << "` | " << cell("analytical") << " | " << cell("numerical") << " | " << cell("absolute")
      << " | " << (d.contains("relative") && d["relative"].is_number() ? fixed(100 * d["relative"].get<double>(), 1) + " %" : "n/a")
      << " |\n";
  }
  const auto nval = [&](const char* k) { return numerical.contains(k) && numerical[k].is_number() ? numerical[k].get<double>() : kNaN; };
  o << "\nNumerical only: tension at the cavity edges " << fixed(nval("T_edge_left_kN_per_m"), 2) << " / "
    << fixed(nval("T_edge_right_kN_per_m"), 2) << " kN/m (left / right), " << format_number(c.profile_bin_m)
    << " m into the anchorages " << fixed(nval("T_anchor_left_kN_per_m"), 2) << " / " << fixed(nval("T_anchor_right_kN_per_m"), 2)
    << " kN/m; fill as deposited " << fixed(nval("fill_height_m"), 3) << " m high, porosity " << fixed(nval("porosity"), 3)
    << " over the whole layer and **" << fixed(nval("fill_porosity"), 4) << " in its control volume** (designed "
    << format_number(c.fill_height_m) << " m at " << format_number(c.porosity) << " +- " << format_number(c.porosity_tolerance)
    << "; deposition friction " << format_number(c.deposition_friction) << ", "
    << numerical["fill_preparation"].value("method", std::string()) << "). fill_porosity: "
    << numerical.value("fill_porosity_definition", std::string()) << ".\n"
    << "Wall time: preparation " << fixed(nval("preparation_wall_time_s"), 1) << " s, collapse "
    << fixed(nval("collapse_wall_time_s"), 1) << " s.\n";

  o << "\n## Why they differ (the assumptions)\n\n";
  if (numerical["fill_preparation"].contains("warning"))
    o << "- **Porosity**: " << numerical["fill_preparation"]["warning"].get<std::string>() << ".\n";
  o << "- **Cavity edges**: ";
  if (c.circular || c.subsoil_per_segment) {
    o << (c.circular ? "the subsoil spheres whose centre lies in the circle are removed (its edge rounded to the lattice's "
                       "cells, at most half a spacing); both sides use the given diameter.\n"
                     : "the subsoil lattices end on the given edges (layout per_segment): both sides use the given cavity.\n");
  } else {
    o << "the subsoil lattice is uniform (spacing " << sig(c.subsoil_spacing_m)
      << " m, independent of the cavity, so a prepared embankment serves other cavities); the collapse removes the "
         "spheres whose centre lies over the given cavity [" << sig(c.given_cavity_left_m) << ", "
      << sig(c.given_cavity_left_m + c.given_cavity_width_m) << "] m, so the model's cavity is [" << sig(c.cavity_left_m)
      << ", " << sig(c.cavity_right_m()) << "] m (each edge on the nearest cell boundary, at most half a spacing off): "
      << "width " << sig(c.cavity_width_m) << " m against " << sig(c.given_cavity_width_m)
      << " m given. The design input uses the model's cavity, so both sides compute the same case.\n";
  }
  o
    << "- **No friction over the cavity in the analytical method** (physics.md decision 8): the Briançon-Villard "
       "method loads the sheet over the cavity with the Terzaghi q and no shear; the model has the particles' "
       "friction on the sheet there (see compare_shear_stress.*), which carries part of the load to the edges.\n"
    << "- **Mobilisation displacement**: the analytical anchorage mobilises friction linearly up to U0 = "
    << format_number(c.mobilisation_displacement_m) << " m; in the model the interface's tangential stiffness E_ti = "
    << format_number(c.E_ti_N_per_m3) << " N/m3 reaches full friction after about tan(delta) sigma_n / E_ti (≈ "
    << sig(std::tan(c.upper_friction_deg * kDeg) * c.unit_weight_N_per_m3 * c.fill_height_m / c.E_ti_N_per_m3)
    << " m at gamma H): the numerical anchorages are stiffer, the edge displacements smaller.\n"
    << "- **Expansion coefficient**: given as C_e = " << format_number(c.expansion_coefficient)
    << " to the analytical settlement rule; the model's own is measured ("
    << (numerical.contains("expansion_coefficient") && numerical["expansion_coefficient"].is_number()
            ? format_number(numerical["expansion_coefficient"].get<double>())
            : std::string("not measured: ") + numerical.value("expansion_coefficient_note", std::string("n/a")))
    << ").\n"
    << "- **Plane strain vs the model's width**: the analytical method is plane strain; the model is "
    << format_number(c.width_m) << " m wide between frictional walls (" << format_number(c.wall_friction_deg)
    << " deg as a material; a wall contact uses min(mu_wall, mu_fill) = "
    << format_number(std::min(std::tan(c.wall_friction_deg * kDeg), c.mu))
    << "), which hold part of the collapsing soil up.\n"
    << "- **Particle scaling** (decision 1): " << c.cluster_count << " two-sphere clusters, D in ["
    << sig(c.diameter_min_m) << ", " << sig(c.diameter_max_m) << "] m"
    << (c.scaled_particles ? " (scaled so that the count fills the layer at the porosity)" : " (the gradation as given)")
    << "; " << sig(c.fill_height_m / c.diameter_max_m) << " largest particles over the fill height.\n"
    << "- **Damping**: Cundall local damping";
  for (std::size_t k = 0; k < c.stage_names.size(); ++k)
    o << (k ? ", " : " ") << c.stage_names[k] << " " << format_number(c.stage_damping[k]);
  if (c.lowering_speed_m_per_s > 0)
    o << "; the support over the cavity was lowered at " << format_number(c.lowering_speed_m_per_s) << " m/s by "
      << format_number(c.lowering_depth_m) << " m before it was removed (a trapdoor lowered at a controlled rate, "
         "docs/compare.md \"The lowered trapdoor\").\n";
  else
    o << "; the support over the cavity was removed at once: the collapse is dynamic, and its damping shapes the "
         "arching (numerical.collapse.support_lowering lowers it at a controlled rate).\n";
  o
    << "- **Sheet stiffness**: the analytical J = " << format_number(c.design_stiffness_N_per_m * 1e-3)
    << " kN/m (the fibre groups marked in_design_stiffness); the model's sheet has "
    << format_number(c.sheet_plane_strain_stiffness_N_per_m * 1e-3) << " kN/m along x (decision 3), mass scaling "
    << (numerical.contains("sheet_mass_scaling") ? numerical["sheet_mass_scaling"].dump() : "n/a") << ".\n"
    << "- **End conditions**: a fixed end has no analytical counterpart; it is designed as an infinite anchorage "
       "(the displacement vanishes far from the edge).\n";
  if (c.left_end_fixed || c.right_end_fixed)
    o << "  Here the " << (c.left_end_fixed ? (c.right_end_fixed ? "both ends are" : "left end is") : "right end is")
      << " fixed.\n";

  o << "\n## Numerical model\n\n"
    << "- micro-parameters k_n = " << format_number(c.k_n) << " N/m, k_t = " << format_number(c.k_t)
    << " N/m, mu = " << format_number(c.mu) << "; from: " << c.micro_provenance << "\n"
    << "- subsoil: spheres of " << format_number(c.subsoil_diameter_m) << " m, vertical only, on "
    << format_number(c.subsoil_modulus_Pa) << " Pa over " << format_number(c.subsoil_thickness_m) << " m\n"
    << "- sheet elements " << format_number(c.element_size_m) << " m; stresses averaged over " << format_number(c.profile_bin_m)
    << " m windows across the width\n";
  if (numerical.contains("time_step") && numerical["time_step"].contains("limited_by")) {
    const Json& t = numerical["time_step"];
    o << "- time step " << format_number(t["dt_s"].get<double>()) << " s, limited by "
      << t["limited_by"].get<std::string>();
    if (t["particle_body"].is_string() && t["limited_by"] == "particles") o << " (" << t["particle_body"].get<std::string>() << ")";
    o << " (`numerical.time_step` in result.json has every part's limit)\n";
  }
  if (!c.prepared_from.empty())
    o << "- preparation: reused from `" << c.prepared_from
      << "` (the deposition and equilibrium are that run's; preparation_wall_time_s here is 0)\n";
  o << "- stages:";
  if (numerical.contains("stages"))
    for (const auto& s : numerical["stages"])
      o << " " << s["name"].get<std::string>() << " (" << s["steps"].dump() << " steps, " << s["stop_reason"].get<std::string>()
        << ", removed " << s["removed_particles"].dump() << ")";
  o << "\n\n## Analytical\n\nStatus `" << analytical.value("status", std::string("?")) << "`; the full result is under "
    << "`analytical` in result.json.\n\n## Files\n\n";
  for (const auto& f : files) o << "- `" << f << "`\n";
  return o.str();
}

}  // namespace voidspan::cli
