// build_simulation: validates the scene, fills the stores from the particle sources and
// walls, builds the first neighbour lists, chooses/validates dt, and assembles the stage
// list once from what the scene contains (architecture.md: a scene pays only for what
// it contains).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "dem_fem/checkpoint/checkpoint.h"
#include "dem_fem/core/added_forces.h"
#include "dem_fem/clusters/cluster_integrate.h"
#include "dem_fem/contacts/pair_forces.h"
#include "dem_fem/coupling/sheet_system.h"
#include "dem_fem/diagnostics/domain_check.h"
#include "dem_fem/diagnostics/energy.h"
#include "dem_fem/integrate/leapfrog.h"
#include "dem_fem/integrate/time_step.h"
#include "dem_fem/neighbors/spatial_sort.h"
#include "dem_fem/neighbors/verlet_build.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/scene/particle_sources.h"
#include "dem_fem/support/elastic_support.h"
#include "dem_fem/scene/simulation.h"
#include "dem_fem/scene/stage_assembly.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/core/sphere_pipeline.h"
#include "dem_fem/def/validate_scene.h"
#include "dem_fem/walls/wall_forces.h"

namespace voidspan::dem {

namespace {

constexpr double kPi = std::numbers::pi;

int sphere_range_of(Mobility m) {
  switch (m) {
    case Mobility::free: return SphereRanges::kFree;
    case Mobility::no_rotation: return SphereRanges::kNoRotation;
    case Mobility::vertical_only: return SphereRanges::kVertical;
    case Mobility::fixed: return SphereRanges::kFixed;
  }
  return SphereRanges::kFree;
}

void push_sphere(SimulationState& s, const BodySpec& b, double r, double inv_m, double inv_i, std::int32_t cluster,
                 std::int64_t id) {
  ParticleStore& p = s.p;
  p.x.push_back(b.position[0]);
  p.y.push_back(b.position[1]);
  p.z.push_back(b.position[2]);
  const bool moves = b.mobility != Mobility::fixed && cluster < 0;
  p.vx.push_back(moves && b.mobility != Mobility::vertical_only ? b.velocity[0] : 0.0);
  p.vy.push_back(moves && b.mobility != Mobility::vertical_only ? b.velocity[1] : 0.0);
  p.vz.push_back(moves ? b.velocity[2] : 0.0);
  const bool spins = moves && b.mobility == Mobility::free;
  p.wx.push_back(spins ? b.omega[0] : 0.0);
  p.wy.push_back(spins ? b.omega[1] : 0.0);
  p.wz.push_back(spins ? b.omega[2] : 0.0);
  for (auto* a : {&p.fx, &p.fy, &p.fz, &p.tx, &p.ty, &p.tz}) a->push_back(0.0);
  p.radius.push_back(r);
  p.inv_mass.push_back(inv_m);
  p.inv_inertia.push_back(inv_i);
  p.material.push_back(b.material);
  p.cluster.push_back(cluster);
  s.cold.id.push_back(id);
}

void push_cluster(SimulationState& s, const BodySpec& b, const ResolvedShape& sh, double density, std::int64_t cid,
                  std::int64_t& sphere_id) {
  ClusterStore& cs = s.clusters;
  const double D = b.diameter;
  const double mass = density * sh.unit.volume * D * D * D;
  const double I[3] = {density * sh.unit.principal[0] * std::pow(D, 5), density * sh.unit.principal[1] * std::pow(D, 5),
                       density * sh.unit.principal[2] * std::pow(D, 5)};
  const bool fixed = b.mobility == Mobility::fixed;
  const Quat q = cluster_orientation(sh, b.axis);
  const auto c = static_cast<std::int32_t>(cs.size());
  cs.x.push_back(b.position[0]);
  cs.y.push_back(b.position[1]);
  cs.z.push_back(b.position[2]);
  const bool lateral = !fixed && b.mobility != Mobility::vertical_only;
  cs.vx.push_back(lateral ? b.velocity[0] : 0.0);
  cs.vy.push_back(lateral ? b.velocity[1] : 0.0);
  cs.vz.push_back(fixed ? 0.0 : b.velocity[2]);
  const bool spins = b.mobility == Mobility::free;
  const double w[3] = {spins ? b.omega[0] : 0.0, spins ? b.omega[1] : 0.0, spins ? b.omega[2] : 0.0};
  cs.wx.push_back(w[0]);
  cs.wy.push_back(w[1]);
  cs.wz.push_back(w[2]);
  // L = R I R^T w (world)
  double wb[3], L[3];
  rotate_inverse(q, w[0], w[1], w[2], wb[0], wb[1], wb[2]);
  rotate(q, I[0] * wb[0], I[1] * wb[1], I[2] * wb[2], L[0], L[1], L[2]);
  cs.Lx.push_back(L[0]);
  cs.Ly.push_back(L[1]);
  cs.Lz.push_back(L[2]);
  cs.qw.push_back(q.w);
  cs.qx.push_back(q.x);
  cs.qy.push_back(q.y);
  cs.qz.push_back(q.z);
  for (auto* a : {&cs.fx, &cs.fy, &cs.fz, &cs.tx, &cs.ty, &cs.tz}) a->push_back(0.0);
  cs.mass.push_back(mass);
  cs.inv_mass.push_back(fixed ? 0.0 : 1.0 / mass);
  cs.inv_i1.push_back(1.0 / I[0]);
  cs.inv_i2.push_back(1.0 / I[1]);
  cs.inv_i3.push_back(1.0 / I[2]);
  cs.i_min.push_back(std::min({I[0], I[1], I[2]}));
  cs.mobility.push_back(static_cast<std::int32_t>(b.mobility));
  cs.id.push_back(cid);
  if (cs.member_begin.empty()) cs.member_begin.push_back(static_cast<std::uint32_t>(s.p.size()));
  const auto pos = member_world_positions(sh, D, q, b.position);
  for (std::size_t m = 0; m < pos.size(); ++m) {
    BodySpec mb = b;
    mb.position = pos[m];
    push_sphere(s, mb, sh.radii[m] * D, fixed ? 0.0 : 1.0 / mass, 0.0, c, sphere_id++);
    cs.ox.push_back(sh.body_offsets[m][0] * D);
    cs.oy.push_back(sh.body_offsets[m][1] * D);
    cs.oz.push_back(sh.body_offsets[m][2] * D);
  }
  cs.member_begin.push_back(static_cast<std::uint32_t>(s.p.size()));
}

/// Spheres in range order, then clusters in mobility order; ids in scene order.
void fill_stores(SimulationState& s, const std::vector<BodySpec>& bodies, const std::vector<ResolvedShape>& shapes) {
  std::vector<std::int64_t> first_sphere_id(bodies.size()), cluster_id(bodies.size(), -1);
  std::int64_t sid = 0, cid = 0;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    first_sphere_id[k] = sid;
    if (bodies[k].cluster) {
      cluster_id[k] = cid++;
      sid += static_cast<std::int64_t>(shapes[shape_index(bodies[k])].radii.size());
    } else {
      ++sid;
    }
  }
  for (int r = SphereRanges::kFree; r < SphereRanges::kMembers; ++r) {
    s.ranges.begin[static_cast<std::size_t>(r)] = s.p.size();
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const BodySpec& b = bodies[k];
      if (b.cluster || sphere_range_of(b.mobility) != r) continue;
      const double rad = 0.5 * b.diameter;
      const double m = s.def.materials[static_cast<std::size_t>(b.material)].density_kg_per_m3 * 4.0 / 3.0 * kPi * rad * rad * rad;
      const bool fixed = b.mobility == Mobility::fixed;
      push_sphere(s, b, rad, fixed ? 0.0 : 1.0 / m, b.mobility == Mobility::free ? 1.0 / (0.4 * m * rad * rad) : 0.0, -1,
                  first_sphere_id[k]);
    }
  }
  s.ranges.begin[SphereRanges::kMembers] = s.p.size();
  for (int r = SphereRanges::kFree; r < SphereRanges::kMembers; ++r)
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const BodySpec& b = bodies[k];
      if (!b.cluster || sphere_range_of(b.mobility) != r) continue;
      std::int64_t id = first_sphere_id[k];
      push_cluster(s, b, shapes[shape_index(b)],
                   s.def.materials[static_cast<std::size_t>(b.material)].density_kg_per_m3, cluster_id[k], id);
    }
  s.ranges.begin[SphereRanges::kCount] = s.p.size();
}

/// The source of each sphere in store order (-1 for cluster members: no support).
std::vector<std::int32_t> sources_of_spheres(const SimulationState& s, const std::vector<BodySpec>& bodies,
                                             const std::vector<ResolvedShape>& shapes) {
  std::vector<std::int32_t> by_id;
  for (const BodySpec& b : bodies) {
    if (!b.cluster) by_id.push_back(static_cast<std::int32_t>(b.source));
    else by_id.resize(by_id.size() + shapes[shape_index(b)].radii.size(), -1);
  }
  std::vector<std::int32_t> out(s.p.size(), -1);
  for (std::size_t i = 0; i < s.p.size(); ++i) out[i] = by_id[static_cast<std::size_t>(s.cold.id[i])];
  return out;
}

/// The index of the material a wall names. validate_scene has already rejected unknown
/// names; this still refuses one instead of falling back to material 0, which would give
/// the wall another material's stiffness without a word.
std::int32_t material_of(const SceneDef& def, const std::string& name, const std::string& pointer) {
  if (const auto m = find_material(def, name)) return *m;
  throw SceneError(unknown_material_message(def, pointer, name));
}

bool moves(const Vec3d& v) { return v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0; }

void add_plane(WallStore& w, const std::string& name, std::int32_t mat, const Vec3d& pt, const Vec3d& n,
               const Vec3d& velocity, const WallControlDef& control, std::int32_t box_first) {
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  using Mode = WallControlDef::Mode;
  // A nonzero legacy velocity_m_per_s on a fixed control means velocity control.
  const Mode mode = control.mode == Mode::fixed && moves(velocity) ? Mode::velocity : control.mode;
  const Vec3d v = mode == Mode::velocity && control.mode == Mode::fixed ? velocity : control.velocity_m_per_s;
  w.name.push_back(name);
  w.point.push_back({pt[0], pt[1], pt[2]});
  w.normal.push_back({n[0] / len, n[1] / len, n[2] / len});
  w.velocity.push_back({mode == Mode::velocity ? v[0] : 0.0, mode == Mode::velocity ? v[1] : 0.0,
                        mode == Mode::velocity ? v[2] : 0.0});
  w.force.push_back({0, 0, 0});
  w.material.push_back(mat);
  w.contact_count.push_back(0);
  w.point_at_rebuild.push_back({pt[0], pt[1], pt[2]});
  w.mode.push_back(mode == Mode::fixed ? WallStore::kFixed : mode == Mode::velocity ? WallStore::kVelocity
                                                                                       : WallStore::kStress);
  w.target_stress.push_back(control.stress_Pa);
  w.gain.push_back(control.gain);
  w.max_speed.push_back(control.max_speed_m_per_s.value_or(-1.0));  // < 0: set from dt at build
  w.area.push_back(control.area_m2.value_or(-1.0));
  w.box_first.push_back(box_first);
  w.stress.push_back(0.0);
}

void build_walls(SimulationState& s) {
  static const char* kFace[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  for (std::size_t k = 0; k < s.def.walls.size(); ++k) {
    const WallDef& w = s.def.walls[k];
    const std::int32_t mat = material_of(s.def, w.material, "/walls/" + std::to_string(k) + "/material");
    const std::string name = w.name.empty() ? "wall" + std::to_string(k) : w.name;
    if (w.kind == WallDef::Kind::plane) {
      add_plane(s.walls, name, mat, w.point, w.normal, w.velocity_m_per_s, w.control, -1);
      continue;
    }
    const auto first = static_cast<std::int32_t>(s.walls.size());
    for (int f = 0; f < 6; ++f) {
      const auto a = static_cast<std::size_t>(f / 2);
      Vec3d pt = w.box_min, n{0, 0, 0};
      if (f % 2 == 1) pt = w.box_max;
      n[a] = f % 2 == 0 ? 1.0 : -1.0;
      add_plane(s.walls, name + "." + kFace[f], mat, pt, n, w.velocity_m_per_s, w.face_control[static_cast<std::size_t>(f)],
                first);
    }
  }
}

/// The stress-controlled walls' default speed cap: 1 % of the smallest sphere radius per
/// step, so that no contact's overlap changes by more than that in one step.
void set_servo_speed_caps(SimulationState& s) {
  double rmin = 1e300;
  for (double r : s.p.radius) rmin = std::min(rmin, r);
  for (std::size_t w = 0; w < s.walls.size(); ++w)
    if (s.walls.max_speed[w] < 0.0) s.walls.max_speed[w] = s.p.size() > 0 && s.dt > 0 ? 0.01 * rmin / s.dt : 0.0;
}

/// Domain for the leave policy: given, or the bounding box of spheres and wall points
/// enlarged by half its size (and at least 10 largest radii) on every side.
void set_domain(SimulationState& s) {
  if (s.def.domain.min && s.def.domain.max) {
    for (int a = 0; a < 3; ++a) {
      s.domain_min[a] = (*s.def.domain.min)[static_cast<std::size_t>(a)];
      s.domain_max[a] = (*s.def.domain.max)[static_cast<std::size_t>(a)];
    }
    return;
  }
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  const double* c[3] = {s.p.x.data(), s.p.y.data(), s.p.z.data()};
  for (std::size_t i = 0; i < s.p.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a][i] - s.p.radius[i]);
      hi[a] = std::max(hi[a], c[a][i] + s.p.radius[i]);
    }
  for (const auto& pt : s.walls.point)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], pt[static_cast<std::size_t>(a)]);
      hi[a] = std::max(hi[a], pt[static_cast<std::size_t>(a)]);
    }
  double ext = 0.0;
  for (int a = 0; a < 3; ++a) ext = std::max(ext, hi[a] - lo[a]);
  const double margin = std::max(0.5 * ext, 10.0 * s.neighbors.max_radius);
  for (int a = 0; a < 3; ++a) {
    s.domain_min[a] = (s.def.domain.min ? (*s.def.domain.min)[static_cast<std::size_t>(a)] : lo[a] - margin);
    s.domain_max[a] = (s.def.domain.max ? (*s.def.domain.max)[static_cast<std::size_t>(a)] : hi[a] + margin);
  }
}

}  // namespace

void build_stages(SimulationState& s) {
  StageList& L = s.stages;
  const bool has_walls = s.walls.size() > 0;
  const bool damped = s.local_alpha > 0.0;
  // A scene of sheets alone has no sphere to find neighbours of, move or check.
  const bool spheres = s.p.size() > 0;
  if (spheres) L.add("neighbors", &refresh_neighbors_stage);
  add_sheet_contact_stage(s);  // before "spheres": it fills their inbox
  if (spheres) add_support_stage(s);  // the same
  if (spheres) {
    const bool integrated = s.ranges.first(SphereRanges::kFree) < s.ranges.last(SphereRanges::kVertical);
    SpherePipeline phases;
    phases[SpherePhase::pair_forces] = select_pair_phase(s.materials, s.ledger);
    phases[SpherePhase::pair_gather] = pair_gather_phase();
    if (has_walls) phases[SpherePhase::wall_forces] = select_wall_phase(s.materials, s.ledger);
    if (!s.inboxes.empty()) phases[SpherePhase::added_forces] = added_forces_phase();
    if (integrated) phases[SpherePhase::integrate_spheres] = select_sphere_integrate_phase(damped, s.ledger);
    add_sphere_pipeline_stage(s, phases);
    if (s.clusters.size() > 0) L.add("cluster_reduce", &cluster_reduce_stage);
    L.add("check_finite", &check_finite_stage);
    if (s.clusters.size() > 0) L.add("integrate_clusters", select_cluster_integrate_stage(damped, s.ledger));
  }
  add_sheet_stage(s);  // after every particle integration (time levels: coupling/sheet_system.h)
  if (has_walls && s.walls.any_movable()) L.add("walls_move", &walls_move_stage);
  if (spheres) L.add("domain", &domain_check_stage);
}

namespace {

/// A given /time_step/dt_s replaces the default (or, on a restart, the checkpoint's
/// step) once it passes the stability check.
void apply_given_time_step(SimulationState& s) {
  if (!s.def.time_step.dt_s) return;
  const double dt = *s.def.time_step.dt_s;
  if (dt > s.dt_estimate.critical_s) {
    std::ostringstream os;
    os << "/time_step/dt_s = " << dt << " s is above the stable limit " << s.dt_estimate.critical_s << " s set by "
       << (s.dt_estimate.limiting_is_cluster ? "cluster" : "sphere") << " id " << s.dt_estimate.limiting_id
       << " (material \"" << s.dt_estimate.limiting_material << "\", " << s.dt_estimate.limiting_dof
       << "); use dt <= " << s.dt_estimate.critical_s << " s or omit dt_s (default " << s.dt << " s)";
    throw SceneError(os.str());
  }
  check_sheet_time_step(s, dt);
  s.dt = dt;
}

/// Names the part whose limit is the step in use (TimeStepLimits::limited_by).
void name_time_step_limit(SimulationState& s, bool restarted) {
  TimeStepLimits& L = s.dt_limits;
  // An auto mass-scaled sheet is made to follow the particles' step and may come out a
  // rounding below it: the particles set the step then.
  if (s.def.time_step.dt_s) L.limited_by = "dt_s";
  else if (std::fabs(s.dt - L.particles_s) <= 1e-9 * L.particles_s) L.limited_by = "particles";
  else if (s.dt == L.sheet_s) L.limited_by = "sheet";
  else if (s.dt == L.sheet_contact_s) L.limited_by = "sheet_contact";
  else L.limited_by = restarted ? "checkpoint" : "default";
}

/// dt = min of the particles', the sheets' and the sheet contacts' limits times the
/// safety factor (physics.md decision 6), or the given dt_s once it passes all three.
void choose_time_step(SimulationState& s) {
  const double safety = s.def.time_step.safety_factor;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const bool particles = s.p.size() > 0;
  s.dt_limits = particles ? particle_time_step_limit(s, safety) : TimeStepLimits{};
  s.dt_limits.safety = safety;
  // With sheets, fixed particles alone (no finite particle limit) leave the sheets' limits
  // to set the step (a pull-out between fixed spheres); without sheets default_time_step
  // asks for dt_s.
  const bool movable = std::isfinite(s.dt_limits.particles_s);
  double dt = particles && (movable || !s.sheets) ? default_time_step(s, s.dt_limits) : kInf;
  if (particles) s.dt_estimate = estimate_critical_time_step(s);
  else s.dt_estimate.critical_s = kInf;
  if (s.sheets) {
    // Auto mass scaling aims at the step the run will take: the given one, or the particles'.
    const bool given = s.def.time_step.dt_s.has_value();
    dt = std::min(dt, choose_sheet_time_step(s, given ? *s.def.time_step.dt_s : dt, given ? 1.0 : safety, true));
    if (!std::isfinite(dt)) dt = safety * 1e-5;  // nothing limits it: as default_time_step does
  }
  s.dt = dt;
  apply_given_time_step(s);
  s.dt_estimate.chosen_s = s.dt;
  name_time_step_limit(s, false);
  check_stage_sheet_damping(s);
}

/// Neighbour grid sanity: a skin or cell size of 0, NaN or Inf would make the cell grid
/// degenerate (the binning could never bound its cell count); name the field instead.
void check_neighbor_grid(const SimulationState& s, const std::string& origin) {
  const NeighborState& nb = s.neighbors;
  std::ostringstream os;
  if (!std::isfinite(nb.skin) || nb.skin < 0.0) {
    os << origin << ": Verlet skin = " << nb.skin << " m is not a finite length >= 0; set /neighbors/skin_m > 0";
    throw SceneError(os.str());
  }
  const double h = 2.0 * nb.max_radius + nb.skin;
  if (!std::isfinite(nb.max_radius) || !(nb.max_radius > 0.0) || !std::isfinite(h) || !(h > 0.0)) {
    os << origin << ": neighbour cell size 2 * max radius + skin = 2 * " << nb.max_radius << " + " << nb.skin
       << " m must be finite and > 0 (particle radii must be > 0; /neighbors/skin_m)";
    throw SceneError(os.str());
  }
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(s.domain_min[a]) || !std::isfinite(s.domain_max[a]) || !(s.domain_max[a] > s.domain_min[a])) {
      os << origin << ": domain [" << s.domain_min[a] << ", " << s.domain_max[a] << "] on axis " << a
         << " is empty or not finite; set /domain/min_m and /domain/max_m";
      throw SceneError(os.str());
    }
}

/// The spheres the scene's sources generate, by id (their material): a restart scene
/// that has sources must have those of the checkpoint (some may have been removed
/// since; the radii may have been scaled, scale_particle_sizes).
struct ParticleSet {
  std::vector<std::int32_t> material;
};

ParticleSet particle_set(const SimulationState& s) {
  ParticleSet set;
  set.material.assign(s.p.size(), -1);
  for (std::size_t i = 0; i < s.p.size(); ++i) set.material[static_cast<std::size_t>(s.cold.id[i])] = s.p.material[i];
  return set;
}

void check_particle_set(const SimulationState& s, const ParticleSet& set, const std::string& path) {
  if (set.material.empty()) return;  // a restart scene without sources takes the checkpoint's
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const std::int64_t id = s.cold.id[i];
    const bool known = id >= 0 && static_cast<std::size_t>(id) < set.material.size();
    if (known && set.material[static_cast<std::size_t>(id)] == s.p.material[i]) continue;
    throw SceneError("/restart_from: \"" + path + "\" holds sphere id " + std::to_string(id) +
                     (known ? " of another material than in" : ", which is not among") +
                     " the spheres of this scene's /sources: the checkpoint was written by another particle set; "
                     "restart with the sources that wrote it (or with none)");
  }
}

/// Restored state must be self-consistent before anything is derived from it.
void check_restored_state(const SimulationState& s, const std::string& path) {
  const std::string f = "/restart_from: \"" + path + "\"";
  const std::size_t n = s.p.size();
  if (n == 0 && !s.sheets) throw SceneError(f + " holds no particles; nothing to restart (add /sources or use another checkpoint)");
  bool sizes_ok = s.cold.id.size() == n;
  const_cast<ParticleStore&>(s.p).for_each_array([&](auto& v) { sizes_ok = sizes_ok && v.size() == n; });
  for (std::size_t r = 0; r + 1 < s.ranges.begin.size(); ++r)
    sizes_ok = sizes_ok && s.ranges.begin[r] <= s.ranges.begin[r + 1];
  sizes_ok = sizes_ok && s.ranges.begin.front() == 0 && s.ranges.begin.back() == n;
  if (s.clusters.size() > 0)
    sizes_ok = sizes_ok && s.clusters.member_begin.size() == s.clusters.size() + 1 &&
               s.clusters.member_begin.front() == s.ranges.begin[SphereRanges::kMembers] &&
               s.clusters.member_begin.back() == n;
  if (!sizes_ok) throw SceneError(f + " has inconsistent particle arrays (corrupt file)");
}

}  // namespace

Simulation build_simulation(const SceneDef& def) {
  validate_scene(def);
  auto st = std::make_unique<SimulationState>();
  SimulationState& s = *st;
  s.def = def;
  s.threads = def.threads;
  s.gx = def.gravity_m_per_s2[0];
  s.gy = def.gravity_m_per_s2[1];
  s.gz = def.gravity_m_per_s2[2];
  s.local_alpha = def.damping.local_alpha;
  s.sheet_local_alpha = def.damping.sheet_local_alpha;
  s.leave_policy = def.domain.leave_policy;
  s.ledger = def.output.energy_ledger;
  s.materials = make_material_table(def.materials);
  register_core_sections(s);
  register_core_sphere_keyed(s);

  std::vector<ResolvedShape> shapes(def.sources.size());
  for (std::size_t k = 0; k < def.sources.size(); ++k)
    if (def.sources[k].clusters) shapes[k] = resolve_shape(def.sources[k].cluster_shape);
  const std::vector<BodySpec> bodies = generate_bodies(def, shapes);  // appends per-body shapes
  fill_stores(s, bodies, shapes);
  build_elastic_support(s, sources_of_spheres(s, bodies, shapes));
  register_stage_state(s);
  build_walls(s);
  build_sheet_system(s, !def.restart_from);
  s.neighbors.sort_every_builds = def.neighbors.sort_every_rebuilds;
  Simulation sim(std::move(st));

  if (def.restart_from) {
    // Everything derived from particles (skin, largest radius, domain, dt, Verlet
    // reference state, stage list) comes from the restored state, not from the
    // scene's sources: a restart scene may have none. Restoring replaces the stores.
    // A dt_s given by the restart scene overrides the checkpoint's step (e.g. a bed
    // settled with a long step, then run with a short one).
    const ParticleSet scene_set = particle_set(s);
    read_checkpoint(sim, *def.restart_from);  // restores the ledger too
    check_restored_state(s, *def.restart_from);
    check_particle_set(s, scene_set, *def.restart_from);
    if (s.p.size() > 0) check_neighbor_grid(s, "/restart_from");
    s.dt_estimate = estimate_critical_time_step(s);
    s.dt_limits = particle_time_step_limit(s, s.def.time_step.safety_factor);
    choose_sheet_time_step(s, s.dt, s.def.time_step.safety_factor, false);  // limits only: masses are restored
    apply_given_time_step(s);
    s.dt_estimate.chosen_s = s.dt;
    name_time_step_limit(s, true);
    check_stage_sheet_damping(s);
    set_servo_speed_caps(s);
    build_stages(s);
    return sim;
  }

  if (s.p.size() == 0 && !s.sheets)
    throw SceneError("/sources: the scene produces no particles (empty or missing sources) and has no sheet; add a "
                     "source or a sheet, or set /restart_from");
  if (s.p.size() == 0) {  // sheets alone: no neighbour lists, no domain
    choose_time_step(s);
    build_stages(s);
    start_energy_ledger(s);
    return sim;
  }
  double rmin = 1e300;
  for (double r : s.p.radius) {
    s.neighbors.max_radius = std::max(s.neighbors.max_radius, r);
    rmin = std::min(rmin, r);
  }
  s.neighbors.skin = def.neighbors.skin_m > 0 ? def.neighbors.skin_m : 0.2 * rmin;
  s.neighbors.inner_skin = def.neighbors.inner_skin_fraction * s.neighbors.skin;
  set_domain(s);
  check_neighbor_grid(s, def.neighbors.skin_m > 0 ? "/neighbors/skin_m" : "/sources");
  rebuild_neighbors(s, true);
  choose_time_step(s);
  set_servo_speed_caps(s);
  build_stages(s);
  start_energy_ledger(s);
  return sim;
}

}  // namespace voidspan::dem
