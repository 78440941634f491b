#include "dem_fem/def/validate_scene.h"

#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include "dem_fem/def/errors.h"

namespace voidspan::dem {

namespace {

class Problems {
 public:
  void check(bool ok, const std::string& field, double value, const std::string& rule) {
    if (ok) return;
    std::ostringstream os;
    os << field << " = " << value << ": " << rule;
    lines_.push_back(os.str());
  }
  void add(const std::string& line) { lines_.push_back(line); }
  void throw_if_any() const {
    if (lines_.empty()) return;
    std::string msg = "invalid scene:";
    for (const auto& l : lines_) msg += "\n  " + l;
    throw SceneError(msg);
  }

 private:
  std::vector<std::string> lines_;
};

bool finite3(const Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

void check_materials(const SceneDef& def, Problems& p) {
  if (def.materials.empty()) p.add("/materials: at least one material is required");
  std::set<std::string> names;
  for (std::size_t k = 0; k < def.materials.size(); ++k) {
    const MaterialDef& m = def.materials[k];
    const std::string f = "/materials/" + std::to_string(k);
    if (!names.insert(m.name).second) p.add(f + "/name: duplicate material name \"" + m.name + "\"");
    p.check(m.density_kg_per_m3 > 0, f + "/density_kg_per_m3", m.density_kg_per_m3, "must be > 0 [kg/m^3]");
    p.check(m.normal_stiffness_N_per_m > 0, f + "/normal_stiffness_N_per_m", m.normal_stiffness_N_per_m, "must be > 0 [N/m]");
    p.check(m.tangential_stiffness_N_per_m >= 0, f + "/tangential_stiffness_N_per_m", m.tangential_stiffness_N_per_m,
            "must be >= 0 [N/m]");
    p.check(m.friction_coefficient >= 0, f + "/friction_coefficient", m.friction_coefficient, "must be >= 0");
    using Mode = ViscousDampingDef::Mode;
    const auto& v = m.viscous;
    if (v.mode == Mode::restitution) {
      p.check(v.normal > 0 && v.normal <= 1, f + "/viscous/normal", v.normal, "restitution must be in (0, 1]");
    } else if (v.mode == Mode::ratio) {
      p.check(v.normal >= 0 && v.normal < 1, f + "/viscous/normal", v.normal, "damping ratio must be in [0, 1)");
      p.check(v.tangential >= 0 && v.tangential < 1, f + "/viscous/tangential", v.tangential, "damping ratio must be in [0, 1)");
    } else if (v.mode == Mode::rate) {
      p.check(v.normal >= 0, f + "/viscous/normal", v.normal, "rate must be >= 0 [1/s]");
      p.check(v.tangential >= 0, f + "/viscous/tangential", v.tangential, "rate must be >= 0 [1/s]");
    }
  }
}

void check_sources(const SceneDef& def, Problems& p) {
  for (std::size_t k = 0; k < def.sources.size(); ++k) {
    const ParticleSourceDef& s = def.sources[k];
    const std::string f = "/sources/" + std::to_string(k);
    using Kind = ParticleSourceDef::Kind;
    if (s.clusters) {
      const auto& sh = s.cluster_shape;
      if (sh.offsets.empty() || sh.offsets.size() != sh.radii.size())
        p.add(f + "/cluster_shape: offsets and radii must be non-empty and of equal length");
      for (std::size_t m = 0; m < sh.radii.size(); ++m)
        p.check(sh.radii[m] > 0, f + "/cluster_shape/radii/" + std::to_string(m), sh.radii[m], "must be > 0");
    }
    if (s.kind == Kind::random_cloud) {
      p.check(s.count >= 0, f + "/count", static_cast<double>(s.count), "must be >= 0");
      p.check(s.diameter_min_m > 0, f + "/diameter_min_m", s.diameter_min_m, "must be > 0 [m]");
      p.check(s.diameter_max_m >= s.diameter_min_m, f + "/diameter_max_m", s.diameter_max_m, "must be >= diameter_min_m");
      p.check(s.max_attempts_per_particle > 0, f + "/max_attempts_per_particle", s.max_attempts_per_particle, "must be > 0");
      for (int a = 0; a < 3; ++a)
        p.check(s.box_max[static_cast<std::size_t>(a)] > s.box_min[static_cast<std::size_t>(a)],
                f + "/box_max/" + std::to_string(a), s.box_max[static_cast<std::size_t>(a)], "must be > box_min");
    } else if (s.kind == Kind::lattice) {
      p.check(s.diameter_m > 0, f + "/diameter_m", s.diameter_m, "must be > 0 [m]");
      p.check(s.spacing_m >= s.diameter_m, f + "/spacing_m", s.spacing_m, "must be >= diameter_m (no overlap)");
      for (int a = 0; a < 3; ++a)
        p.check(s.counts[static_cast<std::size_t>(a)] >= 0, f + "/counts/" + std::to_string(a),
                s.counts[static_cast<std::size_t>(a)], "must be >= 0");
    } else if (s.kind == Kind::list) {
      for (std::size_t i = 0; i < s.items.size(); ++i) {
        const std::string fi = f + "/items/" + std::to_string(i);
        p.check(s.items[i].diameter_m > 0, fi + "/diameter_m", s.items[i].diameter_m, "must be > 0 [m]");
        if (!finite3(s.items[i].position) || !finite3(s.items[i].velocity) || !finite3(s.items[i].angular_velocity))
          p.add(fi + ": position, velocity and angular_velocity must be finite");
      }
    } else if (s.path.empty()) {
      p.add(f + "/path: a file source needs a path");
    }
  }
}

void check_control(const WallControlDef& c, bool plane, const std::string& f, Problems& p) {
  if (!finite3(c.velocity_m_per_s)) p.add(f + "/velocity_m_per_s: must be finite [m/s]");
  if (c.mode != WallControlDef::Mode::stress) return;
  p.check(std::isfinite(c.stress_Pa) && c.stress_Pa >= 0, f + "/stress_Pa", c.stress_Pa,
          "must be finite and >= 0 [Pa] (compression positive)");
  p.check(c.gain > 0 && c.gain <= 1, f + "/gain", c.gain, "must be in (0, 1] (share of the force error closed per step)");
  if (c.max_speed_m_per_s)
    p.check(*c.max_speed_m_per_s > 0 && std::isfinite(*c.max_speed_m_per_s), f + "/max_speed_m_per_s",
            *c.max_speed_m_per_s, "must be finite and > 0 [m/s]");
  if (c.area_m2)
    p.check(*c.area_m2 > 0 && std::isfinite(*c.area_m2), f + "/area_m2", *c.area_m2, "must be finite and > 0 [m^2]");
  else if (plane)
    p.add(f + "/area_m2: a stress-controlled plane needs its area (a box face takes it from the box)");
}

void check_rest(const SceneDef& def, Problems& p) {
  for (std::size_t k = 0; k < def.walls.size(); ++k) {
    const WallDef& w = def.walls[k];
    const std::string f = "/walls/" + std::to_string(k);
    if (w.kind == WallDef::Kind::plane) {
      const double n = std::sqrt(w.normal[0] * w.normal[0] + w.normal[1] * w.normal[1] + w.normal[2] * w.normal[2]);
      p.check(n > 0 && std::isfinite(n), f + "/normal", n, "length must be > 0");
    } else {
      for (int a = 0; a < 3; ++a)
        p.check(w.box_max[static_cast<std::size_t>(a)] > w.box_min[static_cast<std::size_t>(a)],
                f + "/box_max/" + std::to_string(a), w.box_max[static_cast<std::size_t>(a)], "must be > box_min");
    }
    static const char* kFace[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    if (w.kind == WallDef::Kind::plane) check_control(w.control, true, f + "/control", p);
    else
      for (std::size_t face = 0; face < 6; ++face)
        check_control(w.face_control[face], false, f + "/faces/" + kFace[face], p);
    bool known = false;
    for (const auto& m : def.materials) known = known || m.name == w.material;
    if (!known) p.add(f + "/material: unknown material \"" + w.material + "\"");
  }
  if (def.time_step.dt_s) p.check(*def.time_step.dt_s > 0, "/time_step/dt_s", *def.time_step.dt_s, "must be > 0 [s]");
  p.check(def.time_step.safety_factor > 0 && def.time_step.safety_factor <= 1, "/time_step/safety_factor",
          def.time_step.safety_factor, "must be in (0, 1]");
  p.check(def.damping.local_alpha >= 0 && def.damping.local_alpha < 1, "/damping/local_alpha", def.damping.local_alpha,
          "must be in [0, 1)");
  p.check(def.neighbors.skin_m >= 0, "/neighbors/skin_m", def.neighbors.skin_m, "must be >= 0 [m] (0 = automatic)");
  p.check(def.neighbors.inner_skin_fraction >= 0 && def.neighbors.inner_skin_fraction <= 1,
          "/neighbors/inner_skin_fraction", def.neighbors.inner_skin_fraction, "must be in [0, 1] (0 = no active sublist)");
  p.check(def.neighbors.sort_every_rebuilds >= 0, "/neighbors/sort_every_rebuilds", def.neighbors.sort_every_rebuilds,
          "must be >= 0");
  p.check(def.threads >= 1, "/threads", def.threads, "must be >= 1");
  if (!finite3(def.gravity_m_per_s2)) p.add("/gravity_m_per_s2: must be finite");
  if (def.domain.min && def.domain.max)
    for (int a = 0; a < 3; ++a)
      p.check((*def.domain.max)[static_cast<std::size_t>(a)] > (*def.domain.min)[static_cast<std::size_t>(a)],
              "/domain/max/" + std::to_string(a), (*def.domain.max)[static_cast<std::size_t>(a)], "must be > /domain/min");
}

}  // namespace

void validate_scene(const SceneDef& def) {
  Problems p;
  check_materials(def, p);
  check_sources(def, p);
  check_rest(def, p);
  p.throw_if_any();
}

}  // namespace voidspan::dem
