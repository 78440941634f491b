// DEM core's run time against error and its stability limit (issue "Robustness", last
// point). On a scene (the bench bed, the cluster bed) it varies one numerical parameter
// and runs the same simulated time for each value, printing one table row per value:
//
//   factor: dt = f x sqrt(m_min / k_max) (the scene's "safety_factor" scale; the default
//           is 0.2). Rows: dt, dt / guard (the guard is the stability estimate a given
//           dt_s is checked against, time_step_estimate().critical_s), steps, wall and
//           CPU time, the energy ledger's relative residual, contacts at the end, and the
//           RMS and largest position difference against a reference run at
//           min(f) / ref_divisor (default 10), over the spheres matched by id. A run that
//           fails (NaN, a sphere leaving the domain) or whose ledger residual exceeds 1 is
//           reported as blown up, with its step.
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
  double kinetic = 0;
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

/// Builds the scene and runs it for `time_s` at dt (when given; allowed above the guard).
RunResult run_case(const dem::SceneDef& def, const std::string& source, std::optional<double> dt, double time_s) {
  dem::Simulation sim = cli::build_scene(def, source);
  if (dt) dem::set_time_step(sim, *dt, /*allow_unstable=*/true);
  RunResult r;
  r.dt = dem::time_step_s(sim);
  dem::RunDef rd;
  rd.steps = std::max<std::int64_t>(1, std::llround(time_s / r.dt));
  const std::clock_t c0 = std::clock();
  const std::int64_t s0 = dem::step_count(sim);
  try {
    r.wall_s = dem::run(sim, rd).wall_seconds;
  } catch (const dem::SimulationFailure& e) {
    r.blown = true;
    r.failure = e.what();
  }
  r.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  r.steps = dem::step_count(sim) - s0;
  const dem::EnergyLedger e = dem::energies(sim);
  r.residual = e.relative_residual();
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
  std::printf("%10.3e  %8lld  %10.3e", r.residual, static_cast<long long>(r.contacts), r.kinetic);
  if (ref) {
    const auto [rms, worst] = difference(r.pos, ref->pos);
    std::printf("  %10.3e  %10.3e", rms, worst);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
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
    std::printf("%-7s %9s  %10s  %7s  %7s  %8s  %8s  %10s  %8s  %10s  %10s  %10s\n", "", mode.c_str(), "dt_s", "dt/guard",
                "steps", "wall_s", "cpu_s", "ledger_res", "contacts", "E_kin_J", "rms_dx_m", "max_dx_m");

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
