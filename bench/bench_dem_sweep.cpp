// DEM core's run time against error and its stability limit (issue "Robustness", last
// point). On a scene (the bench bed, the cluster bed) it varies one numerical parameter
// and runs the same simulated time for each value, printing one table row per value:
//
//   factor: dt = f x sqrt(m_min / k_max) (the scene's "safety_factor" scale; the default
//           is 0.2). Rows: dt, dt / guard (the guard is the stability estimate a given
//           dt_s is checked against, time_step_estimate().critical_s), steps, wall and
//           CPU time, the energy ledger's relative residual over the run after its first step
//           (and the residual's change in that step, which books a restart's change of dt),
//           contacts at the end, and the
//           RMS and largest position difference against a reference run at
//           min(f) / ref_divisor (default 10), over the spheres matched by id. A run that
//           fails (NaN, a sphere leaving the domain) or whose ledger residual exceeds 1 is
//           reported as blown up, with its step.
//           Also: Verlet builds and active-sublist epochs during the run, pairs listed at the end.
//   skin:   neighbors.skin_m in m, at the scene's dt; the difference against the first value.
//   inner:  neighbors.inner_skin_fraction, at the scene's dt; against the first value.
//
//   bench_dem_sweep SCENE.json factor|skin|inner V1,V2,... [time_s=0.01] [threads=1] [ref_divisor=10]
//
// Runs without outputs; the scene's run block is ignored (the time is the argument).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "config_reader.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/def/errors.h"
#include "scene_config.h"

using namespace voidspan;

namespace {

struct Positions {
  std::unordered_map<std::int64_t, std::size_t> index;  // sphere id -> row
  std::vector<double> x, y, z;
};

struct RunResult {
  std::int64_t steps = 0;
  double wall_s = 0, cpu_s = 0, residual = 0, dt = 0;
  std::int64_t contacts = 0;
  std::int64_t builds = 0, epochs = 0;  // Verlet builds and active-sublist epochs in the run
  std::size_t listed = 0;               // pairs in the Verlet list at the end
  double kinetic = 0;
  double start_jump_J = 0;  // change of the ledger's residual over the first step [J]
  bool blown = false;
  std::string failure;
  Positions pos;
};

Positions positions(const dem::Simulation& sim) {
  const dem::ParticleView p = dem::particles(sim);
  Positions out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    out.index[p.id[i]] = i;
    out.x.push_back(p.x[i]);
    out.y.push_back(p.y[i]);
    out.z.push_back(p.z[i]);
  }
  return out;
}

/// RMS and largest distance between the spheres of `a` and `b` with the same id.
std::pair<double, double> difference(const Positions& a, const Positions& b) {
  double sum = 0, worst = 0;
  std::size_t n = 0;
  for (const auto& [id, i] : a.index) {
    const auto it = b.index.find(id);
    if (it == b.index.end()) continue;
    const std::size_t j = it->second;
    const double d2 = (a.x[i] - b.x[j]) * (a.x[i] - b.x[j]) + (a.y[i] - b.y[j]) * (a.y[i] - b.y[j]) +
                      (a.z[i] - b.z[j]) * (a.z[i] - b.z[j]);
    sum += d2, worst = std::max(worst, std::sqrt(d2)), ++n;
  }
  return {n ? std::sqrt(sum / static_cast<double>(n)) : 0.0, worst};
}

/// |residual| of the energy balance over this run only (a restart's ledger carries the
/// earlier run's residual), relative to the energy moved in it, as relative_residual().
double run_residual(const dem::EnergyLedger& a, const dem::EnergyLedger& b) {
  const auto d = [](double x0, double x1) { return std::fabs(x1 - x0); };
  const double in = d(a.work_gravity, b.work_gravity) + d(a.work_walls, b.work_walls) +
                    d(a.work_size_change, b.work_size_change) + d(a.work_sheet_loads, b.work_sheet_loads);
  const double out = d(a.kinetic(), b.kinetic()) + d(a.elastic_contact, b.elastic_contact) +
                     d(a.friction_dissipation, b.friction_dissipation) + d(a.viscous_dissipation, b.viscous_dissipation) +
                     d(a.local_damping_dissipation, b.local_damping_dissipation) +
                     d(a.contact_time_centring, b.contact_time_centring) +
                     d(a.sheet_stored_and_lost(), b.sheet_stored_and_lost()) + d(a.support_elastic, b.support_elastic) +
                     d(a.removed_energy, b.removed_energy);
  const double scale = std::max(in, out);
  return scale > 0 ? std::fabs(b.residual() - a.residual()) / scale : 0.0;
}

/// Builds the scene and runs it for `time_s` at dt (when given; allowed above the guard).
RunResult run_case(const dem::SceneDef& def, const std::string& source, std::optional<double> dt, double time_s) {
  dem::Simulation sim = cli::build_scene(def, source);
  if (dt) dem::set_time_step(sim, *dt, /*allow_unstable=*/true);
  RunResult r;
  r.dt = dem::time_step_s(sim);
  dem::RunDef rd;
  rd.steps = std::max<std::int64_t>(1, std::llround(time_s / r.dt));
  const dem::EnergyLedger e0 = dem::energies(sim);
  const std::clock_t c0 = std::clock();
  const std::int64_t s0 = dem::step_count(sim);
  const dem::NeighborState& nb = sim.state().neighbors;
  const std::int64_t b0 = nb.builds, ep0 = nb.epochs;
  // The ledger is read after the first step: that step books a restart's change of dt
  // (the leapfrog start, docs/dem-engine.md), which belongs to the earlier run.
  dem::EnergyLedger e1 = e0;
  try {
    dem::step(sim);
    e1 = dem::energies(sim);
    r.start_jump_J = e1.residual() - e0.residual();
    if (*rd.steps > 1) {
      rd.steps = *rd.steps - 1;
      r.wall_s = dem::run(sim, rd).wall_seconds;
    }
  } catch (const dem::SimulationFailure& e) {
    r.blown = true;
    r.failure = e.what();
  }
  r.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  r.steps = dem::step_count(sim) - s0;
  r.builds = nb.builds - b0;
  r.epochs = nb.epochs - ep0;
  r.listed = sim.state().pairs.size();
  const dem::EnergyLedger e = dem::energies(sim);
  r.residual = run_residual(e1, e);
  r.kinetic = e.kinetic();
  if (!std::isfinite(r.residual) || r.residual > 1.0) r.blown = true;
  r.contacts = dem::contact_count(sim);
  if (!r.blown) r.pos = positions(sim);
  return r;
}

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::stod(item));
  return v;
}

void print_row(const char* label, double value, const RunResult& r, double guard, const RunResult* ref) {
  std::printf("%-7s %9.4g  %10.4g  %7.3f  %7lld  %8.2f  %8.2f  ", label, value, r.dt, guard > 0 ? r.dt / guard : 0.0,
              static_cast<long long>(r.steps), r.wall_s, r.cpu_s);
  if (r.blown) {
    std::printf("blown up after %lld steps: %.120s\n", static_cast<long long>(r.steps),
                r.failure.empty() ? "energy ledger residual > 1" : r.failure.c_str());
    return;
  }
  std::printf("%10.3e  %10.3e  %8lld  %10.3e  %6lld  %6lld  %7zu", r.residual, r.start_jump_J,
              static_cast<long long>(r.contacts), r.kinetic, static_cast<long long>(r.builds),
              static_cast<long long>(r.epochs), r.listed);
  if (ref) {
    const auto [rms, worst] = difference(r.pos, ref->pos);
    std::printf("  %10.3e  %10.3e", rms, worst);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows appear as they are measured
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s SCENE.json factor|skin|inner V1,V2,... [time_s=0.01] [threads=1] [ref_divisor=10]\n",
                 argv[0]);
    return 2;
  }
  const std::string path = argv[1], mode = argv[2];
  const std::vector<double> values = parse_list(argv[3]);
  const double time_s = argc > 4 ? std::atof(argv[4]) : 0.01;
  const int threads = argc > 5 ? std::atoi(argv[5]) : 1;
  const double ref_divisor = argc > 6 ? std::atof(argv[6]) : 10.0;
  try {
    cli::SceneConfig cfg = cli::read_scene_config(cli::load_json_file(path), path);
    dem::SceneDef def = cfg.def;
    def.threads = threads;
    def.output = {};
    def.output.energy_ledger = true;
    def.stages.clear();

    std::printf("machine: %u hardware threads, %d used; load average at start: ", std::thread::hardware_concurrency(),
                threads);
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
      char buf[64] = {};
      if (std::fgets(buf, sizeof buf, f)) std::printf("%s", buf);
      std::fclose(f);
    }
    std::printf("scene: %s, %s sweep, %.4g s simulated per run\n", path.c_str(), mode.c_str(), time_s);

    // The scale of the factor (dt at f = 1) and the guard, from the scene's own build.
    dem::SceneDef unit = def;
    unit.time_step.dt_s.reset();
    unit.time_step.safety_factor = 1.0;
    const dem::Simulation probe = cli::build_scene(unit, path);
    const double scale = dem::time_step_s(probe);
    const dem::TimeStepEstimate guard = dem::time_step_estimate(probe);
    std::printf("sqrt(m_min/k_max) = %.4g s; guard (stability estimate of the starting network) = %.4g s = %.3f of it, "
                "set by %s %lld (%s); default dt (f = 0.2) = %.4g s\n",
                scale, guard.critical_s, guard.critical_s / scale, guard.limiting_is_cluster ? "cluster" : "sphere",
                static_cast<long long>(guard.limiting_id), guard.limiting_dof.c_str(), 0.2 * scale);
    std::printf("%-7s %9s  %10s  %7s  %7s  %8s  %8s  %10s  %10s  %8s  %10s  %6s  %6s  %7s  %10s  %10s\n", "",
                mode.c_str(), "dt_s", "dt/guard", "steps", "wall_s", "cpu_s", "ledger_res", "step1_res_J", "contacts",
                "E_kin_J", "builds", "epochs", "listed", "rms_dx_m", "max_dx_m");

    if (mode == "factor") {
      const double fmin = *std::min_element(values.begin(), values.end());
      const RunResult ref = run_case(def, path, fmin / ref_divisor * scale, time_s);
      print_row("ref", fmin / ref_divisor, ref, guard.critical_s, nullptr);
      for (const double f : values) print_row("", f, run_case(def, path, f * scale, time_s), guard.critical_s, &ref);
    } else if (mode == "skin" || mode == "inner") {
      std::optional<RunResult> first;
      for (const double v : values) {
        dem::SceneDef d = def;
        (mode == "skin" ? d.neighbors.skin_m : d.neighbors.inner_skin_fraction) = v;
        RunResult r = run_case(d, path, std::nullopt, time_s);
        print_row("", v, r, guard.critical_s, first ? &*first : nullptr);
        if (!first) first = std::move(r);
      }
    } else {
      std::fprintf(stderr, "unknown sweep '%s' (factor, skin or inner)\n", mode.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
