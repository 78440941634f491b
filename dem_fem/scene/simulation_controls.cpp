// The public calls that change a running simulation: wall control, friction and the
// particle sizes (triaxial preparation by radius expansion, fem-dem §3.5). Each keeps the
// stores consistent (masses, inertia, neighbour lists, the energy ledger) so that the
// next step() continues from a valid state.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem_fem/clusters/cluster_integrate.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/coupling/sheet_system.h"
#include "dem_fem/diagnostics/domain_check.h"
#include "dem_fem/diagnostics/energy.h"
#include "dem_fem/model/permute.h"
#include "dem_fem/scene/stage_assembly.h"
#include "dem_fem/integrate/time_step.h"
#include "dem_fem/scene/simulation.h"
#include "dem_fem/support/elastic_support.h"

namespace voidspan::dem {

namespace {

WallStore& movable_wall(Simulation& sim, std::size_t index, const char* what) {
  WallStore& w = sim.state().walls;
  if (index >= w.size()) throw SceneError(std::string(what) + ": wall index " + std::to_string(index) + " out of range");
  if (w.mode[index] == WallStore::kFixed)
    throw SceneError(std::string(what) + ": wall \"" + w.name[index] +
                     "\" is fixed; declare it with control mode \"velocity\" or \"stress\" in the scene so that the "
                     "wall stage that moves walls is built");
  return w;
}

/// The reference positions follow the spheres (sort, removal).
void remap_reference(SimulationState& s, const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>&) {
  StageStore& g = s.staging;
  if (!g.has_reference) return;
  std::vector<double> scratch;
  for (auto* a : {&g.x_ref, &g.y_ref, &g.z_ref}) gather_in_place(*a, order, scratch);
}

}  // namespace

void register_reference_remap(SimulationState& s) {
  for (const SphereKeyedStore& k : s.sphere_keyed)
    if (k.name == "stage_reference") return;
  s.sphere_keyed.push_back({"stage_reference", &remap_reference});
}

void set_reference_positions(Simulation& sim) {
  SimulationState& s = sim.state();
  register_reference_remap(s);
  s.staging.has_reference = 1;
  s.staging.x_ref = s.p.x;
  s.staging.y_ref = s.p.y;
  s.staging.z_ref = s.p.z;
}

namespace {

/// The index of a material filter (-1: none); SceneError naming the call when unknown.
std::int32_t material_filter(const SimulationState& s, const std::optional<std::string>& material, const char* what) {
  if (!material) return -1;
  for (std::size_t m = 0; m < s.def.materials.size(); ++m)
    if (s.def.materials[m].name == *material) return static_cast<std::int32_t>(m);
  throw SceneError(std::string(what) + ": unknown material \"" + *material + "\"");
}

}  // namespace

std::int64_t remove_particles(Simulation& sim, const RegionDef& region, const std::optional<std::string>& material) {
  SimulationState& s = sim.state();
  const std::int32_t mat = material_filter(s, material, "remove_particles");
  std::vector<std::size_t> gone;
  for (std::size_t i = 0; i < s.p.size(); ++i)
    if ((mat < 0 || s.p.material[i] == mat) && region.contains(s.p.x[i], s.p.y[i], s.p.z[i])) gone.push_back(i);
  if (gone.empty()) return 0;
  const std::size_t before_count = s.p.size();
  // What the removed bodies carry away (kinetic energy, contact and support springs,
  // pending centring terms) leaves the stored terms: booked so the residual is unchanged.
  const double r0 = compute_ledger(s).residual();
  remove_spheres(s, gone);
  const double r1 = compute_ledger(s).residual();
  s.staging.removed_energy += r1 - r0;
  return static_cast<std::int64_t>(before_count - s.p.size());
}

std::int64_t lower_supports(Simulation& sim, const RegionDef& region, const std::optional<std::string>& material,
                            double speed_m_per_s, double depth_m) {
  SimulationState& s = sim.state();
  const std::int32_t mat = material_filter(s, material, "lower_supports");
  if (!(speed_m_per_s > 0.0 && std::isfinite(speed_m_per_s)))
    throw SceneError("lower_supports: speed_m_per_s must be finite and > 0");
  if (!(depth_m > 0.0 && std::isfinite(depth_m))) throw SceneError("lower_supports: depth_m must be finite and > 0");
  return lower_supports(s, region, mat, speed_m_per_s, depth_m);
}

LoweredSupportContact lowered_support_contact(const Simulation& sim) {
  const SimulationState& s = sim.state();
  const SupportStore& sup = s.support;
  LoweredSupportContact c;
  if (!sup.lowering()) return c;
  std::vector<std::uint8_t> lowered(s.p.size(), 0), supported(s.p.size(), 0);
  for (std::size_t k = 0; k < sup.size(); ++k) {
    supported[sup.sphere[k]] = 1;
    lowered[sup.sphere[k]] = sup.rate[k] > 0.0;
    c.spheres += sup.rate[k] > 0.0;
  }
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    if (s.pairs.state[k] == 0) continue;
    const std::uint32_t i = s.pairs.i[k], j = s.pairs.j[k];
    c.particle_contacts += (lowered[i] && !supported[j]) || (lowered[j] && !supported[i]);
  }
  if (s.sheets) {
    const SheetContactStore& sl = s.sheets->slots;
    for (std::size_t k = 0; k < sl.sphere.size(); ++k)
      if (sl.un[k] > 0.0 && lowered[sl.sphere[k]]) c.sheet_force_N += std::max(0.0, -sl.fz[k]);
  }
  return c;
}

void set_local_damping(Simulation& sim, double alpha) {
  SimulationState& s = sim.state();
  if (!(alpha >= 0.0 && alpha < 1.0)) throw SceneError("set_local_damping: local_alpha must be in [0, 1)");
  const bool was = s.local_alpha > 0.0;
  s.local_alpha = alpha;
  s.def.damping.local_alpha = alpha;
  if (was == (alpha > 0.0)) return;
  // The damped and undamped integrators are different instantiations, chosen when the
  // list is built: rebuild it (its timings restart).
  s.stages = StageList{};
  build_stages(s);
}

void set_sheet_damping(Simulation& sim, std::optional<double> alpha) {
  SimulationState& s = sim.state();
  if (alpha && !(*alpha >= 0.0 && *alpha < 1.0))
    throw SceneError("set_sheet_damping: sheet_local_alpha must be in [0, 1)");
  s.sheet_local_alpha = alpha;
  s.def.damping.sheet_local_alpha = alpha;
}

double max_particle_speed(const Simulation& sim) {
  const ParticleStore& p = sim.state().p;
  double v2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.inv_mass[i] > 0) v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  return std::sqrt(v2);
}

double max_sheet_node_speed(const Simulation& sim) {
  const SimulationState& s = sim.state();
  if (!s.sheets) return 0.0;
  const SheetStore& st = s.sheets->store;
  double v2 = 0.0;
  for (std::size_t i = 0; i < st.node_count(); ++i)
    v2 = std::max(v2, st.vx[i] * st.vx[i] + st.vy[i] * st.vy[i] + st.vz[i] * st.vz[i]);
  return std::sqrt(v2);
}

double lowest_sheet_node_z(const Simulation& sim) {
  const SimulationState& s = sim.state();
  if (!s.sheets || s.sheets->store.node_count() == 0) return std::nan("");
  const SheetStore& st = s.sheets->store;
  return *std::min_element(st.z.begin(), st.z.begin() + static_cast<std::ptrdiff_t>(st.node_count()));
}

bool contact_network_formed(const Simulation& sim) {
  const SimulationState& s = sim.state();
  std::int64_t ends = 2 * count_touching_pairs(s) + count_touching_wall_contacts(s);
  if (s.sheets)
    for (double un : s.sheets->slots.un) ends += un > 0;
  return ends > 0 && ends >= count_free_bodies(s);
}

void set_wall_velocity(Simulation& sim, std::size_t index, const Vec3d& v) {
  WallStore& w = movable_wall(sim, index, "set_wall_velocity");
  w.mode[index] = WallStore::kVelocity;
  w.velocity[index] = {v[0], v[1], v[2]};
}

void set_wall_stress_control(Simulation& sim, std::size_t index, double stress_Pa, double gain) {
  WallStore& w = movable_wall(sim, index, "set_wall_stress_control");
  if (!(gain > 0.0 && gain <= 1.0)) throw SceneError("set_wall_stress_control: gain must be in (0, 1]");
  if (w.current_area(index) <= 0.0)
    throw SceneError("set_wall_stress_control: wall \"" + w.name[index] + "\" has no area (give /walls/*/control/area_m2)");
  w.mode[index] = WallStore::kStress;
  w.target_stress[index] = stress_Pa;
  w.gain[index] = gain;
}

void set_friction(Simulation& sim, const std::string& material, double mu) {
  SimulationState& s = sim.state();
  if (!(mu >= 0.0) || !std::isfinite(mu)) throw SceneError("set_friction: friction coefficient must be finite and >= 0");
  bool found = false;
  for (MaterialDef& m : s.def.materials)
    if (m.name == material) {
      m.friction_coefficient = mu;
      found = true;
    }
  if (!found) throw SceneError("set_friction: unknown material \"" + material + "\"");
  // Only mu changes: the law variant (viscous, zeta) chosen at build stays right.
  s.materials = make_material_table(s.def.materials);
}

double friction(const Simulation& sim, const std::string& material) {
  for (const MaterialDef& m : sim.state().def.materials)
    if (m.name == material) return m.friction_coefficient;
  throw SceneError("friction: unknown material \"" + material + "\"");
}

void scale_particle_sizes(Simulation& sim, double factor) {
  SimulationState& s = sim.state();
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw SceneError("scale_particle_sizes: factor must be finite and > 0, got " + std::to_string(factor));
  // The state functions of the ledger jump with the sizes (masses, overlaps): book the
  // jump so the balance holds across it.
  const EnergyLedger before = compute_ledger(s);
  const double phi_before = gravity_potential_term(s);
  const double f3 = factor * factor * factor, f5 = f3 * factor * factor;
  ParticleStore& p = s.p;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.radius[i] *= factor;
    p.inv_mass[i] /= f3;  // members: the cluster's mass, scaled below with it
    p.inv_inertia[i] /= f5;
  }
  ClusterStore& c = s.clusters;
  for (std::size_t k = 0; k < c.size(); ++k) {
    c.mass[k] *= f3;
    c.inv_mass[k] /= f3;
    c.inv_i1[k] /= f5;
    c.inv_i2[k] /= f5;
    c.inv_i3[k] /= f5;
    c.i_min[k] *= f5;
    c.Lx[k] *= f5;  // the same angular velocity with the scaled inertia
    c.Ly[k] *= f5;
    c.Lz[k] *= f5;
  }
  for (auto* o : {&c.ox, &c.oy, &c.oz})
    for (double& v : *o) v *= factor;
  if (c.size() > 0) update_cluster_members(s);
  // Growth shrinks every listed gap: counted as travel by both neighbour criteria.
  NeighborState& nb = s.neighbors;
  if (factor > 1.0) nb.growth += (factor - 1.0) * nb.max_radius;
  nb.max_radius *= factor;
  const EnergyLedger after = compute_ledger(s);
  s.energy.size_change += (after.kinetic() + after.elastic_contact) - (before.kinetic() + before.elastic_contact);
  s.energy.gravity_offset += phi_before - gravity_potential_term(s);
  if (factor < 1.0) {
    const TimeStepEstimate e = estimate_critical_time_step(s);
    if (s.dt > e.critical_s) {
      std::ostringstream os;
      os << "scale_particle_sizes: after shrinking by " << factor << " the time step " << s.dt
         << " s is above the stable limit " << e.critical_s << " s; lower it first (set_time_step)";
      throw SceneError(os.str());
    }
  }
}

}  // namespace voidspan::dem
