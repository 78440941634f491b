// run_stages(): the staged run of a scene (scene key "stages"): the stage loop, its
// actions and its checkpointed state (docs/config-scene.md "Stages").
#include <chrono>
#include <sstream>

#include "dem_fem/core/archive.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/diagnostics/energy.h"
#include "dem_fem/scene/simulation.h"
#include "dem_fem/scene/stage_assembly.h"

namespace voidspan::dem {

namespace {

void describe_stages(Archive& a, SimulationState& s) {
  StageStore& g = s.staging;
  a.value(g.next_stage);
  a.value(g.has_reference);
  a.vec(g.x_ref);
  a.vec(g.y_ref);
  a.vec(g.z_ref);
  a.value(g.removed_energy);
  if (a.reading() && g.has_reference && g.x_ref.size() != s.p.size())
    throw SceneError(a.what() + ": the stage reference positions do not match the particles (corrupt file)");
}

std::size_t stage_index(const SceneDef& def, const std::string& name) {
  for (std::size_t k = 0; k < def.stages.size(); ++k)
    if (def.stages[k].name == name) return k;
  std::string known;
  for (const StageDef& st : def.stages) known += (known.empty() ? "\"" : ", \"") + st.name + "\"";
  throw SceneError("/start_stage: unknown stage \"" + name + "\" (the stages are " + known + ")");
}

void warn(Simulation& sim, Observer& obs, const std::string& message) {
  SimulationState& s = sim.state();
  s.warnings.push_back(message);
  while (s.warnings_reported < s.warnings.size()) obs.on_warning(sim, s.warnings[s.warnings_reported++]);
}

std::string newtons(double f) {
  std::ostringstream os;
  os.precision(3);
  os << f << " N";
  return os.str();
}

/// Whether the run ended by its own criterion (steps and time always do).
bool met(const RunDef& r, StopReason reason) {
  if (r.steps || r.time_s) return true;
  return reason != StopReason::max_steps;
}

std::string failure_message(const StageDef& st, const StageSummary& sum) {
  std::ostringstream os;
  os << "stage \"" << st.name << "\": its criterion was not met within ";
  if (st.run.max_time_s)
    os << "max_time_s = " << *st.run.max_time_s << " s (" << sum.steps << " steps)";
  else
    os << "max_steps = " << st.run.max_steps << " steps";
  os << "; reached: unbalanced force ratio " << sum.final_unbalanced_force_ratio;
  const RestDef* r = st.run.rest ? &*st.run.rest : nullptr;
  if (st.run.unbalanced_force_ratio) os << " (limit " << *st.run.unbalanced_force_ratio << ")";
  if (r && r->unbalanced_force_ratio) os << " (limit " << *r->unbalanced_force_ratio << ")";
  os << ", max particle speed " << sum.max_particle_speed_m_per_s << " m/s";
  if (r && r->max_particle_speed_m_per_s) os << " (limit " << *r->max_particle_speed_m_per_s << ")";
  os << ", max sheet speed " << sum.max_sheet_speed_m_per_s << " m/s";
  if (r && r->max_sheet_speed_m_per_s) os << " (limit " << *r->max_sheet_speed_m_per_s << ")";
  if (r && r->max_sheet_sag_rate_m_per_s)
    os << ", sheet sag rate " << sum.sheet_sag_rate_m_per_s << " m/s (limit " << *r->max_sheet_sag_rate_m_per_s << ")";
  os << "; raise /stages/" << sum.index << "/run/" << (st.run.max_time_s ? "max_time_s" : "max_steps")
     << " or relax the limits";
  return os.str();
}

}  // namespace

void register_stage_state(SimulationState& s) {
  if (s.def.stages.empty()) return;
  s.sections.push_back({"stages", &describe_stages});
  register_reference_remap(s);
}

std::vector<StageSummary> run_stages(Simulation& sim, const SceneDef& def, Observer& obs, const std::string& start_stage) {
  SimulationState& s = sim.state();
  std::size_t first = 0;
  if (!start_stage.empty()) first = stage_index(def, start_stage);
  else if (def.start_stage) first = stage_index(def, *def.start_stage);
  else if (def.restart_from) first = static_cast<std::size_t>(s.staging.next_stage);
  // Parameters set by the stages before the first one run here: as if they had run.
  std::optional<double> alpha, sheet_alpha;
  for (std::size_t k = 0; k < first && k < def.stages.size(); ++k) {
    for (const StageActionDef& a : def.stages[k].actions)
      if (a.kind == StageActionDef::Kind::set_friction) set_friction(sim, *a.material, a.friction_coefficient);
    if (def.stages[k].local_alpha) alpha = def.stages[k].local_alpha;
    if (def.stages[k].sheet_local_alpha) sheet_alpha = def.stages[k].sheet_local_alpha;
  }
  if (alpha) set_local_damping(sim, *alpha);
  if (sheet_alpha) set_sheet_damping(sim, sheet_alpha);
  std::vector<StageSummary> out;
  for (std::size_t k = first; k < def.stages.size(); ++k) {
    const StageDef& st = def.stages[k];
    const auto t0 = std::chrono::steady_clock::now();
    obs.on_stage_start(sim, st);
    StageSummary sum;
    sum.name = st.name;
    sum.index = k;
    s.staging.next_stage = static_cast<std::int64_t>(k);
    for (std::size_t a = 0; a < st.actions.size(); ++a) {
      const StageActionDef& act = st.actions[a];
      const std::string where = "stage \"" + st.name + "\": /stages/" + std::to_string(k) + "/actions/" + std::to_string(a);
      if (act.kind == StageActionDef::Kind::set_friction) {
        set_friction(sim, *act.material, act.friction_coefficient);
      } else if (act.kind == StageActionDef::Kind::lower_support) {
        if (lower_supports(sim, act.region, act.material, act.speed_m_per_s, act.depth_m) == 0)
          warn(sim, obs, where + " (lower_support) lowered nothing: no supported sphere's centre lies in its region");
      } else {
        const LoweredSupportContact before = lowered_support_contact(sim);
        const std::int64_t n = remove_particles(sim, act.region, act.material);
        sum.removed_particles += n;
        if (n == 0) warn(sim, obs, where + " (remove_particles) removed no particle: no sphere centre lies in its region");
        // Lowered supports removed while the sheet or the fill still rests on them: for
        // that load the removal is as sudden as without the lowering.
        const LoweredSupportContact after = lowered_support_contact(sim);
        const double pressed = before.sheet_force_N - after.sheet_force_N;
        const std::int64_t touching = before.particle_contacts - after.particle_contacts;
        if (before.spheres > after.spheres && (pressed > 0 || touching > 0))
          warn(sim, obs, where + " (remove_particles) removed lowered supports that the sheet still pressed with " +
                             newtons(pressed) + " and " + std::to_string(touching) +
                             " particles touched: what rests on them falls at once; lower them deeper than the sag");
      }
    }
    if (st.local_alpha) set_local_damping(sim, *st.local_alpha);
    if (st.sheet_local_alpha) set_sheet_damping(sim, st.sheet_local_alpha);
    if (st.reference_positions) set_reference_positions(sim);
    const double time0 = time_s(sim);
    sum.run = run(sim, st.run, obs);
    sum.steps = sum.run.steps_run;
    sum.simulated_time_s = time_s(sim) - time0;
    sum.reason = sum.run.reason;
    sum.criterion_met = met(st.run, sum.reason);
    sum.final_unbalanced_force_ratio = sum.run.final_unbalanced_force_ratio;
    sum.max_particle_speed_m_per_s = max_particle_speed(sim);
    sum.max_sheet_speed_m_per_s = max_sheet_node_speed(sim);
    sum.sheet_sag_rate_m_per_s = sum.run.sheet_sag_rate_m_per_s;
    sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sum.criterion_met) s.staging.next_stage = static_cast<std::int64_t>(k + 1);
    out.push_back(sum);
    obs.on_stage_end(sim, out.back());
    if (!sum.criterion_met) throw StageFailure(failure_message(st, sum), out);
  }
  return out;
}

}  // namespace voidspan::dem
