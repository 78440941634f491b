#include "design_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

#include "version.h"

namespace voidspan::cli {
namespace {

namespace an = voidspan::analytical;

constexpr double kN = 1e-3;  // N -> kN, Pa -> kPa
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinite = std::numeric_limits<double>::infinity();

std::string cell(double v) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5g", v);
  return buf;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

Json side_json(const an::AnchorSideResult& s) {
  Json o = Json::object();
  o["regime"] = an::to_string(s.regime);
  for (const auto& f : side_scalar_fields()) put_number(o, f.key, side_value(f, s));
  return o;
}

Json check_json(const an::CheckResult& c, const char* missing) {
  Json o = Json::object();
  o["name"] = c.name;
  o["formula"] = c.formula;
  o["unit"] = c.unit;
  put_number(o, "value", c.value, missing);
  put_number(o, "limit", c.limit);
  put_number(o, "margin", c.margin, missing);
  o["passed"] = c.passed;
  return o;
}

}  // namespace

const std::vector<ScalarField>& design_scalar_fields() {
  using R = an::DesignResult;
  static const std::vector<ScalarField> fields = {
      {"K", [](const R& r) { return r.K; }},
      {"q_kPa", [](const R& r) { return r.q_Pa * kN; }},
      {"q0_kPa", [](const R& r) { return r.q0_Pa * kN; }},
      {"overburden_kPa", [](const R& r) { return r.overburden_Pa * kN; }},
      {"tau_max_kPa", [](const R& r) { return r.tau_max_Pa * kN; }},
      {"T_p_kN_per_m", [](const R& r) { return r.T_p_N_per_m * kN; }},
      {"sag_m", [](const R& r) { return r.sag_m; }, FieldKind::equilibrium},
      {"T_H_kN_per_m", [](const R& r) { return r.T_H_N_per_m * kN; }, FieldKind::equilibrium},
      {"edge_angle_deg", [](const R& r) { return r.edge_angle_rad * kDegPerRad; }, FieldKind::equilibrium},
      {"T_max_kN_per_m", [](const R& r) { return r.T_max_N_per_m * kN; }, FieldKind::equilibrium},
      {"T_anchor_kN_per_m", [](const R& r) { return r.T_anchor_N_per_m * kN; }, FieldKind::equilibrium},
      {"edge_friction_coefficient", [](const R& r) { return r.edge_friction_coefficient; }},
      {"arc_length_m", [](const R& r) { return r.arc_length_m; }, FieldKind::equilibrium},
      {"unstretched_length_m", [](const R& r) { return r.unstretched_length_m; }, FieldKind::equilibrium},
      {"strain_max", [](const R& r) { return r.strain_max; }, FieldKind::equilibrium},
      {"strain_centre", [](const R& r) { return r.strain_centre; }, FieldKind::equilibrium},
      {"strain_anchor", [](const R& r) { return r.strain_anchor; }, FieldKind::equilibrium},
      {"edge_displacement_left_m", [](const R& r) { return r.left.edge_displacement_m; }, FieldKind::equilibrium},
      {"edge_displacement_right_m", [](const R& r) { return r.right.edge_displacement_m; }, FieldKind::equilibrium},
      {"surface_settlement_m", [](const R& r) { return r.surface_settlement_m; }, FieldKind::equilibrium},
      {"surface_settlement_raw_m", [](const R& r) { return r.surface_settlement_raw_m; }, FieldKind::equilibrium},
      {"settlement_plane_parabolic_m", [](const R& r) { return r.settlement_plane_parabolic_m; }, FieldKind::equilibrium},
      {"settlement_axisym_parabolic_m", [](const R& r) { return r.settlement_axisym_parabolic_m; }, FieldKind::equilibrium},
      {"settlement_plane_uniform_m", [](const R& r) { return r.settlement_plane_uniform_m; }, FieldKind::equilibrium},
      {"surface_trough_width_m", [](const R& r) { return r.surface_trough_width_m; }},
      {"required_stiffness_kN_per_m",
       [](const R& r) { return r.required_stiffness_N_per_m ? *r.required_stiffness_N_per_m * kN : kNotApplicable; }},
      {"bs8006_lambda", [](const R& r) { return r.bs8006_lambda; }},
      // 0 in the result means no tensile strength was given: not applicable.
      {"design_strength_kN_per_m",
       [](const R& r) { return r.design_strength_N_per_m > 0 ? r.design_strength_N_per_m * kN : kNotApplicable; }},
      {"root_iterations", [](const R& r) { return static_cast<double>(r.root_iterations); }, FieldKind::count},
  };
  return fields;
}

const std::vector<SideField>& side_scalar_fields() {
  using S = an::AnchorSideResult;
  static const std::vector<SideField> fields = {
      {"length_m", [](const S& s) { return s.length_m ? *s.length_m : kInfinite; }},
      {"edge_displacement_m", [](const S& s) { return s.edge_displacement_m; }},
      {"mobilised_length_m", [](const S& s) { return s.mobilised_length_m; }},
      {"decay_length_m", [](const S& s) { return s.decay_length_m; }},
      {"free_end_displacement_m", [](const S& s) { return s.free_end_displacement_m; }},
      {"capacity_kN_per_m", [](const S& s) { return s.capacity_N_per_m * kN; }},
      {"pullout_safety_factor", [](const S& s) { return s.pullout_safety_factor; }},
      {"sliding_m", [](const S& s) { return s.sliding_m; }},
  };
  return fields;
}

double field_value(const ScalarField& f, const an::DesignResult& r) {
  const bool no_state = f.kind == FieldKind::equilibrium && !an::has_equilibrium(r.status);
  return no_state ? kNotApplicable : f.get(r);
}

const char* missing_note(const an::DesignResult& r) {
  return r.status == an::Status::no_solution ? "no solution" : "not applicable";
}

double side_value(const SideField& f, const an::AnchorSideResult& s) {
  return s.regime == an::Regime::none ? kNotApplicable : f.get(s);
}

void put_number(Json& obj, const std::string& key, double v, const char* nan_note) {
  if (std::isfinite(v)) {
    obj[key] = v;
    return;
  }
  obj[key] = nullptr;
  obj[key + "_note"] = std::isnan(v) ? nan_note : (v > 0 ? "infinite" : "minus infinity");
}

Json design_result_json(const an::DesignResult& r) {
  Json o = Json::object();
  o["method"] = an::to_string(r.method);
  o["status"] = an::to_string(r.status);
  o["status_reason"] = r.status_reason;
  for (const auto& f : design_scalar_fields()) {
    if (f.kind == FieldKind::count) o[f.key] = static_cast<long long>(f.get(r));
    else put_number(o, f.key, field_value(f, r), f.kind == FieldKind::equilibrium ? missing_note(r) : kNotApplicableNote);
  }
  // A d_s clamped at 0 says why next to it (the raw balance is surface_settlement_raw_m).
  if (an::has_equilibrium(r.status) && !r.surface_settlement_note.empty())
    o["surface_settlement_m_note"] = r.surface_settlement_note;
  o["left"] = side_json(r.left);
  o["right"] = side_json(r.right);
  o["checks"] = Json::array();
  for (const auto& c : r.checks) o["checks"].push_back(check_json(c, missing_note(r)));
  o["checks_note"] = "value and limit are in SI units (see each check's unit; empty = dimensionless); margin = 1 - value/limit";
  o["assumptions"] = r.assumptions;
  return o;
}

Json design_document_json(const DesignConfig& cfg, const std::vector<an::DesignResult>& results) {
  Json doc = Json::object();
  doc["voidspan_version"] = kVersion;
  if (!cfg.title.empty()) doc["title"] = cfg.title;
  if (cfg.method_name == "all") {
    doc["method"] = "all";
    for (const auto& r : results) doc[an::to_string(r.method)] = design_result_json(r);
    doc["skipped"] = cfg.skipped;
  } else {
    for (const auto& r : results) doc.update(design_result_json(r));
  }
  if (!cfg.warnings.empty()) doc["config_warnings"] = cfg.warnings;
  doc["inputs"] = cfg.resolved;
  return doc;
}

std::string design_summary_text(const DesignConfig& cfg, const std::vector<an::DesignResult>& results) {
  // Rows worth a glance; the full set is in --json / result.json.
  static const std::vector<std::string> kRows = {
      "q_kPa", "sag_m", "T_H_kN_per_m", "edge_angle_deg", "T_max_kN_per_m", "T_anchor_kN_per_m",
      "strain_max", "strain_centre", "strain_anchor", "edge_displacement_left_m",
      "edge_displacement_right_m", "surface_settlement_m", "required_stiffness_kN_per_m"};
  constexpr std::size_t kLabel = 30, kCol = 18;
  std::ostringstream out;
  if (!cfg.title.empty()) out << cfg.title << "\n";
  out << pad("", kLabel);
  for (const auto& r : results) out << pad(an::to_string(r.method), kCol);
  out << "\n" << pad("status", kLabel);
  for (const auto& r : results) out << pad(an::to_string(r.status), kCol);
  out << "\n";
  for (const auto& f : design_scalar_fields()) {
    if (std::find(kRows.begin(), kRows.end(), f.key) == kRows.end()) continue;
    out << pad(f.key, kLabel);
    for (const auto& r : results) out << pad(cell(field_value(f, r)), kCol);
    out << "\n";
  }
  for (const char* side : {"left", "right"}) {
    const auto pick = [&](const an::DesignResult& r) -> const an::AnchorSideResult& {
      return side[0] == 'l' ? r.left : r.right;
    };
    out << pad(std::string(side) + ".regime", kLabel);
    for (const auto& r : results) out << pad(an::to_string(pick(r).regime), kCol);
    out << "\n";
    for (const auto& f : side_scalar_fields()) {
      const std::string key = f.key;
      if (key != "mobilised_length_m" && key != "pullout_safety_factor") continue;
      out << pad(std::string(side) + "." + key, kLabel);
      for (const auto& r : results) out << pad(cell(side_value(f, pick(r))), kCol);
      out << "\n";
    }
  }
  for (const auto& r : results) {
    for (const auto& c : r.checks) {
      out << "check " << an::to_string(r.method) << "/" << c.name << ": "
          << (c.passed ? "pass" : "FAIL") << ", margin " << cell(c.margin) << "\n";
    }
    if (!r.status_reason.empty()) out << "note " << an::to_string(r.method) << ": " << r.status_reason << "\n";
    if (an::has_equilibrium(r.status) && !r.surface_settlement_note.empty())
      out << "note " << an::to_string(r.method) << ": " << r.surface_settlement_note << "\n";
  }
  for (const auto& s : cfg.skipped) out << "skipped " << s << "\n";
  return out.str();
}

}  // namespace voidspan::cli
