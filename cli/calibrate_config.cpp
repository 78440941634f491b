#include "calibrate_config.h"

#include "calibration/errors.h"

#include <numbers>


namespace voidspan::cli {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// Config name (unit in the key) -> the library's target output and its unit scale.
struct TargetName {
  const char* key;
  const char* output;
  const char* unit;
  double to_si;
  NumberRule rule;
};
const std::vector<TargetName>& target_names() {
  static const std::vector<TargetName> t = {
      {"phi_peak_deg", "phi_peak", "deg", kRadPerDeg, NumberRule::open(0, 90)},
      {"phi_residual_deg", "phi_residual", "deg", kRadPerDeg, NumberRule::open(0, 90)},
      {"E50_Pa", "E50", "Pa", 1.0, NumberRule::positive()},
      {"poisson_ratio", "nu", "", 1.0, NumberRule::open(-1, 0.5)},
  };
  return t;
}

void read_parameters(ObjectReader r, CalibrateConfig& c) {
  const auto& s = c.triaxial.protocol.sample;
  try {
    c.parameters = calib::default_dem_params(0.5 * (s.diameter_min_m + s.diameter_max_m), c.triaxial.protocol.sigma3_Pa);
  } catch (const calib::CalibInputError& e) {
    // A diameter or sigma3 the protocol reader refused already (NaN when missing): the
    // config is refused with that error (exit 2), not with this one (it was exit 1).
    if (r.errors().empty()) r.errors().add(triaxial_field_pointer(e.field()), e.what());
    c.parameters = calib::default_dem_params(1.0, 1.0);  // placeholders, never used
  }
  const double current[3] = {c.triaxial.micro.k_n, c.triaxial.micro.kt_over_kn, c.triaxial.micro.mu};
  const char* units[3] = {"N/m", "", ""};
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    calib::ParamDef& d = c.parameters[i];
    ObjectReader p = r.object(d.name, false);
    const bool fit = p.boolean("fit", true);
    d.lower = p.number("lower", units[i], NumberRule::positive(), d.lower);
    d.upper = p.number("upper", units[i], NumberRule::positive(), d.upper);
    if (!fit) d.fixed = current[i];  // the material's value
    if (d.lower >= d.upper) p.errors().add(p.child_pointer("upper"), "must be > lower (" + format_number(d.lower) + ")");
    p.finish();
  }
  r.finish();
}

void read_targets(ObjectReader r, CalibrateConfig& c) {
  for (const auto& t : target_names()) {
    if (!r.given(t.key)) {
      r.mark_known(t.key);
      continue;
    }
    ObjectReader o = r.object(t.key, true);
    calib::TargetDef d;
    d.name = t.output;
    d.value = t.to_si * o.number("value", t.unit, t.rule);
    d.tolerance = t.to_si * o.number("tolerance", t.unit, NumberRule::positive());
    d.weight = o.number("weight", "", NumberRule::positive(), 1.0);
    o.finish();
    c.targets.push_back(d);
  }
  if (c.targets.empty()) r.errors().add(r.pointer(), "needs at least one target (phi_peak_deg, phi_residual_deg, E50_Pa, poisson_ratio)");
  r.finish();
}

void read_options(ObjectReader r, CalibrateConfig& c) {
  auto& o = c.options;
  o.budget = r.integer32("budget_runs", NumberRule::count(1), 100);
  o.noise_seeds = r.integer32("noise_seeds", NumberRule::count(2), 4);
  o.crn_seeds = r.integer32("crn_seeds", NumberRule::count(1), 3);
  o.verify_seeds = r.integer32("verify_seeds", NumberRule::count(2), 8);
  o.doe_points = r.integer32("doe_points", NumberRule::count(-1), -1);
  o.seed = static_cast<std::uint64_t>(r.integer("seed", NumberRule::count(0), 1));
  c.workers = r.integer32("workers", NumberRule::count(1), 1);
  c.reuse_preparation = r.boolean("reuse_preparation", false);
  r.finish();
}

}  // namespace

CalibrateConfig read_calibrate_config(const Json& doc, const std::string& source) {
  ConfigErrors errors;
  CalibrateConfig cfg;
  ObjectReader top(&doc, "", errors, cfg.resolved);
  read_config_head(doc, top, "calibration", source);
  cfg.triaxial.base_dir = config_dir(source);
  read_triaxial_protocol(top, cfg.triaxial);
  if (!cfg.triaxial.protocol.sample.packing_path.empty())
    errors.add("/sample/packing", "a calibration needs an independent packing per seed (noise, CRN, fresh seeds); "
                                  "a packing file is one sample: give the cloud (particle, count, seed)");
  read_triaxial_material(top.object("material", false), cfg.triaxial);
  read_parameters(top.object("parameters", false), cfg);
  read_targets(top.object("targets", true), cfg);
  read_options(top.object("options", false), cfg);
  top.finish();
  errors.throw_if_any(source);
  // Everything that fixes a run besides theta and the seed: part of every store key.
  Json protocol = cfg.resolved;
  for (const char* k : {"parameters", "targets", "options", "title", "threads"}) protocol.erase(k);
  // Another preparation gives other runs; absent when off, so earlier stores still match.
  if (cfg.reuse_preparation) protocol["reuse_preparation"] = true;
  cfg.options.protocol = protocol.dump();
  return cfg;
}

Json resolve_calibrate_config_json(const Json& doc, const std::string& source) {
  return read_calibrate_config(doc, source).resolved;
}

}  // namespace voidspan::cli
