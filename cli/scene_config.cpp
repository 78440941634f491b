// Scene config reader: top level, materials, walls, time step, run, outputs.
// Particle sources are in scene_config_sources.cpp.
#include "scene_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "commands.h"
#include "dem_fem/scene/errors.h"
#include "scene_config_util.h"
#include "version.h"

namespace voidspan::cli {

namespace scene_detail {

std::optional<dem::Vec3d> vec3(ObjectReader& r, const std::string& key, const std::string& unit,
                               const NumberRule& rule, std::optional<dem::Vec3d> fallback) {
  const Json* v = r.raw(key);
  const std::string ptr = r.child_pointer(key);
  const std::string what = "an array of 3 numbers" + (unit.empty() ? std::string() : " in " + unit);
  if (!v || v->is_null()) {
    if (!fallback) {
      r.errors().add(ptr, "is required (" + what + ")");
      return std::nullopt;
    }
    r.resolved()[key] = *fallback;
    return fallback;
  }
  if (!v->is_array() || v->size() != 3) {
    r.errors().add(ptr, "must be " + what + ", got " + v->dump());
    return std::nullopt;
  }
  dem::Vec3d out{};
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const Json& e = (*v)[i];
    const std::string eptr = ptr + "/" + std::to_string(i);
    if (!e.is_number()) {
      r.errors().add(eptr, "must be a number" + (unit.empty() ? std::string() : " in " + unit) +
                               ", got " + e.dump());
      ok = false;
      continue;
    }
    out[i] = e.get<double>();
    if (!rule.accepts(out[i])) {
      r.errors().add(eptr, rule.describe() + (unit.empty() ? "" : " " + unit) + ", got " +
                               format_number(out[i]));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  r.resolved()[key] = out;
  return out;
}

void for_each_object(ObjectReader& parent, const std::string& key, bool required,
                     const std::string& empty_rule,
                     const std::function<void(ObjectReader&, std::size_t)>& read) {
  const auto items = parent.array(key, required);
  Json& slot = parent.resolved()[key];
  slot = Json::array();
  const std::string ptr = parent.child_pointer(key);
  if (!empty_rule.empty() && items.empty() && parent.present(key) && parent.raw(key)->is_array())
    parent.errors().add(ptr, empty_rule);
  for (std::size_t i = 0; i < items.size(); ++i) {
    slot.push_back(Json::object());
    const std::string eptr = ptr + "/" + std::to_string(i);
    if (!items[i]->is_object()) {
      parent.errors().add(eptr, "must be an object, got " + items[i]->dump());
      continue;
    }
    ObjectReader r(items[i], eptr, parent.errors(), slot.back());
    read(r, i);
    r.finish();
  }
}

bool check_box(ConfigErrors& errors, const std::string& pointer, const dem::Vec3d& min,
               const dem::Vec3d& max) {
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    if (!(min[i] < max[i])) {
      errors.add(pointer, std::string("box minimum must be below its maximum along ") + kAxis[i] +
                              ", got min " + format_number(min[i]) + " m >= max " +
                              format_number(max[i]) + " m");
      ok = false;
    }
  }
  return ok;
}

std::string material_ref(ObjectReader& r, const std::vector<std::string>& names) {
  const std::string fallback = names.empty() ? std::string("default") : names.front();
  const bool given = r.given("material");
  const std::string name = r.string("material", fallback);
  if (given && !names.empty() && std::find(names.begin(), names.end(), name) == names.end()) {
    std::string msg = "names no material defined in /materials, got \"" + name + "\"";
    if (auto hint = did_you_mean(name, names)) msg += " (did you mean \"" + *hint + "\"?)";
    r.errors().add(r.child_pointer("material"), msg);
  }
  return name;
}

std::string scene_path(ConfigErrors& errors, const std::string& pointer, const std::string& base_dir,
                       const std::string& path, bool must_exist) {
  namespace fs = std::filesystem;
  if (path.empty()) return path;
  fs::path p(path);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  p = fs::absolute(p).lexically_normal();
  std::error_code ec;
  if (must_exist && !fs::is_regular_file(p, ec)) {
    errors.add(pointer, "file not found: \"" + path + "\" (resolved against the scene's directory to " +
                            p.string() + ")");
  }
  return p.string();
}

}  // namespace scene_detail

namespace {

using namespace scene_detail;

dem::ViscousDampingDef read_viscous(ObjectReader r) {
  using Mode = dem::ViscousDampingDef::Mode;
  dem::ViscousDampingDef d;
  const std::string mode = r.choice("mode", {"none", "ratio", "restitution", "rate"}, "none");
  if (mode == "ratio") {
    // c = 2 zeta sqrt(m_eff k): zeta >= 1 is over-damped, which no granular contact is.
    d.mode = Mode::ratio;
    d.normal = r.number("normal_ratio", "", NumberRule::right_open(0, 1));
    d.tangential = r.number("tangential_ratio", "", NumberRule::right_open(0, 1), d.normal);
  } else if (mode == "restitution") {
    d.mode = Mode::restitution;
    d.normal = r.number("restitution_coefficient", "", NumberRule::left_open(0, 1));
  } else if (mode == "rate") {
    // LAMMPS gran/hooke form F = -m_eff gamma v.
    d.mode = Mode::rate;
    d.normal = r.number("normal_rate_per_s", "1/s", NumberRule::non_negative());
    d.tangential = r.number("tangential_rate_per_s", "1/s", NumberRule::non_negative());
  }
  r.finish();
  return d;
}

std::vector<dem::MaterialDef> read_materials(ObjectReader& root, std::vector<std::string>& names) {
  std::vector<dem::MaterialDef> out;
  for_each_object(root, "materials", true, "must list at least one material", [&](ObjectReader& r, std::size_t) {
    dem::MaterialDef m;
    m.name = r.string("name");
    if (std::find(names.begin(), names.end(), m.name) != names.end())
      r.errors().add(r.child_pointer("name"), "duplicate material name \"" + m.name + "\"");
    names.push_back(m.name);
    m.density_kg_per_m3 = r.number("density_kg_per_m3", "kg/m3", NumberRule::positive());
    m.normal_stiffness_N_per_m = r.number("normal_stiffness_N_per_m", "N/m", NumberRule::positive());
    m.tangential_stiffness_N_per_m =
        r.number("tangential_stiffness_N_per_m", "N/m", NumberRule::non_negative());
    m.friction_coefficient = r.number("friction_coefficient", "", NumberRule::non_negative());
    m.viscous = read_viscous(r.object("viscous_damping", false));
    out.push_back(m);
  });
  return out;
}

std::vector<dem::WallDef> read_walls(ObjectReader& root, const std::vector<std::string>& materials) {
  std::vector<dem::WallDef> out;
  std::vector<std::string> names;
  for_each_object(root, "walls", false, "", [&](ObjectReader& r, std::size_t i) {
    dem::WallDef w;
    const std::string kind = r.choice("kind", {"plane", "box"});
    w.name = r.string("name", "wall" + std::to_string(i));
    if (std::find(names.begin(), names.end(), w.name) != names.end())
      r.errors().add(r.child_pointer("name"), "duplicate wall name \"" + w.name + "\"");
    names.push_back(w.name);
    w.material = material_ref(r, materials);
    const auto any = NumberRule::any();
    if (auto v = vec3(r, "velocity_m_per_s", "m/s", any, dem::Vec3d{0, 0, 0})) w.velocity_m_per_s = *v;
    if (kind == "plane") {
      w.kind = dem::WallDef::Kind::plane;
      if (auto p = vec3(r, "point_m", "m", kCoordinate, std::nullopt)) w.point = *p;
      if (auto n = vec3(r, "normal", "", any, std::nullopt)) {
        const double len = std::sqrt((*n)[0] * (*n)[0] + (*n)[1] * (*n)[1] + (*n)[2] * (*n)[2]);
        if (!(len > 0)) {
          r.errors().add(r.child_pointer("normal"), "must be a non-zero vector (it points into the domain)");
        } else {
          for (int k = 0; k < 3; ++k) w.normal[k] = (*n)[k] / len;
          r.resolved()["normal"] = w.normal;
        }
      }
    } else if (kind == "box") {
      w.kind = dem::WallDef::Kind::box;
      auto lo = vec3(r, "min_m", "m", kCoordinate, std::nullopt);
      auto hi = vec3(r, "max_m", "m", kCoordinate, std::nullopt);
      if (lo && hi && check_box(r.errors(), r.child_pointer("max_m"), *lo, *hi)) {
        w.box_min = *lo;
        w.box_max = *hi;
      }
    }
    out.push_back(w);
  });
  return out;
}

void read_run(ObjectReader r, dem::RunDef& run) {
  // A value the rule refuses is reported, and never converted: 3e31 steps do not fit
  // an int64 (undefined behaviour; found by fuzz_scene_config).
  const NumberRule steps_rule = NumberRule::count(1);
  if (auto s = r.optional_number("steps", "", steps_rule); s && steps_rule.accepts(*s))
    run.steps = static_cast<std::int64_t>(*s);
  run.time_s = r.optional_number("time_s", "s", NumberRule::positive());
  run.unbalanced_force_ratio = r.optional_number("unbalanced_force_ratio", "", NumberRule::open(0, 1));
  run.max_steps = r.integer("max_steps", NumberRule::count(1), run.max_steps);
  // null = not given (a resolved config writes null for the criteria not used).
  const int given = int(r.given("steps")) + int(r.given("time_s")) +
                    int(r.given("unbalanced_force_ratio"));
  if (given != 1) {
    r.errors().add(r.pointer(), "must give exactly one of \"steps\", \"time_s\" or "
                                "\"unbalanced_force_ratio\" (with \"max_steps\" as a guard), got " +
                                    std::to_string(given));
  }
  r.finish();
}

void read_outputs(ObjectReader r, const std::string& base_dir, dem::OutputDef& out) {
  const std::string dir = r.string("directory", "");
  out.directory = scene_path(r.errors(), r.child_pointer("directory"), base_dir, dir, false);
  r.resolved()["directory"] = out.directory;
  out.vtu_every_steps = r.integer("vtu_every_steps", NumberRule::count(0), 0);
  out.csv_every_steps = r.integer("csv_every_steps", NumberRule::count(0), 0);
  out.checkpoint_every_steps = r.integer("checkpoint_every_steps", NumberRule::count(0), 0);
  out.contacts_in_vtu = r.boolean("contacts_in_vtu", true);
  out.energy_ledger = r.boolean("energy_ledger", true);
  r.finish();
}

void read_domain(ObjectReader r, dem::DomainDef& d) {
  // null = absent (automatic domain), as a resolved config writes it.
  const bool has_min = r.given("min_m"), has_max = r.given("max_m");
  r.mark_known("min_m");
  r.mark_known("max_m");
  d.min = has_min ? vec3(r, "min_m", "m", kCoordinate, std::nullopt) : std::nullopt;
  d.max = has_max ? vec3(r, "max_m", "m", kCoordinate, std::nullopt) : std::nullopt;
  if (has_min != has_max)
    r.errors().add(r.pointer(), "give both \"min_m\" and \"max_m\" or neither (automatic domain)");
  if (d.min && d.max) check_box(r.errors(), r.child_pointer("max_m"), *d.min, *d.max);
  if (!d.min) r.resolved()["min_m"] = nullptr;
  if (!d.max) r.resolved()["max_m"] = nullptr;
  const std::string policy = r.choice("leave_policy", {"error", "warn", "remove"}, "error");
  d.leave_policy = policy == "warn"     ? dem::DomainDef::LeavePolicy::warn
                   : policy == "remove" ? dem::DomainDef::LeavePolicy::remove
                                        : dem::DomainDef::LeavePolicy::error;
  r.finish();
}

}  // namespace

SceneConfig read_scene_config(const Json& doc, const std::string& source) {
  namespace fs = std::filesystem;
  SceneConfig cfg;
  dem::SceneDef& def = cfg.def;
  ConfigErrors errors;
  ObjectReader root(&doc, "", errors, cfg.resolved);
  const std::string base_dir = fs::path(source).parent_path().empty()
                                   ? std::string(".")
                                   : fs::path(source).parent_path().string();

  root.choice("kind", {"scene"});
  // Accepted so that a written resolved_config.json can be read again; the value used
  // is always this build's version (as in the design reader).
  root.string("voidspan_version", kVersion);
  cfg.resolved["voidspan_version"] = kVersion;
  if (root.given("description")) root.string("description");
  else root.mark_known("description");

  std::vector<std::string> names;
  def.materials = read_materials(root, names);

  // A restarted run may take all its particles from the checkpoint.
  const bool restarting = root.given("restart_from");
  read_sources(root, names, base_dir, restarting, def.sources);
  if (restarting) {
    const std::string given = root.string("restart_from");
    def.restart_from = scene_path(errors, "/restart_from", base_dir, given, true);
    cfg.resolved["restart_from"] = *def.restart_from;
  } else {
    root.mark_known("restart_from");
    cfg.resolved["restart_from"] = nullptr;
  }
  def.walls = read_walls(root, names);
  if (auto g = vec3(root, "gravity_m_per_s2", "m/s2", NumberRule::any(), dem::Vec3d{0, 0, -9.81}))
    def.gravity_m_per_s2 = *g;

  {
    ObjectReader r = root.object("time_step", false);
    def.time_step.dt_s = r.optional_number("dt_s", "s", NumberRule::positive());
    def.time_step.safety_factor =
        r.number("safety_factor", "", NumberRule::left_open(0, 1), def.time_step.safety_factor);
    r.finish();
  }
  {
    ObjectReader r = root.object("damping", false);
    // alpha = 1 would remove every unbalanced force: nothing could move.
    def.damping.local_alpha = r.number("local_alpha", "", NumberRule::right_open(0, 1), 0.0);
    r.finish();
  }
  read_run(root.object("run", true), def.run);
  def.threads = static_cast<int>(root.integer("threads", NumberRule::count(1, kMaxThreads), 1));
  read_domain(root.object("domain", false), def.domain);
  {
    ObjectReader r = root.object("neighbors", false);
    def.neighbors.skin_m = r.number("skin_m", "m", NumberRule::non_negative(), 0.0);
    def.neighbors.sort_every_rebuilds =
        static_cast<int>(r.integer("sort_every_rebuilds", NumberRule::count(0, std::numeric_limits<int>::max()), 50));
    def.neighbors.inner_skin_fraction = r.number("inner_skin_fraction", "", NumberRule::closed(0, 1), 0.1);
    r.finish();
  }
  read_outputs(root.object("output", false), base_dir, def.output);
  root.finish();
  errors.throw_if_any(source);
  return cfg;
}

dem::Simulation build_scene(const dem::SceneDef& def, const std::string& source) {
  try {
    return dem::build_simulation(def);
  } catch (const dem::SceneError& e) {
    throw InputError(source + ": " + e.what());
  }
}

Json resolve_scene_config_json(const Json& doc, const std::string& source) {
  SceneConfig cfg = read_scene_config(doc, source);
  // `check` promises a scene that runs: build it so the engine's checks apply too.
  build_scene(cfg.def, source);
  return cfg.resolved;
}

}  // namespace voidspan::cli
