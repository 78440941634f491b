#include "triaxial_config.h"

#include <cmath>

#include "dem_fem/def/validate_scene.h"
#include "version.h"

namespace voidspan::cli {
namespace {

/// Inertial number of a quasi-static shear (GDR MiDi 2004); above it needs allow_dynamic.
constexpr double kMaxQuasiStaticInertialNumber = 1e-2;

/// A packing from another code (docs/triaxial.md "Packings from other codes"): the file
/// and the box it sits in; the cloud's keys have no meaning then.
void read_packing(ObjectReader& sample, TriaxialConfig& c) {
  auto& s = c.protocol.sample;
  ObjectReader r = sample.object("packing", true);
  const std::string given = r.string("path");
  s.packing_path = resolve_path(r.errors(), r.child_pointer("path"), c.base_dir, given, true);
  if (!given.empty()) r.resolved()["path"] = s.packing_path;
  if (auto b = r.box("box_min_m", "box_max_m", "m", true)) {
    s.packing_box_min = b->min;
    s.packing_box_max = b->max;
    for (std::size_t a = 0; a < 3; ++a)
      if (!(b->max[a] > b->min[a]))
        r.errors().add(r.child_pointer("box_max_m"), "must exceed box_min_m on every axis (the box the packing sits in)");
  }
  s.packing_max_overlap_ratio = r.number("max_overlap_ratio", "", NumberRule::open(0.0, 1.0), 0.05);
  r.finish();
  for (const char* k : {"particle", "count", "diameter_min_m", "diameter_max_m", "seed"})
    if (sample.present(k)) {
      sample.mark_known(k);
      sample.errors().add(sample.child_pointer(k), "has no meaning with a packing (the file gives the sample); remove it");
    }
}

void read_sample(ObjectReader r, TriaxialConfig& c) {
  auto& s = c.protocol.sample;
  if (r.present("packing")) {
    read_packing(r, c);
    r.finish();
    return;
  }
  s.clusters = r.choice("particle", {"clusters", "spheres"}, "clusters") == "clusters";
  s.count = r.integer("count", NumberRule::count(2), 1500);  // docs/triaxial.md "Run time against error"
  s.diameter_min_m = r.number("diameter_min_m", "m", NumberRule::positive(), 0.02);
  s.diameter_max_m = r.number("diameter_max_m", "m", NumberRule::positive(), 1.3333 * s.diameter_min_m);
  if (s.diameter_max_m < s.diameter_min_m)
    r.errors().add(r.child_pointer("diameter_max_m"), "must be >= diameter_min_m (" + format_number(s.diameter_min_m) + " m), got " + format_number(s.diameter_max_m));
  c.seed = static_cast<std::uint64_t>(r.integer("seed", NumberRule::count(0), 1));
  r.finish();
}

}  // namespace

void read_triaxial_material(ObjectReader r, TriaxialConfig& c) {
  c.micro.k_n = r.number("normal_stiffness_N_per_m", "N/m", NumberRule::positive(), 1e6);
  const double kt = r.number("tangential_stiffness_N_per_m", "N/m", NumberRule::non_negative(), 0.5 * c.micro.k_n);
  c.micro.kt_over_kn = kt / c.micro.k_n;
  c.micro.mu = r.number("friction_coefficient", "", NumberRule::right_open(0.0, 10.0), 0.5);
  c.protocol.sample.density_kg_per_m3 = r.number("density_kg_per_m3", "kg/m3", NumberRule::positive(), 2650.0);
  r.finish();
}

namespace {

void read_preparation(ObjectReader r, TriaxialConfig& c) {
  auto& p = c.protocol.preparation;
  const bool redf = r.choice("method", {"redf", "compaction"}, "redf") == "redf";
  p.mode = redf ? calib::TriaxialPreparationSpec::Mode::redf : calib::TriaxialPreparationSpec::Mode::compaction;
  if (redf) {
    p.target_porosity = r.number("target_porosity", "", NumberRule::open(0.0, 1.0), 0.342);
    p.porosity_tolerance = r.number("porosity_tolerance", "", NumberRule::open(0.0, 0.1), 0.003);
    p.max_trials = r.integer32("max_trials", NumberRule::count(2), 10);
  } else {
    p.compaction_friction = r.number("growth_friction", "", NumberRule::non_negative(), 0.0);
  }
  p.initial_size_factor = r.number("initial_size_factor", "", NumberRule::left_open(0.0, 1.0), 0.6);
  p.growth_steps = r.integer("growth_steps", NumberRule::count(10), 3000);
  r.finish();
}

void read_consolidation(ObjectReader r, TriaxialConfig& c) {
  auto& p = c.protocol;
  p.sigma3_Pa = r.number("sigma3_Pa", "Pa", NumberRule::positive());
  p.equilibrium_unbalanced = r.number("unbalanced_force_ratio", "", NumberRule::open(0.0, 1.0), 5e-3);
  p.equilibrium_stress_error = r.number("stress_tolerance", "", NumberRule::open(0.0, 1.0), 5e-3);
  p.servo_gain = r.number("servo_gain", "", NumberRule::left_open(0.0, 1.0), 0.5);
  r.finish();
}

void read_shear(ObjectReader r, TriaxialConfig& c) {
  auto& s = c.protocol.shear;
  s.strain_rate_per_s = r.optional_number("strain_rate_per_s", "1/s", NumberRule::positive());
  s.allow_dynamic = r.boolean("allow_dynamic", false);
  if (!s.strain_rate_per_s) {
    s.inertial_number = r.number("inertial_number", "", NumberRule::positive(), 1e-3);
    if (s.inertial_number > kMaxQuasiStaticInertialNumber && !s.allow_dynamic)
      r.errors().add(r.child_pointer("inertial_number"),
                     "must be <= 0.01 for a quasi-static test (set allow_dynamic: true to run it anyway), got " +
                         format_number(s.inertial_number));
  } else if (r.given("inertial_number")) {
    r.errors().add(r.child_pointer("inertial_number"), "give either strain_rate_per_s or inertial_number, not both");
  }
  s.max_axial_strain = r.number("max_axial_strain", "", NumberRule::open(0.0, 0.5), 0.08);
  s.stop_at_peak = r.boolean("stop_at_peak", false);
  s.output_every_strain = r.number("output_every_strain", "", NumberRule::open(0.0, 0.05), 5e-4);
  if (const Json* w = r.raw("residual_window")) {
    if (w->is_array() && w->size() == 2 && (*w)[0].is_number() && (*w)[1].is_number() &&
        (*w)[0].get<double>() >= 0 && (*w)[0].get<double>() < (*w)[1].get<double>()) {
      c.analysis.residual_window = std::make_pair((*w)[0].get<double>(), (*w)[1].get<double>());
      r.resolved()["residual_window"] = *w;
    } else {
      r.errors().add(r.child_pointer("residual_window"), "must be [eps_lo, eps_hi] with 0 <= eps_lo < eps_hi (axial strain)");
    }
  }
  if (s.stop_at_peak && c.analysis.residual_window)
    r.errors().add(r.child_pointer("stop_at_peak"), "cannot be true with a residual_window (the residual needs the full test)");
  r.finish();
}

}  // namespace

void read_triaxial_protocol(ObjectReader& top, TriaxialConfig& cfg) {
  read_sample(top.object("sample", true), cfg);
  if (!cfg.protocol.sample.packing_path.empty() && top.given("preparation")) {
    top.mark_known("preparation");
    top.errors().add(top.child_pointer("preparation"),
                     "has no meaning with sample.packing (the packing is sheared as it is, after consolidation); remove it");
  } else {
    read_preparation(top.object("preparation", false), cfg);
  }
  read_consolidation(top.object("consolidation", true), cfg);
  read_shear(top.object("shear", false), cfg);
  {
    ObjectReader d = top.object("damping", false);
    cfg.protocol.local_damping = d.number("local_alpha", "", NumberRule::right_open(0.0, 1.0), 0.7);
    d.finish();
  }
  {
    ObjectReader m = top.object("measures", false);
    cfg.protocol.porosity_inset_D = m.number("porosity_inset_D", "D_max", NumberRule::non_negative(), 1.0);
    m.finish();
  }
  {
    ObjectReader t = top.object("time_step", false);
    cfg.protocol.dt_s = t.optional_number("dt_s", "s", NumberRule::positive());
    // Only without dt_s, so that a resolved config (which writes the default) runs again.
    if (!cfg.protocol.dt_s)
      cfg.protocol.time_step_safety = t.number("safety_factor", "", NumberRule::left_open(0.0, 1.0), 0.2);
    else if (t.given("safety_factor") && t.number("safety_factor", "", NumberRule::left_open(0.0, 1.0), 0.2) > 0)
      t.errors().add(t.child_pointer("safety_factor"), "has no meaning with dt_s (the step is given); remove one of them");
    t.finish();
  }
  cfg.protocol.threads = top.integer32("threads", NumberRule{1, dem::kMaxThreads, false, false, true}, 1);
}

void read_config_head(const Json& doc, ObjectReader& top, const std::string& kind, const std::string& source) {
  // Another kind of config would drown the one useful message in missing-key errors.
  const auto k = doc.find("kind");
  if (k != doc.end() && k->is_string() && k->get<std::string>() != kind)
    throw InputError(source + ": /kind: must be \"" + kind + "\" for this command, got \"" + k->get<std::string>() + "\"");
  top.choice("kind", {kind});
  // Accepted so that a written resolved_config.json can be run again.
  top.string("voidspan_version", kVersion);
  top.resolved()["voidspan_version"] = kVersion;
  top.string("title", "");
}

TriaxialConfig read_triaxial_config(const Json& doc, const std::string& source) {
  ConfigErrors errors;
  TriaxialConfig cfg;
  ObjectReader top(&doc, "", errors, cfg.resolved);
  read_config_head(doc, top, "triaxial", source);
  cfg.base_dir = config_dir(source);
  cfg.from_checkpoint = top.string("from_checkpoint", "");
  read_triaxial_protocol(top, cfg);
  read_triaxial_material(top.object("material", false), cfg);
  top.finish();
  errors.throw_if_any(source);
  return cfg;
}

Json resolve_triaxial_config_json(const Json& doc, const std::string& source) {
  return read_triaxial_config(doc, source).resolved;
}

std::string triaxial_field_pointer(const std::string& field) {
  if (field == "sigma3_Pa") return "/consolidation/sigma3_Pa";
  if (field == "dt_s") return "/time_step/dt_s";
  return dotted_to_pointer(field);
}

}  // namespace voidspan::cli
