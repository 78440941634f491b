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
#include "dem_fem/diagnostics/energy.h"
#include "dem_fem/integrate/time_step.h"
#include "dem_fem/scene/simulation.h"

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

}  // namespace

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
