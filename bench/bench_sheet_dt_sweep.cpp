// Stability of the coupled sheet-particle step (issue 12 §5): the bundled gap example
// (data/examples/sheet_over_gap_scene.json: 300 spheres dropped on a sheet over a gap)
// run for a fixed simulated time at dt = factor x the guard's estimate, from well below
// to past it, reporting the energy ledger's residual (the drift), the contact counts,
// the sag, the wall time and where it blows up. The guard's estimate is the limit the
// build uses before its safety factor: min(particles' sqrt(m / k_max), the sheet's
// damped membrane limit, the particle-sheet contact limit) (physics.md decision 6).
// Three cases:
//   sheet      the physical sheet: its membrane limit sets the guard;
//   particles  the sheet's mass x 1000 (its limit x 31.6): the particles set the guard;
//   undamped   as "sheet" with local_alpha = 0 (the slack-fibre question, docs/sheet.md).
// dt above the guard is set with set_time_step(..., allow_unstable = true): a scene may
// not ask for it. Wall times are of a shared 2-core machine, 1 thread.
//   bench_sheet_dt_sweep [time_s=0.3] [case=all|sheet|particles|undamped]
//                        [scene=data/examples/sheet_over_gap_scene.json] [factors=0.05,0.1,...]
// (run from the repository root).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "cli/scene_config.h"
#include "dem_fem/coupling/sheet_system.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/scene/simulation.h"
#include "dem_fem/sheet/sheet_energy.h"

using namespace voidspan;
using Json = cli::Json;

namespace {

std::string g_scene = "data/examples/sheet_over_gap_scene.json";

Json gap_scene(double time_s) {
  std::ifstream in(g_scene);
  if (!in) {
    std::fprintf(stderr, "cannot read %s (run from the repository root or give the scene)\n", g_scene.c_str());
    std::exit(2);
  }
  Json j = Json::parse(in);
  j["run"] = {{"time_s", time_s}};
  j["output"] = Json::object();
  return j;
}

dem::Simulation build(const Json& j) {
  const cli::SceneConfig c = cli::read_scene_config(j, "/tmp/bench_sheet_dt_sweep.json");
  return cli::build_scene(c.def, "bench_sheet_dt_sweep.json");
}

struct Guard {
  double particles_s, sheet_s, contact_s;
  double min() const { return std::min({particles_s, sheet_s, contact_s}); }
  const char* who() const {
    return min() == sheet_s ? "sheet" : (min() == contact_s ? "contact" : "particles");
  }
};

Guard guard_of(const dem::Simulation& sim, double safety) {
  const dem::SheetOutput o = dem::sheets(sim);
  // The build's step is safety x min(particles, sheet, contact); the particles' part is
  // safety x sqrt(m / k_max), recovered from the step when the sheet does not set it.
  const double dt = dem::time_step_s(sim) / safety;
  const double particles = dt < std::min(o.sheet_dt_limit_s, o.contact_dt_limit_s) * (1 - 1e-12) ? dt : INFINITY;
  return {particles, o.sheet_dt_limit_s, o.contact_dt_limit_s};
}

std::vector<double> g_factors = {0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.25, 1.5, 2.0, 3.0};

void sweep(const char* name, Json j, double time_s) {
  const double safety = 0.2;  // the example's
  dem::Simulation probe = build(j);
  Guard g = guard_of(probe, safety);
  if (!std::isfinite(g.particles_s)) {
    // The sheet sets the step: read the particles' own estimate from a copy without sheet inertia limits.
    Json k = j;
    k["sheets"][0]["mass_scaling"] = 1e6;
    g.particles_s = dem::time_step_s(build(k)) / safety;
  }
  std::printf("\n### case %s: guard %.3e s set by the %s (particles %.3e s, sheet %.3e s, contact %.3e s)\n\n", name,
              g.min(), g.who(), g.particles_s, g.sheet_s, g.contact_s);
  std::printf("| dt / guard | dt [s] | steps | max residual | final residual | sheet contacts | particle contacts | "
              "lowest node [mm] | sheet's own residual | wall [s] | state |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (double f : g_factors) {
    dem::Simulation sim = build(j);
    const double dt = f * g.min();
    dem::set_time_step(sim, dt, true);
    const std::int64_t steps = std::llround(time_s / dt);
    const int chunks = 20;
    double worst = 0.0, last = 0.0;
    std::string state = "ok";
    const auto t0 = std::chrono::steady_clock::now();
    std::int64_t done = 0;
    try {
      for (int c = 1; c <= chunks; ++c) {
        const std::int64_t target = steps * c / chunks;
        Json r = j;
        r["run"] = {{"steps", std::max<std::int64_t>(1, target - done)}};
        const dem::RunSummary s = dem::run(sim, cli::read_scene_config(r, "/tmp/bench.json").def.run);
        done = target;
        last = s.energies.relative_residual();
        worst = std::max(worst, std::isfinite(last) ? last : INFINITY);
        if (!std::isfinite(last) || last > 1.0) {
          state = "blew up (ledger)";
          break;
        }
      }
    } catch (const dem::SimulationFailure& e) {
      std::string m = e.what();
      state = "stopped at step " + std::to_string(dem::step_count(sim)) + ": " + m.substr(0, m.find(" (")).substr(0, 60);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const dem::SheetOutput o = dem::sheets(sim);
    double lowest = 0.0;
    for (const auto& d : o.displacement) lowest = std::min(lowest, d[2]);
    // The sheet part's own balance (it starts at rest, unstressed), contact reactions
    // counted as external work, relative to that work: which half of the system drifts.
    dem::SheetSystem& S = *sim.state().sheets;
    const dem::SheetEnergy se = dem::sheet_energy(S.store, S.gather);
    const double sheet_rel = se.balance_residual(dem::SheetEnergy{}) /
                             std::max(std::fabs(se.ledger.work_external_J) + std::fabs(se.ledger.work_supports_J), 1e-300);
    char worst_s[32], last_s[32];
    std::snprintf(worst_s, sizeof worst_s, "%.2e", worst);
    std::snprintf(last_s, sizeof last_s, "%.2e", last);
    const bool ran = done > 0;
    std::printf("| %.2f | %.3e | %lld | %s | %s | %zu | %lld | %.2f | %+.1e | %.1f | %s |\n", f, dt,
                static_cast<long long>(dem::step_count(sim)), ran ? worst_s : "-", ran ? last_s : "-", o.contacts,
                static_cast<long long>(dem::contact_count(sim)), lowest * 1e3, sheet_rel, wall, state.c_str());
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const double time_s = argc > 1 ? std::atof(argv[1]) : 0.3;
  const std::string which = argc > 2 ? argv[2] : "all";
  if (argc > 3) g_scene = argv[3];
  if (argc > 4) {  // a comma-separated list of factors
    g_factors.clear();
    for (const char* p = argv[4]; *p;) {
      char* end = nullptr;
      g_factors.push_back(std::strtod(p, &end));
      p = *end == ',' ? end + 1 : end;
    }
  }
  std::printf("gap example, %.2f s simulated per run, 1 thread (wall times on a shared machine)\n", time_s);
  if (which == "all" || which == "sheet") sweep("sheet", gap_scene(time_s), time_s);
  if (which == "all" || which == "particles") {
    Json j = gap_scene(time_s);
    j["sheets"][0]["mass_scaling"] = 1000;
    sweep("particles", j, time_s);
  }
  if (which == "undamped_particles") {  // diagnosis: the heavy sheet, no damping
    Json j = gap_scene(time_s);
    j["sheets"][0]["mass_scaling"] = 1000;
    j["damping"]["local_alpha"] = 0.0;
    sweep("undamped_particles", j, time_s);
  }
  if (which == "all" || which == "undamped") {
    Json j = gap_scene(time_s);
    j["damping"]["local_alpha"] = 0.0;
    sweep("undamped", j, time_s);
  }
  return 0;
}
