// Facade implementation: stepping, the run loop, and read-only views for output code.
#include "dem_fem/scene/simulation.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "dem_fem/checkpoint/checkpoint.h"
#include "dem_fem/model/cundall_strack.h"
#include "dem_fem/diagnostics/energy.h"
#include "dem_fem/integrate/time_step.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/coupling/sheet_system.h"
#include "dem_fem/core/sphere_pipeline.h"
#include "dem_fem/walls/wall_forces.h"

namespace voidspan::dem {

Simulation::Simulation() : state_(std::make_unique<SimulationState>()) {}
Simulation::Simulation(std::unique_ptr<SimulationState> state) : state_(std::move(state)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void step(Simulation& sim) {
  SimulationState& s = sim.state();
  // The first step kicks by dt/2 from the given velocities, the first one after a
  // change of dt by the mean of the two: the ledger follows (diagnostics/energy.h,
  // LedgerStart). Both are one step of a run; the capture is not in the hot path.
  std::optional<LedgerStart> start;
  const double kick = s.kick_dt();
  if (s.dt_previous != s.dt) start = capture_ledger_start(s);
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  for (Stage& st : s.stages.stages) {
    st.fn(s);
    const auto t1 = Clock::now();
    st.seconds += std::chrono::duration<double>(t1 - t0).count();
    ++st.calls;
    t0 = t1;
  }
  if (start) {
    if (s.dt_previous == 0.0) correct_ledger_start(s, *start);
    else bank_kick_change(s, *start, kick);
  }
  s.dt_previous = s.dt;
  ++s.step;
  s.time += s.dt;
}

ParticleView particles(const Simulation& sim) {
  const ParticleStore& p = sim.state().p;
  const StageStore& g = sim.state().staging;
  ParticleView v{p.x, p.y, p.z, p.vx, p.vy, p.vz, p.wx, p.wy, p.wz, p.fx, p.fy, p.fz, p.radius,
                 sim.state().cold.id, p.cluster, p.material, {}, {}, {}};
  if (g.has_reference) {
    v.x_ref = g.x_ref;
    v.y_ref = g.y_ref;
    v.z_ref = g.z_ref;
  }
  return v;
}

ClusterView clusters(const Simulation& sim) {
  const ClusterStore& c = sim.state().clusters;
  return ClusterView{c.x, c.y, c.z, c.vx, c.vy, c.vz, c.wx, c.wy, c.wz, c.qw, c.qx, c.qy, c.qz, c.mass, c.id};
}

const char* stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::steps: return "steps";
    case StopReason::time: return "time";
    case StopReason::unbalanced_force: return "unbalanced_force";
    case StopReason::max_steps: return "max_steps";
    case StopReason::rest: return "rest";
  }
  return "unknown";
}

const char* contact_kind_name(ContactKind k) {
  switch (k) {
    case ContactKind::particle_particle: return "particle_particle";
    case ContactKind::particle_wall: return "particle_wall";
    case ContactKind::particle_sheet: return "particle_sheet";
  }
  return "?";
}

SheetOutput sheets(const Simulation& sim) {
  SheetOutput o;
  const SimulationState& s = sim.state();
  if (!s.sheets) return o;
  const SheetSystem& S = *s.sheets;
  const SheetStore& st = S.store;
  for (const SheetInfo& info : st.sheets) {
    o.names.push_back(info.name);
    o.mass_scaling.push_back(info.mass_scaling);
    o.families = std::max(o.families, static_cast<std::size_t>(info.family_count));
  }
  const std::size_t n = st.node_count(), ne = st.element_count(), K = o.families;
  o.contact_force.assign(n, Vec3d{0, 0, 0});
  for (std::size_t i = 0; i < n; ++i) {
    o.position.push_back({st.x[i], st.y[i], st.z[i]});
    o.displacement.push_back({st.x[i] - st.x_ref[i], st.y[i] - st.y_ref[i], st.z[i] - st.z_ref[i]});
    o.velocity.push_back({st.vx[i], st.vy[i], st.vz[i]});
    o.node_sheet.push_back(st.node_sheet[i]);
  }
  const SheetContactResult& r = S.result;
  for (std::size_t k = 0; k < r.node.size(); ++k) o.contact_force[r.node[k]] = {r.nfx[k], r.nfy[k], r.nfz[k]};
  o.strain.assign(ne * K, std::nan(""));
  o.tension_N_per_m.assign(ne * K, std::nan(""));
  o.broken.assign(ne * K, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    o.triangles.push_back({st.n0[e], st.n1[e], st.n2[e]});
    o.element_sheet.push_back(st.element_sheet[e]);
    const SheetInfo& info = st.sheets[static_cast<std::size_t>(st.element_sheet[e])];
    for (std::size_t k = 0; k < static_cast<std::size_t>(info.family_count); ++k) {
      const std::size_t ef = element_family_index(info, e, k);
      o.strain[e * K + k] = st.stretch[ef] - 1.0;
      o.tension_N_per_m[e * K + k] = st.broken[ef] ? 0.0 : st.tension[ef];
      o.broken[e * K + k] = st.broken[ef];
    }
  }
  for (const SheetBreakEvent& b : st.breaks)
    o.breaks.push_back({b.sheet, b.element, b.family, b.step, b.time_s, b.stretch - 1.0, b.tension_N_per_m});
  o.sheet_dt_limit_s = S.limits.sheet_s;
  o.contact_dt_limit_s = S.limits.contact_s;
  o.contacts = S.slots.size();
  return o;
}

std::vector<ContactRecord> contacts(const Simulation& sim) {
  const SimulationState& s = sim.state();
  const ParticleStore& p = s.p;
  std::vector<ContactRecord> out;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    if (s.pairs.state[k] == 0) continue;
    const std::uint32_t i = s.pairs.i[k], j = s.pairs.j[k];
    const double d[3] = {p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]};
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    ContactRecord c;
    c.id_a = s.cold.id[i];
    c.id_b = s.cold.id[j];
    c.overlap_m = p.radius[i] + p.radius[j] - r;
    c.normal = {d[0] / r, d[1] / r, d[2] / r};
    const double a = p.radius[i] - 0.5 * c.overlap_m;
    c.point = {p.x[i] + a * c.normal[0], p.y[i] + a * c.normal[1], p.z[i] + a * c.normal[2]};
    c.force = {s.pairs.on_j(k).fx, s.pairs.on_j(k).fy, s.pairs.on_j(k).fz};
    c.sliding = s.pairs.state[k] == 2;
    out.push_back(c);
  }
  const WallContactStore& wc = s.wall_contacts;
  for (std::size_t k = 0; k < wc.size(); ++k) {
    if (wc.state[k] == 0) continue;
    const std::uint32_t i = wc.p[k], w = wc.w[k];
    const auto& n = s.walls.normal[w];
    const auto& pt = s.walls.point[w];
    ContactRecord c;
    c.id_a = s.cold.id[i];
    c.kind = ContactKind::particle_wall;
    c.body_b = static_cast<std::int32_t>(w);
    c.overlap_m = p.radius[i] - ((p.x[i] - pt[0]) * n[0] + (p.y[i] - pt[1]) * n[1] + (p.z[i] - pt[2]) * n[2]);
    c.normal = {-n[0], -n[1], -n[2]};  // from the sphere (a) towards the wall
    const double a = p.radius[i] - 0.5 * c.overlap_m;
    c.point = {p.x[i] - a * n[0], p.y[i] - a * n[1], p.z[i] - a * n[2]};
    c.force = {-wc.fx[k], -wc.fy[k], -wc.fz[k]};  // on the wall
    c.sliding = wc.state[k] == 2;
    out.push_back(c);
  }
  if (s.sheets) {
    const SheetSystem& S = *s.sheets;
    const SheetContactStore& sc = S.slots;
    for (std::size_t k = 0; k < sc.size(); ++k) {
      const std::uint32_t i = sc.sphere[k];
      ContactRecord c;
      c.kind = ContactKind::particle_sheet;
      c.id_a = s.cold.id[i];
      c.body_b = sheet_feature_element(S.topo, sc.feature[k]);
      c.overlap_m = sc.un[k];
      c.normal = {-sc.nx[k], -sc.ny[k], -sc.nz[k]};  // stored sheet -> particle
      c.point = {sc.qx[k], sc.qy[k], sc.qz[k]};
      c.force = {-sc.fx[k], -sc.fy[k], -sc.fz[k]};  // stored on the particle
      c.sliding = sc.sliding[k] != 0;
      out.push_back(c);
    }
  }
  return out;
}

std::vector<WallState> walls(const Simulation& sim) {
  const WallStore& w = sim.state().walls;
  std::vector<WallState> out;
  for (std::size_t k = 0; k < w.size(); ++k) {
    WallState ws;
    ws.name = w.name[k];
    ws.point = {w.point[k][0], w.point[k][1], w.point[k][2]};
    ws.normal = {w.normal[k][0], w.normal[k][1], w.normal[k][2]};
    ws.velocity = {w.velocity[k][0], w.velocity[k][1], w.velocity[k][2]};
    ws.force = {w.force[k][0], w.force[k][1], w.force[k][2]};
    ws.contact_count = w.contact_count[k];
    ws.control = w.mode[k] == WallStore::kFixed ? WallControlDef::Mode::fixed
                 : w.mode[k] == WallStore::kVelocity ? WallControlDef::Mode::velocity
                                                     : WallControlDef::Mode::stress;
    ws.area_m2 = w.current_area(k);
    ws.stress_Pa = ws.area_m2 > 0.0 ? -(ws.force[0] * ws.normal[0] + ws.force[1] * ws.normal[1] + ws.force[2] * ws.normal[2]) /
                                          ws.area_m2
                                    : 0.0;
    ws.target_stress_Pa = w.target_stress[k];
    out.push_back(ws);
  }
  // Servo gain sum k_n over touching contacts, on demand (not needed by the step).
  const SimulationState& s = sim.state();
  const WallContactStore& wc = s.wall_contacts;
  for (std::size_t k = 0; k < wc.size(); ++k)
    if (wc.state[k] != 0)
      out[wc.w[k]].stiffness_sum_N_per_m +=
          s.materials.get(static_cast<std::size_t>(w.material[wc.w[k]]), static_cast<std::size_t>(s.p.material[wc.p[k]])).kn;
  return out;
}

EnergyLedger energies(const Simulation& sim) { return compute_ledger(sim.state()); }
double unbalanced_force_ratio(const Simulation& sim) { return compute_unbalanced_force_ratio(sim.state()); }
double coordination_number(const Simulation& sim) { return compute_coordination_number(sim.state()); }
std::int64_t contact_count(const Simulation& sim) { return count_touching_pairs(sim.state()); }
std::int64_t step_count(const Simulation& sim) { return sim.state().step; }
double time_s(const Simulation& sim) { return sim.state().time; }
double time_step_s(const Simulation& sim) { return sim.state().dt; }

TimeStepEstimate time_step_estimate(const Simulation& sim) {
  TimeStepEstimate e = estimate_critical_time_step(sim.state());
  e.chosen_s = sim.state().dt;
  return e;
}

TimeStepLimits time_step_limits(const Simulation& sim) { return sim.state().dt_limits; }

void set_time_step(Simulation& sim, double dt, bool allow_unstable) {
  if (!(dt > 0)) throw SceneError("/time_step/dt_s: must be > 0");
  if (!allow_unstable) {
    const TimeStepEstimate e = estimate_critical_time_step(sim.state());
    if (dt > e.critical_s) {
      std::ostringstream os;
      os << "/time_step/dt_s = " << dt << " s is above the stable limit " << e.critical_s << " s set by "
         << (e.limiting_is_cluster ? "cluster" : "sphere") << " id " << e.limiting_id << " (material \""
         << e.limiting_material << "\", " << e.limiting_dof << ")";
      throw SceneError(os.str());
    }
  }
  // Phi (energy.cpp) depends on dt: bank the difference so the work of gravity stays
  // continuous and the telescoping holds with the new dt from here on.
  SimulationState& s = sim.state();
  // Costs nothing per step, so the gravity-work column stays right without the ledger too.
  const double before = gravity_potential_term(s);
  s.dt = dt;
  s.energy.gravity_offset += before - gravity_potential_term(s);
  s.dt_limits.limited_by = "set_time_step";
}


std::vector<StageTiming> stage_timings(const Simulation& sim) {
  std::vector<StageTiming> out;
  for (const Stage& st : sim.state().stages.stages) {
    if (st.rows) st.rows(sim.state(), st, out);
    else out.push_back({st.name, st.seconds, st.calls});
  }
  return out;
}

std::vector<std::string> stage_names(const Simulation& sim) {
  std::vector<std::string> out;
  for (const StageTiming& t : stage_timings(sim)) out.push_back(t.name);
  return out;
}

std::string format_stage_table(const std::vector<StageTiming>& t) {
  double total = 0.0;
  for (const auto& s : t) total += s.seconds;
  std::ostringstream os;
  os << std::left << std::setw(20) << "stage" << std::right << std::setw(12) << "seconds" << std::setw(8) << "%"
     << std::setw(12) << "us/call" << '\n';
  for (const auto& s : t)
    os << std::left << std::setw(20) << s.name << std::right << std::fixed << std::setprecision(4) << std::setw(12)
       << s.seconds << std::setprecision(1) << std::setw(8) << (total > 0 ? 100.0 * s.seconds / total : 0.0)
       << std::setprecision(2) << std::setw(12) << (s.calls ? 1e6 * s.seconds / static_cast<double>(s.calls) : 0.0)
       << '\n';
  os << std::left << std::setw(20) << "total" << std::right << std::setprecision(4) << std::setw(12) << total << '\n';
  return os.str();
}

}  // namespace voidspan::dem

namespace voidspan::dem {

void write_checkpoint(const Simulation& sim, const std::string& path) { write_checkpoint_file(sim.state(), path); }
void read_checkpoint(Simulation& sim, const std::string& path) { read_checkpoint_file(sim.state(), path); }
void state_snapshot(const Simulation& sim, std::string& payload) { snapshot_state(sim.state(), payload); }
void restore_snapshot(Simulation& sim, const std::string& snapshot) { restore_state(sim.state(), snapshot); }

}  // namespace voidspan::dem
