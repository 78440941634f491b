#include "design_config.h"

#include <array>
#include <numbers>
#include <optional>

#include "commands.h"
#include "version.h"

namespace voidspan::cli {
namespace {

namespace an = voidspan::analytical;

constexpr double kKilo = 1e3;  // kN -> N, kPa -> Pa, kN/m3 -> N/m3
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

constexpr std::array kMethods = {an::Method::briancon_villard, an::Method::fixed_ends,
                                 an::Method::giroud, an::Method::bs8006,
                                 an::Method::rafael_inverse};

constexpr std::array<Named<an::CavityShape>, 2> kShapes{
    {{"strip", an::CavityShape::strip}, {"circular", an::CavityShape::circular}}};
constexpr std::array<Named<an::ArchingModel>, 2> kArching{
    {{"terzaghi", an::ArchingModel::terzaghi}, {"none", an::ArchingModel::none}}};
constexpr std::array<Named<an::KRule>, 4> kKRules{{{"one", an::KRule::one},
                                                   {"rankine_active", an::KRule::rankine_active},
                                                   {"jaky", an::KRule::jaky},
                                                   {"krynine", an::KRule::krynine}}};
constexpr std::array<Named<an::EdgeFriction>, 4> kEdgeRules{
    {{"lower", an::EdgeFriction::lower},
     {"upper", an::EdgeFriction::upper},
     {"both", an::EdgeFriction::both},
     {"none", an::EdgeFriction::none}}};
constexpr std::array<Named<an::CavityStrain>, 3> kCavityStrain{
    {{"local", an::CavityStrain::local},
     {"uniform_TH", an::CavityStrain::uniform_TH},
     {"uniform_Tedge", an::CavityStrain::uniform_Tedge}}};
constexpr std::array<Named<an::SettlementRule>, 3> kSettlementRules{
    {{"plane_parabolic", an::SettlementRule::plane_parabolic},
     {"axisym_parabolic", an::SettlementRule::axisym_parabolic},
     {"plane_uniform", an::SettlementRule::plane_uniform}}};
constexpr std::array<Named<an::StrengthScheme>, 2> kSchemes{
    {{"iso_tr_20432", an::StrengthScheme::iso_tr_20432}, {"ebgeo", an::StrengthScheme::ebgeo}}};

std::optional<double> scaled(std::optional<double> v, double factor) {
  if (v) *v *= factor;
  return v;
}

// Angle rules: friction angles of soil are open at 0 (no arching otherwise),
// interface and draw angles may be 0; 90 deg is never meaningful.
const NumberRule kSoilAngle = NumberRule::open(0, 90);
const NumberRule kInterfaceAngle = NumberRule::right_open(0, 90);
const NumberRule kStrain = NumberRule::left_open(0, 1);  // fraction: 0.12 = 12 %
const NumberRule kReduction = NumberRule::closed(1, 100);  // reduction/partial factors >= 1
const NumberRule kLoadFactor = NumberRule::left_open(0, 10);
// Upper bounds beyond any physical sense (docs/config-design.md): a typo of a few zeros
// (a 1e7 m anchorage, a 9.2e18 m cavity) is refused with its field instead of being
// designed. The methods themselves stay bounded in time and memory beyond these.
const NumberRule kSpan = NumberRule::left_open(0, 1000);            // cavity, fill height, m
const NumberRule kAnchorLength = NumberRule::left_open(0, 10000);   // m
const NumberRule kSoilStress = NumberRule::closed(0, 1e5);          // cohesion, surcharge, kPa
const NumberRule kSheetForce = NumberRule::left_open(0, 1e7);       // J, T_char, kN/m

void read_cavity(ObjectReader r, an::CavityDef& c) {
  c.width_m = r.number("width_m", "m", kSpan);
  c.shape = r.enumeration("shape", kShapes).value_or(c.shape);
  r.finish();
}

void read_fill(ObjectReader r, an::FillDef& f) {
  f.height_m = r.number("height_m", "m", kSpan);
  f.unit_weight_N_per_m3 =
      kKilo * r.number("unit_weight_kN_per_m3", "kN/m3", NumberRule::left_open(0, 100));
  f.friction_angle_rad = kRadPerDeg * r.number("friction_angle_deg", "deg", kSoilAngle);
  f.cohesion_Pa = kKilo * r.number("cohesion_kPa", "kPa", kSoilStress, 0.0);
  f.surcharge_Pa = kKilo * r.number("surcharge_kPa", "kPa", kSoilStress, 0.0);
  f.expansion_coefficient =
      r.number("expansion_coefficient", "", NumberRule::right_open(1, 2));
  r.finish();
}

void read_arching(ObjectReader r, an::ArchingDef& a) {
  a.model = r.enumeration("model", kArching, a.model).value_or(a.model);
  std::optional<double> k_number;
  const std::string k = r.choice_or_number("K", names_of(kKRules), NumberRule::left_open(0, 10),
                                           "one", k_number);
  if (k_number) {
    a.k_rule = an::KRule::value;
    a.k_value = *k_number;
  } else {
    a.k_rule = value_of(kKRules, k).value_or(an::KRule::one);  // an unknown name is reported
  }
  r.finish();
}

void read_sheet(ObjectReader r, an::SheetDef& s) {
  s.stiffness_N_per_m = kKilo * r.number("stiffness_kN_per_m", "kN/m", kSheetForce);
  s.tensile_strength_N_per_m =
      scaled(r.optional_number("tensile_strength_kN_per_m", "kN/m", kSheetForce), kKilo);
  s.strain_at_break = r.optional_number("strain_at_break", "", kStrain);
  r.finish();
}

void read_interfaces(ObjectReader r, an::InterfaceDef& i) {
  i.upper_friction_angle_rad = kRadPerDeg * r.number("upper_friction_angle_deg", "deg", kInterfaceAngle);
  i.lower_friction_angle_rad = kRadPerDeg * r.number("lower_friction_angle_deg", "deg", kInterfaceAngle);
  i.mobilisation_displacement_m =
      r.number("mobilisation_displacement_m", "m", NumberRule::left_open(0, 1));
  r.finish();
}

void read_anchorage(ObjectReader r, an::AnchorageDef& a) {
  a.left_length_m = r.nullable_number("left_length_m", "m", kAnchorLength, "an infinite anchorage");
  a.right_length_m = r.nullable_number("right_length_m", "m", kAnchorLength, "an infinite anchorage");
  r.finish();
}

void read_options(ObjectReader r, an::OptionsDef& o) {
  std::optional<double> mu;
  const std::string edge = r.choice_or_number("edge_friction", names_of(kEdgeRules),
                                              NumberRule::right_open(0, 10), "lower", mu);
  if (mu) {
    o.edge_friction = an::EdgeFriction::value;
    o.edge_friction_value = *mu;
  } else {
    o.edge_friction = value_of(kEdgeRules, edge).value_or(an::EdgeFriction::lower);  // as K
  }
  o.cavity_strain = r.enumeration("cavity_strain", kCavityStrain, o.cavity_strain).value_or(o.cavity_strain);
  o.settlement_rule = r.enumeration("settlement_rule", kSettlementRules, o.settlement_rule).value_or(o.settlement_rule);
  o.quadrature_points = static_cast<int>(
      r.integer("quadrature_points", NumberRule::closed(8, 1024), o.quadrature_points));
  o.profile_step_m = r.number("profile_step_m", "m", NumberRule::closed(0.001, 10), o.profile_step_m);
  r.finish();
}

void read_checks(ObjectReader r, an::ChecksDef& c) {
  c.load_factor_fill = r.number("load_factor_fill", "", kLoadFactor, c.load_factor_fill);
  c.load_factor_surcharge = r.number("load_factor_surcharge", "", kLoadFactor, c.load_factor_surcharge);
  c.strength_scheme = r.enumeration("strength_scheme", kSchemes, c.strength_scheme).value_or(c.strength_scheme);
  c.rf_creep = r.number("rf_creep", "", kReduction, c.rf_creep);
  c.rf_installation = r.number("rf_installation", "", kReduction, c.rf_installation);
  c.rf_weathering = r.number("rf_weathering", "", kReduction, c.rf_weathering);
  c.rf_chemical = r.number("rf_chemical", "", kReduction, c.rf_chemical);
  c.material_factor = r.number("material_factor", "", kReduction, c.material_factor);
  c.a1 = r.number("ebgeo_a1_creep", "", kReduction, c.a1);
  c.a2 = r.number("ebgeo_a2_installation", "", kReduction, c.a2);
  c.a3 = r.number("ebgeo_a3_joints", "", kReduction, c.a3);
  c.a4 = r.number("ebgeo_a4_environment", "", kReduction, c.a4);
  c.a5 = r.number("ebgeo_a5_dynamic", "", kReduction, c.a5);
  c.strain_limit = r.optional_number("strain_limit", "", kStrain);
  c.settlement_limit_m = r.optional_number("settlement_limit_m", "m", NumberRule::positive());
  c.settlement_ratio_limit = r.optional_number("settlement_ratio_limit", "", NumberRule::left_open(0, 1));
  c.draw_angle_rad = kRadPerDeg * r.number("draw_angle_deg", "deg", kInterfaceAngle, 0.0);
  c.pullout_factor_required =
      r.number("pullout_factor_required", "", kReduction, c.pullout_factor_required);
  c.bs8006_lambda = r.number("bs8006_lambda", "", NumberRule::left_open(0, 2), c.bs8006_lambda);
  c.allowed_settlement_m = r.optional_number("allowed_settlement_m", "m", kSpan);
  r.finish();
}

/// Cheap cross-field sanity: combinations that are valid but rarely meant.
std::vector<std::string> config_warnings(const an::DesignInput& in) {
  std::vector<std::string> w;
  const bool circular = in.cavity.shape == an::CavityShape::circular;
  const bool plane_rule = in.options.settlement_rule != an::SettlementRule::axisym_parabolic;
  if (circular == plane_rule) {
    w.emplace_back(std::string("/options/settlement_rule: a ") + (circular ? "plane" : "axisymmetric") +
                   " rule with a " + (circular ? "circular" : "strip") + " cavity");
  }
  if (!circular && in.checks.bs8006_lambda != 1.0)
    w.emplace_back("/checks/bs8006_lambda: BS 8006 uses lambda = 1 for long (strip) voids");
  const an::ChecksDef& c = in.checks;
  const bool iso_set = c.rf_creep != 1 || c.rf_installation != 1 || c.rf_weathering != 1 || c.rf_chemical != 1;
  const bool ebgeo_set = c.a1 != 1 || c.a2 != 1 || c.a3 != 1 || c.a4 != 1 || c.a5 != 1;
  if (c.strength_scheme == an::StrengthScheme::ebgeo ? iso_set : ebgeo_set) {
    w.emplace_back(std::string("/checks/strength_scheme: is ") +
                   (c.strength_scheme == an::StrengthScheme::ebgeo ? "\"ebgeo\"; the rf_* factors are ignored"
                                                                   : "\"iso_tr_20432\"; the ebgeo_a* factors are ignored"));
  }
  return w;
}

}  // namespace

std::vector<std::string> design_method_names() {
  std::vector<std::string> names;
  for (auto m : kMethods) names.emplace_back(an::to_string(m));
  names.emplace_back("all");
  return names;
}

DesignConfig read_design_config(const Json& doc, const std::string& source) {
  // Another kind of config would drown the one useful message in missing-key errors.
  const auto kind = doc.find("kind");
  if (kind != doc.end() && kind->is_string() && kind->get<std::string>() != "design") {
    throw InputError(source + ": /kind: must be \"design\" for the design command, got \"" +
                     kind->get<std::string>() + "\"" +
                     (kind->get<std::string>() == "scene" ? " (run scenes with: voidspan simulate)" : ""));
  }
  ConfigErrors errors;
  DesignConfig cfg;
  ObjectReader top(&doc, "", errors, cfg.resolved);
  top.choice("kind", {"design"});
  // Accepted so that a written resolved_config.json can be run again; the value used
  // is always this build's version.
  top.string("voidspan_version", kVersion);
  cfg.resolved["voidspan_version"] = kVersion;
  cfg.title = top.string("title", "");
  cfg.method_name = top.choice("method", design_method_names());

  an::DesignInput in;
  read_cavity(top.object("cavity", true), in.cavity);
  read_fill(top.object("fill", true), in.fill);
  read_arching(top.object("arching", false), in.arching);
  read_sheet(top.object("sheet", true), in.sheet);
  read_interfaces(top.object("interfaces", true), in.interfaces);
  read_anchorage(top.object("anchorage", true), in.anchorage);
  read_options(top.object("options", false), in.options);
  read_checks(top.object("checks", false), in.checks);
  top.finish();

  if (cfg.method_name == "rafael_inverse" && !in.checks.allowed_settlement_m) {
    errors.add("/checks/allowed_settlement_m",
               "is required when /method is \"rafael_inverse\" (the allowed surface settlement "
               "the inverse design starts from, m, > 0)");
  }
  errors.throw_if_any(source);
  cfg.warnings = config_warnings(in);

  for (auto m : kMethods) {
    if (cfg.method_name != "all" && cfg.method_name != an::to_string(m)) continue;
    if (m == an::Method::rafael_inverse && !in.checks.allowed_settlement_m) {
      cfg.skipped.emplace_back("rafael_inverse: needs /checks/allowed_settlement_m");
      continue;
    }
    in.method = m;
    cfg.runs.push_back(in);
  }
  return cfg;
}

Json resolve_design_config_json(const Json& doc, const std::string& source) {
  return read_design_config(doc, source).resolved;
}

}  // namespace voidspan::cli
