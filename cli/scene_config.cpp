// Scene config reader: top level, materials, walls, time step, run, outputs.
// Particle sources are in scene_config_sources.cpp.
#include "scene_config.h"

#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <thread>

#include "commands.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/def/validate_scene.h"
#include "scene_config_sheets.h"
#include "scene_memory.h"
#include "scene_config_util.h"
#include "version.h"

namespace voidspan::cli {

namespace scene_detail {

std::string material_ref(ObjectReader& r, const std::vector<std::string>& names) {
  if (names.empty()) {
    // No material was read: any name here would only add a second, misleading error.
    r.errors().mark_unread(r.child_pointer("material"));
    return r.string("material", "");
  }
  return r.string("material", names.front());
}

void read_rest(ObjectReader r, dem::RestDef& rest) {
  rest.unbalanced_force_ratio = r.optional_number("unbalanced_force_ratio", "");
  rest.max_particle_speed_m_per_s = r.optional_number("max_particle_speed_m_per_s", "m/s");
  rest.max_sheet_speed_m_per_s = r.optional_number("max_sheet_speed_m_per_s", "m/s");
  rest.max_sheet_sag_rate_m_per_s = r.optional_number("max_sheet_sag_rate_m_per_s", "m/s");
  rest.check_every_steps = r.integer("check_every_steps", kInt64Type, rest.check_every_steps);
  rest.hold_checks = r.integer("hold_checks", kInt64Type, rest.hold_checks);
  r.finish();
}

void read_run(ObjectReader r, dem::RunDef& run) {
  // null = not given (a resolved config writes null for the criteria not used).
  run.steps = r.optional_integer("steps", kInt64Type);
  run.time_s = r.optional_number("time_s", "s");
  run.unbalanced_force_ratio = r.optional_number("unbalanced_force_ratio", "");
  if (r.given("rest")) {
    run.rest.emplace();
    read_rest(r.object("rest", true), *run.rest);
  } else if (r.present("rest")) {
    r.mark_known("rest");
  }
  run.max_steps = r.integer("max_steps", kInt64Type, run.max_steps);
  run.max_time_s = r.optional_number("max_time_s", "s", NumberRule::positive());
  if (r.given("max_steps") && r.given("max_time_s"))
    r.errors().add(r.child_pointer("max_time_s"), "give the guard once: \"max_steps\" or \"max_time_s\", not both");
  else if (run.max_time_s)
    r.resolved()["max_steps"] = nullptr;  // the guard is the time: a resolved config must read back as itself
  // A config says how long to run; more than one criterion is the engine's error (a
  // C++ driver that steps itself gives none).
  if (!r.given("steps") && !r.given("time_s") && !r.given("unbalanced_force_ratio") && !r.given("rest")) {
    r.errors().add(r.pointer(), "must give one run-length criterion: \"steps\", \"time_s\", "
                                "\"unbalanced_force_ratio\" or \"rest\" (\"max_steps\" is only the guard of the "
                                "last two), got none");
  }
  r.finish();
}

}  // namespace scene_detail

namespace {

using namespace scene_detail;
using Mode = dem::ViscousDampingDef::Mode;

constexpr std::array<Named<Mode>, 4> kDampingModes{
    {{"none", Mode::none}, {"ratio", Mode::ratio}, {"restitution", Mode::restitution}, {"rate", Mode::rate}}};
constexpr std::array<Named<dem::WallDef::Kind>, 2> kWallKinds{
    {{"plane", dem::WallDef::Kind::plane}, {"box", dem::WallDef::Kind::box}}};
constexpr std::array<Named<dem::WallControlDef::Mode>, 3> kWallModes{
    {{"fixed", dem::WallControlDef::Mode::fixed},
     {"velocity", dem::WallControlDef::Mode::velocity},
     {"stress", dem::WallControlDef::Mode::stress}}};
constexpr std::array<Named<dem::DomainDef::LeavePolicy>, 3> kLeavePolicies{
    {{"error", dem::DomainDef::LeavePolicy::error},
     {"warn", dem::DomainDef::LeavePolicy::warn},
     {"remove", dem::DomainDef::LeavePolicy::remove}}};

// Ranges are the engine's (dem::scene_problems): the reader reads each number with its
// unit and hands it over as written, so a config and a C++ SceneDef get the same message.

dem::ViscousDampingDef read_viscous(ObjectReader r) {
  dem::ViscousDampingDef d;
  // `mode` selects which other keys exist: those of another mode are unknown keys.
  d.mode = r.enumeration("mode", kDampingModes, Mode::none).value_or(Mode::none);
  if (d.mode == Mode::ratio) {
    d.normal = r.number("normal_ratio", "");
    d.tangential = r.number("tangential_ratio", "", d.normal);
  } else if (d.mode == Mode::restitution) {
    d.normal = r.number("restitution_coefficient", "");
  } else if (d.mode == Mode::rate) {
    // LAMMPS gran/hooke form F = -m_eff gamma v.
    d.normal = r.number("normal_rate_per_s", "1/s");
    d.tangential = r.number("tangential_rate_per_s", "1/s");
  }
  r.finish();
  return d;
}

std::vector<dem::MaterialDef> read_materials(ObjectReader& root, std::vector<std::string>& names) {
  std::vector<dem::MaterialDef> out;
  root.for_each_object("materials", true, [&](ObjectReader& r, std::size_t) {
    dem::MaterialDef m;
    m.name = r.string("name");
    names.push_back(m.name);
    m.density_kg_per_m3 = r.number("density_kg_per_m3", "kg/m3");
    m.normal_stiffness_N_per_m = r.number("normal_stiffness_N_per_m", "N/m");
    m.tangential_stiffness_N_per_m = r.number("tangential_stiffness_N_per_m", "N/m");
    m.friction_coefficient = r.number("friction_coefficient", "");
    m.viscous = read_viscous(r.object("viscous_damping", false));
    out.push_back(m);
  });
  return out;
}

/// A wall's control (dem::WallControlDef): ranges are the engine's (validate_scene).
dem::WallControlDef read_control(ObjectReader r) {
  dem::WallControlDef c;
  c.mode = r.enumeration("mode", kWallModes, dem::WallControlDef::Mode::fixed).value_or(c.mode);
  if (auto v = r.vec3("velocity_m_per_s", "m/s", Vec3{0, 0, 0})) c.velocity_m_per_s = *v;
  c.stress_Pa = r.number("stress_Pa", "Pa", 0.0);
  c.gain = r.number("gain", "", c.gain);
  c.max_speed_m_per_s = r.optional_number("max_speed_m_per_s", "m/s");
  c.area_m2 = r.optional_number("area_m2", "m2");
  r.finish();
  return c;
}

// Walls are few in any scene (a box is one), and each costs every sphere a test per
// step; 1e5 copies of a wall took the reader more than 10 s (the malformed-config test).
constexpr std::size_t kMaxWalls = 1000;

std::vector<dem::WallDef> read_walls(ObjectReader& root, const std::vector<std::string>& materials) {
  std::vector<dem::WallDef> out;
  if (const Json* walls = root.raw("walls"); walls && walls->is_array() && walls->size() > kMaxWalls) {
    root.errors().add(root.child_pointer("walls"), "must list at most " + std::to_string(kMaxWalls) + " walls, got " +
                                                       std::to_string(walls->size()) + " (a box wall is one)");
    root.errors().mark_unread(root.child_pointer("walls"));
    return out;
  }
  root.for_each_object("walls", false, [&](ObjectReader& r, std::size_t i) {
    dem::WallDef w;
    const auto kind = r.enumeration("kind", kWallKinds);
    if (!kind) r.errors().mark_unread(r.pointer());  // which keys belong here is unknown
    w.kind = kind.value_or(dem::WallDef::Kind::plane);
    w.name = r.string("name", "wall" + std::to_string(i));
    w.material = material_ref(r, materials);
    if (auto v = r.vec3("velocity_m_per_s", "m/s", Vec3{0, 0, 0})) w.velocity_m_per_s = *v;
    if (kind == dem::WallDef::Kind::plane) {
      if (auto p = r.vec3("point_m", "m", std::nullopt)) w.point = *p;
      if (auto n = r.vec3("normal", "", std::nullopt)) {
        w.normal = *n;
        // The resolved config shows the normal the engine uses (it normalises it too).
        const double len = std::sqrt(w.normal[0] * w.normal[0] + w.normal[1] * w.normal[1] + w.normal[2] * w.normal[2]);
        if (len > 0) {
          for (double& c : w.normal) c /= len;
          r.resolved()["normal"] = w.normal;
        }
      }
      if (r.given("control")) w.control = read_control(r.object("control", true));
    } else if (kind == dem::WallDef::Kind::box) {
      if (auto b = r.box("min_m", "max_m", "m", true)) {
        w.box_min = b->min;
        w.box_max = b->max;
      }
      if (r.given("faces")) {
        ObjectReader faces = r.object("faces", true);
        static const char* kFace[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
        for (std::size_t f = 0; f < 6; ++f)
          if (faces.given(kFace[f])) w.face_control[f] = read_control(faces.object(kFace[f], true));
        faces.finish();
      }
    }
    out.push_back(w);
  });
  return out;
}

void read_outputs(ObjectReader r, const std::string& base_dir, dem::OutputDef& out) {
  const std::string dir = r.string("directory", "");
  out.directory = resolve_path(r.errors(), r.child_pointer("directory"), base_dir, dir, false);
  r.resolved()["directory"] = out.directory;
  out.vtu_every_steps = r.integer("vtu_every_steps", kInt64Type, 0);
  out.csv_every_steps = r.integer("csv_every_steps", kInt64Type, 0);
  out.checkpoint_every_steps = r.integer("checkpoint_every_steps", kInt64Type, 0);
  out.contacts_in_vtu = r.boolean("contacts_in_vtu", true);
  out.energy_ledger = r.boolean("energy_ledger", true);
  r.finish();
}

void read_domain(ObjectReader r, dem::DomainDef& d) {
  if (auto b = r.box("min_m", "max_m", "m", false)) {
    d.min = b->min;
    d.max = b->max;
  }
  d.leave_policy = r.enumeration("leave_policy", kLeavePolicies, d.leave_policy).value_or(d.leave_policy);
  r.finish();
}

}  // namespace

SceneConfig read_scene_config(const Json& doc, const std::string& source) {
  SceneConfig cfg;
  dem::SceneDef& def = cfg.def;
  ConfigErrors errors;
  ObjectReader root(&doc, "", errors, cfg.resolved);
  const std::string base_dir = config_dir(source);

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
  // A scene of sheets alone needs no particle source.
  read_sources(root, names, base_dir, !restarting && !root.given("sheets"), def.sources);
  read_sheets(root, base_dir, def.sheets);
  if (restarting) {
    const std::string given = root.string("restart_from");
    def.restart_from = resolve_path(errors, "/restart_from", base_dir, given, true);
    cfg.resolved["restart_from"] = *def.restart_from;
  } else {
    root.mark_known("restart_from");
    cfg.resolved["restart_from"] = nullptr;
  }
  def.walls = read_walls(root, names);
  if (auto g = root.vec3("gravity_m_per_s2", "m/s2", Vec3{0, 0, -9.81})) def.gravity_m_per_s2 = *g;

  {
    ObjectReader r = root.object("time_step", false);
    def.time_step.dt_s = r.optional_number("dt_s", "s");
    def.time_step.safety_factor = r.number("safety_factor", "", def.time_step.safety_factor);
    r.finish();
  }
  {
    ObjectReader r = root.object("damping", false);
    def.damping.local_alpha = r.number("local_alpha", "", def.damping.local_alpha);
    def.damping.sheet_local_alpha = r.optional_number("sheet_local_alpha", "");
    r.finish();
  }
  // A staged scene gives each stage its run; both is the engine's error (it names both).
  const bool staged = root.given("stages");
  if (!staged || root.given("run")) read_run(root.object("run", true), def.run);
  else root.mark_known("run");
  read_stages(root, def);
  def.threads = root.integer32("threads", kIntType, def.threads);
  read_domain(root.object("domain", false), def.domain);
  {
    ObjectReader r = root.object("neighbors", false);
    def.neighbors.skin_m = r.number("skin_m", "m", def.neighbors.skin_m);
    def.neighbors.sort_every_rebuilds =
        r.integer32("sort_every_rebuilds", kIntType, def.neighbors.sort_every_rebuilds);
    def.neighbors.inner_skin_fraction = r.number("inner_skin_fraction", "", def.neighbors.inner_skin_fraction);
    r.finish();
  }
  read_outputs(root.object("output", false), base_dir, def.output);
  root.finish();
  // The engine's rules, on what could be read: one list, with the shape errors first.
  errors.add_problems(dem::scene_problems(def));
  errors.throw_if_any(source);
  return cfg;
}

namespace {

/// While a large scene is built (the generators place millions of spheres), a line on
/// stderr every few seconds, so that a long build is not taken for a hang.
class BuildNotice {
 public:
  explicit BuildNotice(double spheres) {
    if (spheres < kLargeSceneSpheres) return;
    std::cerr << "voidspan: building a scene of " << format_number(spheres) << " spheres\n";
    thread_ = std::thread([this] {
      const auto t0 = std::chrono::steady_clock::now();
      std::unique_lock lock(mutex_);
      while (!cv_.wait_for(lock, std::chrono::seconds(5), [this] { return done_; })) {
        const auto s = std::chrono::duration_cast<std::chrono::seconds>(std::chrono::steady_clock::now() - t0);
        std::cerr << "voidspan: still building the scene (" << s.count() << " s)\n";
      }
    });
  }
  ~BuildNotice() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace

dem::Simulation build_scene(const dem::SceneDef& def, const std::string& source) {
  const double spheres = check_scene_memory(def, source);
  BuildNotice notice(spheres);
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
