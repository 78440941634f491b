#include "dem_fem/def/validate_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem_fem/def/errors.h"

namespace voidspan::dem {

namespace {

// Random close packing of monodisperse spheres: no random placement of the requested
// particles can reach a higher solid fraction, so above it the request is impossible
// rather than merely slow (the generator reports the slower failures after its attempts).
constexpr double kMaxRandomSolidFraction = 0.64;
// Lattice counts above this per axis are a typo (1e15 particles), not a scene.
constexpr double kMaxLatticeCount = 100000;
// A position, m. Within 1e6 m of the origin a double still resolves 1e-10 m; beyond, a
// 10 mm grain is lost in rounding (at 1e19 m one ulp is 2 km) and the cell indices of
// the overlap grid and the neighbour grid overflow (UBSan found it at 1e19 m).
const NumberRule kCoordinate = NumberRule::closed(-1e6, 1e6);
// max_attempts_per_particle is a guard against a cloud that does not fit, so it must
// stay one: 1e5 attempts per particle already take seconds on a jammed cloud.
const NumberRule kMaxAttempts{1, 1e5, false, false, true};

/// Geometry of one particle in units of its nominal diameter D.
struct ShapeExtent {
  double length = 1.0;      ///< largest extent (1 for a sphere, 1.5 for the default cluster)
  double min_volume = 1.0;  ///< lower bound of the solid volume / (pi/6 D^3)
  double member = 1.0;      ///< largest member sphere diameter (1 for a sphere)
};

std::string three_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// A finite point within kCoordinate on every axis (a NaN vector is reported once).
bool position3(const std::string& pointer, const Vec3d& v, FieldProblems& p) {
  if (!p.finite3(pointer, v, "m")) return false;
  bool ok = true;
  for (std::size_t a = 0; a < 3; ++a) ok = p.number(pointer + "/" + std::to_string(a), v[a], kCoordinate, "m") && ok;
  return ok;
}

/// An axis-aligned box whose corners are positions.
bool position_box(const std::string& min_pointer, const std::string& max_pointer, const Vec3d& lo, const Vec3d& hi,
                  FieldProblems& p) {
  if (!p.box(min_pointer, max_pointer, lo, hi, "m")) return false;
  const bool lo_ok = position3(min_pointer, lo, p);
  return position3(max_pointer, hi, p) && lo_ok;
}

std::vector<std::string> material_names(const SceneDef& def) {
  std::vector<std::string> names;
  for (const auto& m : def.materials) names.push_back(m.name);
  return names;
}

void check_viscous(const ViscousDampingDef& v, const std::string& f, FieldProblems& p) {
  using Mode = ViscousDampingDef::Mode;
  switch (v.mode) {
    case Mode::none: break;
    case Mode::ratio:
      // c = 2 zeta sqrt(m_eff k): zeta >= 1 is over-damped, which no granular contact is.
      p.number(f + "/normal_ratio", v.normal, NumberRule::right_open(0, 1), "");
      p.number(f + "/tangential_ratio", v.tangential, NumberRule::right_open(0, 1), "");
      break;
    case Mode::restitution:
      p.number(f + "/restitution_coefficient", v.normal, NumberRule::left_open(0, 1), "");
      break;
    case Mode::rate:
      p.number(f + "/normal_rate_per_s", v.normal, NumberRule::non_negative(), "1/s");
      p.number(f + "/tangential_rate_per_s", v.tangential, NumberRule::non_negative(), "1/s");
      break;
  }
}

void check_materials(const SceneDef& def, FieldProblems& p) {
  if (def.materials.empty())
    p.add("/materials", "must list at least one material (the contact law that particles and walls name)");
  std::unordered_map<std::string, std::string> seen;
  for (std::size_t k = 0; k < def.materials.size(); ++k) {
    const MaterialDef& m = def.materials[k];
    const std::string f = "/materials/" + std::to_string(k);
    p.unique_name(f + "/name", m.name, "material", seen);
    p.number(f + "/density_kg_per_m3", m.density_kg_per_m3, NumberRule::positive(), "kg/m3");
    p.number(f + "/normal_stiffness_N_per_m", m.normal_stiffness_N_per_m, NumberRule::positive(), "N/m");
    p.number(f + "/tangential_stiffness_N_per_m", m.tangential_stiffness_N_per_m, NumberRule::non_negative(), "N/m");
    p.number(f + "/friction_coefficient", m.friction_coefficient, NumberRule::non_negative(), "");
    check_viscous(m.viscous, f + "/viscous_damping", p);
  }
}

/// The member spheres of a cluster; their extent when they are valid.
std::optional<ShapeExtent> check_cluster_shape(const ClusterShapeDef& shape, const std::string& f, FieldProblems& p) {
  const std::size_t before = p.size();
  if (shape.offsets.empty())
    p.add(f + "/offsets_D", "must list at least one member sphere, [x, y, z] in units of D");
  if (shape.offsets.size() != shape.radii.size())
    p.add(f + "/radii_D", "must hold one radius per offset: " + std::to_string(shape.radii.size()) + " radii for " +
                              std::to_string(shape.offsets.size()) + " offsets in offsets_D");
  for (std::size_t m = 0; m < shape.offsets.size(); ++m) p.finite3(f + "/offsets_D/" + std::to_string(m), shape.offsets[m], "D");
  for (std::size_t m = 0; m < shape.radii.size(); ++m)
    p.number(f + "/radii_D/" + std::to_string(m), shape.radii[m], NumberRule::positive(), "D");
  if (p.size() != before) return std::nullopt;
  ShapeExtent e{0.0, 0.0, 0.0};
  for (std::size_t m = 0; m < shape.offsets.size(); ++m) {
    const auto& o = shape.offsets[m];
    const double reach = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) + shape.radii[m];
    e.length = std::max(e.length, 2 * reach);
    e.min_volume = std::max(e.min_volume, std::pow(2 * shape.radii[m], 3));  // one member alone
    e.member = std::max(e.member, 2 * shape.radii[m]);
  }
  return e;
}

void check_random_cloud(const ParticleSourceDef& s, const std::string& f, const std::optional<ShapeExtent>& shape,
                        FieldProblems& p) {
  const bool count_ok = p.number(f + "/count", static_cast<double>(s.count), NumberRule::count(1), "");
  const bool dmin_ok = p.number(f + "/diameter_min_m", s.diameter_min_m, NumberRule::positive(), "m");
  bool dmax_ok = p.number(f + "/diameter_max_m", s.diameter_max_m, NumberRule::positive(), "m");
  if (dmin_ok && dmax_ok && s.diameter_max_m < s.diameter_min_m) {
    p.add(f + "/diameter_max_m", "must be >= diameter_min_m = " + format_number(s.diameter_min_m) +
                                     " m (D is uniform in [min, max]), got " + format_number(s.diameter_max_m) +
                                     " m; raise it or lower diameter_min_m");
    dmax_ok = false;
  }
  p.number(f + "/max_attempts_per_particle", s.max_attempts_per_particle, kMaxAttempts, "");
  const bool box_ok = position_box(f + "/box_min_m", f + "/box_max_m", s.box_min, s.box_max, p);
  if (!(count_ok && dmin_ok && dmax_ok && box_ok && shape)) return;
  // Mean of D^3 for D uniform in [a, b]: (b^4 - a^4) / (4 (b - a)).
  const double a = s.diameter_min_m, b = s.diameter_max_m;
  const double mean_d3 = b > a ? (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a)) : a * a * a;
  const double solid = static_cast<double>(s.count) * std::numbers::pi / 6 * mean_d3 * shape->min_volume;
  // Centres lie in the box, so the particles may reach half a length beyond it.
  double container = 1.0;
  for (std::size_t i = 0; i < 3; ++i) container *= s.box_max[i] - s.box_min[i] + shape->length * b;
  if (solid > kMaxRandomSolidFraction * container) {
    p.add(f + "/count", "cannot be satisfied: " + std::to_string(s.count) + " particles need at least " +
                            three_digits(solid) + " m3 of solid, but a random packing fills at most " +
                            three_digits(kMaxRandomSolidFraction) + " of the " + three_digits(container) +
                            " m3 around the box; enlarge the box or lower the count");
  }
}

void check_lattice(const ParticleSourceDef& s, const std::string& f, const std::optional<ShapeExtent>& shape,
                   FieldProblems& p) {
  const bool origin_ok = position3(f + "/origin_m", s.origin, p);
  bool counts_ok = true;
  for (std::size_t a = 0; a < 3; ++a)
    counts_ok = p.number(f + "/counts/" + std::to_string(a), s.counts[a],
                         NumberRule{1, kMaxLatticeCount, false, false, true}, "") && counts_ok;
  const bool spacing_ok = p.number(f + "/spacing_m", s.spacing_m, NumberRule::positive(), "m");
  const bool d_ok = p.number(f + "/diameter_m", s.diameter_m, NumberRule::positive(), "m");
  if (s.clusters && s.random_orientation)
    p.number(f + "/max_attempts_per_particle", s.max_attempts_per_particle, kMaxAttempts, "");
  // The last site must be a position too, whatever the counts and the spacing.
  if (origin_ok && counts_ok && spacing_ok) {
    for (std::size_t a = 0; a < 3; ++a) {
      const double last = s.origin[a] + (s.counts[a] - 1) * s.spacing_m;
      if (kCoordinate.accepts(last)) continue;
      p.add(f + "/spacing_m", "puts the last lattice site at " + format_number(last) + " m, beyond the positions allowed (" +
                                  kCoordinate.describe() + " m); lower the spacing or the counts");
      break;
    }
  }
  if (!(spacing_ok && d_ok && shape)) return;
  // Aligned: neighbours must not overlap whatever the shape. Random: the generator
  // turns each cluster until it fits, which needs at least one member diameter.
  const bool random = s.clusters && s.random_orientation;
  const double min_spacing = (random ? shape->member : shape->length) * s.diameter_m;
  if (s.spacing_m < min_spacing) {
    p.add(f + "/spacing_m", "must be >= the " + std::string(random ? "largest member diameter " : "particle length ") +
                                format_number(min_spacing) + " m so that lattice neighbours do not overlap, got " +
                                format_number(s.spacing_m) + " m");
  }
}

void check_list(const ParticleSourceDef& s, const std::string& f, FieldProblems& p) {
  if (s.items.empty()) p.add(f + "/items", "must list at least one particle");
  for (std::size_t i = 0; i < s.items.size(); ++i) {
    const auto& it = s.items[i];
    const std::string fi = f + "/items/" + std::to_string(i);
    position3(fi + "/position_m", it.position, p);
    p.number(fi + "/diameter_m", it.diameter_m, NumberRule::positive(), "m");
    p.finite3(fi + "/velocity_m_per_s", it.velocity, "m/s");
    p.finite3(fi + "/angular_velocity_rad_per_s", it.angular_velocity, "rad/s");
    if (p.finite3(fi + "/axis", it.axis, "") && it.axis == Vec3d{0, 0, 0})
      p.add(fi + "/axis", "must be a non-zero direction (a cluster's body z axis in the world frame), got [0, 0, 0]");
  }
}

void check_support(const ParticleSourceDef& s, const std::string& f, FieldProblems& p) {
  const ElasticSupportDef& e = *s.elastic_support;
  const std::string g = f + "/elastic_support";
  if (s.mobility != Mobility::vertical_only || s.clusters)
    p.add(g, "needs spheres with \"mobility\": \"vertical_only\" (the support is a vertical spring; a sphere that "
             "moves sideways or rotates would slide off it); set /sources/*/mobility or remove elastic_support");
  p.number(g + "/modulus_Pa", e.modulus_Pa, NumberRule::positive(), "Pa");
  p.number(g + "/thickness_m", e.thickness_m, NumberRule::positive(), "m");
  if (e.tributary_area_m2) p.number(g + "/tributary_area_m2", *e.tributary_area_m2, NumberRule::positive(), "m2");
  else if (s.kind != ParticleSourceDef::Kind::lattice)
    p.add(g + "/tributary_area_m2", "is required for a source that is not a lattice (a lattice's default is "
                                    "spacing_m^2): the soil area each sphere carries, in m2");
}

void check_sources(const SceneDef& def, FieldProblems& p) {
  const auto names = material_names(def);
  for (std::size_t k = 0; k < def.sources.size(); ++k) {
    const ParticleSourceDef& s = def.sources[k];
    const std::string f = "/sources/" + std::to_string(k);
    p.name_in(f + "/material", s.material, names, "material", "/materials");
    const std::optional<ShapeExtent> shape =
        s.clusters ? check_cluster_shape(s.cluster_shape, f + "/cluster_shape", p) : ShapeExtent{};
    using Kind = ParticleSourceDef::Kind;
    switch (s.kind) {
      case Kind::file:
        if (s.path.empty())
          p.add(f + "/path", "is required: the particle file (\"# N lx ly lz\", then \"x y z r\" per line, in m)");
        break;
      case Kind::random_cloud: check_random_cloud(s, f, shape, p); break;
      case Kind::lattice: check_lattice(s, f, shape, p); break;
      case Kind::list: check_list(s, f, p); break;
    }
    if (s.elastic_support) check_support(s, f, p);
  }
}

void check_control(const WallControlDef& c, bool plane, const std::string& f, FieldProblems& p) {
  p.finite3(f + "/velocity_m_per_s", c.velocity_m_per_s, "m/s");
  if (c.mode != WallControlDef::Mode::stress) return;
  p.number(f + "/stress_Pa", c.stress_Pa, NumberRule::non_negative(), "Pa");
  // gain 1 closes the whole force error per step against the contacts' stiffness.
  p.number(f + "/gain", c.gain, NumberRule::left_open(0, 1), "");
  if (c.max_speed_m_per_s) p.number(f + "/max_speed_m_per_s", *c.max_speed_m_per_s, NumberRule::positive(), "m/s");
  if (c.area_m2) p.number(f + "/area_m2", *c.area_m2, NumberRule::positive(), "m2");
  else if (plane) p.add(f + "/area_m2", "a stress-controlled plane needs its area (a box face takes it from the box)");
}

void check_walls(const SceneDef& def, FieldProblems& p) {
  const auto names = material_names(def);
  std::unordered_map<std::string, std::string> seen;
  for (std::size_t k = 0; k < def.walls.size(); ++k) {
    const WallDef& w = def.walls[k];
    const std::string f = "/walls/" + std::to_string(k);
    // An unnamed wall is called wall<index> (as build_simulation names it).
    p.unique_name(f + "/name", w.name.empty() ? "wall" + std::to_string(k) : w.name, "wall", seen);
    p.name_in(f + "/material", w.material, names, "material", "/materials");
    p.finite3(f + "/velocity_m_per_s", w.velocity_m_per_s, "m/s");
    if (w.kind == WallDef::Kind::plane) {
      position3(f + "/point_m", w.point, p);
      if (p.finite3(f + "/normal", w.normal, "") && w.normal == Vec3d{0, 0, 0})
        p.add(f + "/normal", "must be a non-zero vector pointing into the domain (towards the particles), got [0, 0, 0]");
    } else {
      position_box(f + "/min_m", f + "/max_m", w.box_min, w.box_max, p);
    }
    static const char* kFace[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    if (w.kind == WallDef::Kind::plane) {
      check_control(w.control, true, f + "/control", p);
    } else {
      for (std::size_t face = 0; face < 6; ++face) check_control(w.face_control[face], false, f + "/faces/" + kFace[face], p);
    }
  }
}

void check_rest_criterion(const RestDef& r, const std::string& f, FieldProblems& p);

void check_run(const RunDef& run, FieldProblems& p) {
  // The config must give one criterion (the reader's rule); a C++ driver that calls
  // step() itself may give none, but two would leave it unclear which one stops.
  std::vector<std::string> given;
  if (run.steps) given.emplace_back("steps");
  if (run.time_s) given.emplace_back("time_s");
  if (run.unbalanced_force_ratio) given.emplace_back("unbalanced_force_ratio");
  if (given.size() > 1)
    p.add("/run", "must give at most one run-length criterion, got " + std::to_string(given.size()) + " (" +
                      quoted_list(given, "and") + "); keep one (\"max_steps\" is only the guard of "
                      "\"unbalanced_force_ratio\")");
  // 0 steps builds the scene and writes its initial state (simulate --steps 0).
  if (run.steps) p.number("/run/steps", static_cast<double>(*run.steps), NumberRule::count(0), "");
  if (run.time_s) p.number("/run/time_s", *run.time_s, NumberRule::positive(), "s");
  if (run.unbalanced_force_ratio)
    p.number("/run/unbalanced_force_ratio", *run.unbalanced_force_ratio, NumberRule::open(0, 1), "");
  if (run.rest) {
    if (run.steps || run.time_s || run.unbalanced_force_ratio)
      p.add("/run/rest", "cannot be combined with another run-length criterion; keep one");
    check_rest_criterion(*run.rest, "/run/rest", p);
  }
  p.number("/run/max_steps", static_cast<double>(run.max_steps), NumberRule::count(1), "");
  if (run.max_time_s) p.number("/run/max_time_s", *run.max_time_s, NumberRule::positive(), "s");
}

void check_rest_criterion(const RestDef& r, const std::string& f, FieldProblems& p) {
  if (!r.unbalanced_force_ratio && !r.max_particle_speed_m_per_s && !r.max_sheet_speed_m_per_s &&
      !r.max_sheet_sag_rate_m_per_s)
    p.add(f, "must give at least one limit: \"unbalanced_force_ratio\", \"max_particle_speed_m_per_s\", "
             "\"max_sheet_speed_m_per_s\" or \"max_sheet_sag_rate_m_per_s\"");
  if (r.unbalanced_force_ratio)
    p.number(f + "/unbalanced_force_ratio", *r.unbalanced_force_ratio, NumberRule::open(0, 1), "");
  if (r.max_particle_speed_m_per_s)
    p.number(f + "/max_particle_speed_m_per_s", *r.max_particle_speed_m_per_s, NumberRule::positive(), "m/s");
  if (r.max_sheet_speed_m_per_s)
    p.number(f + "/max_sheet_speed_m_per_s", *r.max_sheet_speed_m_per_s, NumberRule::positive(), "m/s");
  if (r.max_sheet_sag_rate_m_per_s)
    p.number(f + "/max_sheet_sag_rate_m_per_s", *r.max_sheet_sag_rate_m_per_s, NumberRule::positive(), "m/s");
  p.number(f + "/check_every_steps", static_cast<double>(r.check_every_steps), NumberRule::count(1), "steps");
  p.number(f + "/hold_checks", static_cast<double>(r.hold_checks), NumberRule::count(1), "");
}

void check_region(const RegionDef& r, const std::string& f, FieldProblems& p) {
  if (r.kind == RegionDef::Kind::box) {
    p.box(f + "/min_m", f + "/max_m", r.min, r.max, "m");
    return;
  }
  p.number(f + "/centre_m/0", r.centre[0], NumberRule::any(), "m");
  p.number(f + "/centre_m/1", r.centre[1], NumberRule::any(), "m");
  p.number(f + "/radius_m", r.radius_m, NumberRule::positive(), "m");
}

/// Whether the name is [a-z0-9_]+ (it names a file: stage_<name>.checkpoint).
/// The sag rate is measured on the sheets: without one it never holds, and the run
/// would only end at its guard.
void check_sag_rate_needs_sheet(const SceneDef& def, const RestDef& r, const std::string& f, FieldProblems& p) {
  if (r.max_sheet_sag_rate_m_per_s && def.sheets.empty())
    p.add(f + "/max_sheet_sag_rate_m_per_s", "needs a sheet (/sheets): without one no sag is measured and the run "
                                             "could never come to rest; remove the limit or add the sheet");
}

/// The sheet nodes' own damping, in [0, 1) and only with a sheet (it would damp nothing).
void check_sheet_alpha(const SceneDef& def, const std::optional<double>& alpha, const std::string& f, FieldProblems& p) {
  if (!alpha) return;
  p.number(f, *alpha, NumberRule::right_open(0, 1), "");
  if (def.sheets.empty()) p.add(f, "needs a sheet (/sheets): it damps the sheet nodes only; remove it or add the sheet");
}

bool stage_name_ok(const std::string& n) {
  if (n.empty()) return false;
  for (char c : n)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

void check_stages(const SceneDef& def, FieldProblems& p) {
  const auto names = material_names(def);
  if (!def.stages.empty() && (def.run.steps || def.run.time_s || def.run.unbalanced_force_ratio || def.run.rest))
    p.add("/stages", "and /run are both given: a staged scene gives each stage its own \"run\"; remove /run");
  std::unordered_map<std::string, std::string> seen;
  std::vector<std::string> stage_names;
  for (std::size_t k = 0; k < def.stages.size(); ++k) {
    const StageDef& st = def.stages[k];
    const std::string f = "/stages/" + std::to_string(k);
    if (!stage_name_ok(st.name))
      p.add(f + "/name", "must be a non-empty name of lower-case letters, digits and _ (it names the file "
                         "stage_<name>.checkpoint), got \"" + st.name + "\"");
    else p.unique_name(f + "/name", st.name, "stage", seen);
    stage_names.push_back(st.name);
    if (st.local_alpha) p.number(f + "/damping/local_alpha", *st.local_alpha, NumberRule::right_open(0, 1), "");
    check_sheet_alpha(def, st.sheet_local_alpha, f + "/damping/sheet_local_alpha", p);
    for (std::size_t a = 0; a < st.actions.size(); ++a) {
      const StageActionDef& act = st.actions[a];
      const std::string fa = f + "/actions/" + std::to_string(a);
      if (act.kind == StageActionDef::Kind::remove_particles || act.kind == StageActionDef::Kind::lower_support) {
        check_region(act.region, fa + "/region", p);
        if (act.material) p.name_in(fa + "/material", *act.material, names, "material", "/materials");
      }
      if (act.kind == StageActionDef::Kind::lower_support) {
        p.number(fa + "/speed_m_per_s", act.speed_m_per_s, NumberRule::positive(), "m/s");
        p.number(fa + "/depth_m", act.depth_m, NumberRule::positive(), "m");
        bool supported = false;
        for (const ParticleSourceDef& src : def.sources) supported = supported || src.elastic_support.has_value();
        if (!supported)
          p.add(fa, "(lower_support) needs spheres on an elastic support (sources[].elastic_support): it moves "
                    "their springs' rest height; a scene without supports removes its trapdoor with remove_particles");
      } else if (act.kind == StageActionDef::Kind::set_friction) {
        if (!act.material) p.add(fa + "/material", "is required: the material whose friction coefficient is set");
        else p.name_in(fa + "/material", *act.material, names, "material", "/materials");
        p.number(fa + "/friction_coefficient", act.friction_coefficient, NumberRule::non_negative(), "");
      }
    }
    const RunDef& r = st.run;
    const int given = (r.steps ? 1 : 0) + (r.time_s ? 1 : 0) + (r.unbalanced_force_ratio ? 1 : 0) + (r.rest ? 1 : 0);
    if (given != 1)
      p.add(f + "/run", "must give exactly one criterion: \"steps\", \"time_s\", \"unbalanced_force_ratio\" or "
                        "\"rest\", got " + std::to_string(given));
    if (r.steps) p.number(f + "/run/steps", static_cast<double>(*r.steps), NumberRule::count(0), "");
    if (r.time_s) p.number(f + "/run/time_s", *r.time_s, NumberRule::positive(), "s");
    if (r.unbalanced_force_ratio)
      p.number(f + "/run/unbalanced_force_ratio", *r.unbalanced_force_ratio, NumberRule::open(0, 1), "");
    if (r.rest) {
      check_rest_criterion(*r.rest, f + "/run/rest", p);
      check_sag_rate_needs_sheet(def, *r.rest, f + "/run/rest", p);
    }
    p.number(f + "/run/max_steps", static_cast<double>(r.max_steps), NumberRule::count(1), "");
    if (r.max_time_s) p.number(f + "/run/max_time_s", *r.max_time_s, NumberRule::positive(), "s");
  }
  if (def.start_stage) {
    if (def.stages.empty()) p.add("/start_stage", "needs /stages (it names the stage a restart starts at)");
    else if (!def.restart_from)
      p.add("/start_stage", "needs /restart_from (the checkpoint of the stages before it, e.g. stage_<name>.checkpoint)");
    else p.name_in("/start_stage", *def.start_stage, stage_names, "stage", "/stages");
  }
}

void check_rest(const SceneDef& def, FieldProblems& p) {
  p.finite3("/gravity_m_per_s2", def.gravity_m_per_s2, "m/s2");
  if (def.time_step.dt_s) p.number("/time_step/dt_s", *def.time_step.dt_s, NumberRule::positive(), "s");
  p.number("/time_step/safety_factor", def.time_step.safety_factor, NumberRule::left_open(0, 1), "");
  // alpha = 1 would remove every unbalanced force: nothing could move.
  p.number("/damping/local_alpha", def.damping.local_alpha, NumberRule::right_open(0, 1), "");
  check_sheet_alpha(def, def.damping.sheet_local_alpha, "/damping/sheet_local_alpha", p);
  check_run(def.run, p);
  if (def.run.rest) check_sag_rate_needs_sheet(def, *def.run.rest, "/run/rest", p);
  p.number("/threads", def.threads, NumberRule{1, kMaxThreads, false, false, true}, "");
  const auto& d = def.domain;
  if (d.min && d.max) position_box("/domain/min_m", "/domain/max_m", *d.min, *d.max, p);
  else if (d.min) position3("/domain/min_m", *d.min, p);
  else if (d.max) position3("/domain/max_m", *d.max, p);
  p.number("/neighbors/skin_m", def.neighbors.skin_m, NumberRule::non_negative(), "m");
  p.number("/neighbors/sort_every_rebuilds", def.neighbors.sort_every_rebuilds, NumberRule::count(0), "");
  p.number("/neighbors/inner_skin_fraction", def.neighbors.inner_skin_fraction, NumberRule::closed(0, 1), "");
  const auto& o = def.output;
  p.number("/output/vtu_every_steps", static_cast<double>(o.vtu_every_steps), NumberRule::count(0), "steps");
  p.number("/output/csv_every_steps", static_cast<double>(o.csv_every_steps), NumberRule::count(0), "steps");
  p.number("/output/checkpoint_every_steps", static_cast<double>(o.checkpoint_every_steps), NumberRule::count(0),
           "steps");
  if (def.restart_from && def.restart_from->empty())
    p.add("/restart_from", "must name a checkpoint file, got \"\" (leave it out, or null, to start afresh)");
}

}  // namespace

std::vector<FieldProblem> scene_problems(const SceneDef& def) {
  FieldProblems p;
  check_materials(def, p);
  check_sources(def, p);
  check_walls(def, p);
  check_rest(def, p);
  check_stages(def, p);
  return p.all();
}

void validate_scene(const SceneDef& def) {
  const auto problems = scene_problems(def);
  if (problems.empty()) return;
  std::string msg = "invalid scene, " + std::to_string(problems.size()) + (problems.size() == 1 ? " error:" : " errors:");
  for (const auto& e : problems) msg += "\n  " + e.pointer + ": " + e.message;
  throw SceneError(msg);
}

std::optional<std::int32_t> find_material(const SceneDef& def, const std::string& name) {
  for (std::size_t m = 0; m < def.materials.size(); ++m)
    if (def.materials[m].name == name) return static_cast<std::int32_t>(m);
  return std::nullopt;
}

std::string unknown_material_message(const SceneDef& def, const std::string& pointer, const std::string& name) {
  FieldProblems p;
  p.name_in(pointer, name, material_names(def), "material", "/materials");
  return p.empty() ? pointer + ": material \"" + name + "\" is known" : pointer + ": " + p.all().front().message;
}

}  // namespace voidspan::dem
