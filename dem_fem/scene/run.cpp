// run(): the step loop with its stop criteria and observer callbacks.
#include <chrono>
#include <cmath>

#include "dem_fem/diagnostics/energy.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/scene/simulation.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

/// The unbalanced-force ratio costs a pass over bodies and contacts: checked every
/// kRatioCheckEvery steps (cheap against the settling times it is used for).
constexpr std::int64_t kRatioCheckEvery = 10;

/// A non-finite force is found after the pair stage has already advanced the contact
/// springs in place. So run() keeps an in-memory snapshot every kSnapshotEvery steps
/// (one copy of the dynamic state: 4.3 MB and 0.4 ms for the 10k bench bed once the
/// buffer exists, i.e. < 0.1 % of the run) and, on such a
/// failure, restores it and replays up to the failing step: the state handed back is
/// exactly the last good one, springs included (the replay is bitwise deterministic).
constexpr std::int64_t kSnapshotEvery = 1000;

void rewind_to_step(Simulation& sim, const std::string& snapshot, std::int64_t failed_at) {
  restore_snapshot(sim, snapshot);
  sim.state().record_contact_forces = true;  // the last good state is written out with its forces
  while (sim.state().step < failed_at) step(sim);
}

/// Leaves the pair-force recording on (step() outside run() keeps every step's forces).
struct RecordContactForcesOnExit {
  SimulationState& s;
  ~RecordContactForcesOnExit() { s.record_contact_forces = true; }
};

void pass_warnings(Simulation& sim, Observer& obs) {
  SimulationState& s = sim.state();
  while (s.warnings_reported < s.warnings.size()) obs.on_warning(sim, s.warnings[s.warnings_reported++]);
}

/// Whether every limit of the rest criterion holds now. `sag_rate`: the lowest sheet
/// node's height change per second since the last check (NaN at the first).
bool at_rest(const Simulation& sim, const RestDef& r, double sag_rate) {
  const SimulationState& s = sim.state();
  if (r.unbalanced_force_ratio &&
      !(compute_unbalanced_force_ratio(s) < *r.unbalanced_force_ratio && contact_network_formed(sim)))
    return false;
  if (r.max_particle_speed_m_per_s && !(max_particle_speed(sim) < *r.max_particle_speed_m_per_s)) return false;
  if (r.max_sheet_speed_m_per_s && !(max_sheet_node_speed(sim) < *r.max_sheet_speed_m_per_s)) return false;
  if (r.max_sheet_sag_rate_m_per_s && !(sag_rate < *r.max_sheet_sag_rate_m_per_s)) return false;  // NaN: not held
  return true;
}

}  // namespace

RunSummary run(Simulation& sim, const RunDef& def, Observer& obs) {
  SimulationState& s = sim.state();
  const std::int64_t start = s.step;
  std::int64_t target = start;
  StopReason reason = StopReason::steps;
  if (def.steps) {
    target = start + *def.steps;
  } else if (def.time_s) {
    target = start + static_cast<std::int64_t>(std::ceil(*def.time_s / s.dt - 1e-9));
    reason = StopReason::time;
  } else if (def.unbalanced_force_ratio || def.rest) {
    target = start + def.guard_steps(s.dt);
    reason = StopReason::max_steps;
  }
  obs.on_start(sim);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t sphere_steps = 0;
  std::string snapshot;
  const bool ratio_stop = def.unbalanced_force_ratio && !def.steps && !def.time_s;
  const bool rest_stop = def.rest && !def.steps && !def.time_s && !def.unbalanced_force_ratio;
  const std::int64_t rest_every = rest_stop ? def.rest->check_every_steps : 1;
  const bool rest_ratio = rest_stop && def.rest->unbalanced_force_ratio;
  std::int64_t rest_held = 0;
  const bool rest_sag = rest_stop && def.rest->max_sheet_sag_rate_m_per_s;
  double last_sag_z = rest_sag ? lowest_sheet_node_z(sim) : std::nan(""), sag_rate = std::nan("");
  RecordContactForcesOnExit keep_recording{s};
  while (s.step < target) {
    if ((s.step - start) % kSnapshotEvery == 0) state_snapshot(sim, snapshot);
    const std::int64_t next = s.step + 1;
    s.record_contact_forces = next >= target || (ratio_stop && (next - start) % kRatioCheckEvery == 0) ||
                              (rest_ratio && (next - start) % rest_every == 0) || obs.needs_contact_forces(sim, next);
    try {
      step(sim);
    } catch (const NonFiniteFailure&) {
      pass_warnings(sim, obs);
      rewind_to_step(sim, snapshot, s.step);
      throw;
    } catch (...) {
      pass_warnings(sim, obs);
      throw;
    }
    sphere_steps += s.p.size();
    pass_warnings(sim, obs);
    obs.on_step(sim);
    if (ratio_stop && (s.step - start) % kRatioCheckEvery == 0 &&
        compute_unbalanced_force_ratio(s) < *def.unbalanced_force_ratio && contact_network_formed(sim)) {
      reason = StopReason::unbalanced_force;
      break;
    }
    if (rest_stop && (s.step - start) % rest_every == 0) {
      if (rest_sag) {
        const double z = lowest_sheet_node_z(sim);
        sag_rate = std::abs(z - last_sag_z) / (static_cast<double>(rest_every) * s.dt);
        last_sag_z = z;
      }
      rest_held = at_rest(sim, *def.rest, sag_rate) ? rest_held + 1 : 0;
      if (rest_held >= def.rest->hold_checks) {
        reason = StopReason::rest;
        break;
      }
    }
  }
  RunSummary sum;
  sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.steps_run = s.step - start;
  sum.final_step = s.step;
  sum.simulated_time_s = s.time;
  sum.particle_steps_per_s = sum.wall_seconds > 0 ? static_cast<double>(sphere_steps) / sum.wall_seconds : 0.0;
  sum.reason = reason;
  sum.sheet_sag_rate_m_per_s = sag_rate;
  sum.final_unbalanced_force_ratio = compute_unbalanced_force_ratio(s);
  sum.energies = compute_ledger(s);
  sum.timings = stage_timings(sim);
  sum.warnings = s.warnings;
  obs.on_finish(sim, sum);
  return sum;
}

RunSummary run(Simulation& sim, const RunDef& def) {
  Observer none;
  return run(sim, def, none);
}

}  // namespace voidspan::dem
