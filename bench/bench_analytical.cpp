// Benchmark of the analytical design module: one Briançon-Villard design, a 100 x 100
// sweep (cavity width x fill height), and the accuracy bought by the Gauss-Legendre
// point count of the unstretched length. Prints the machine, sizes, times and errors.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <thread>

#include "analytical/briancon_villard.h"
#include "analytical/design.h"

using namespace voidspan::analytical;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

DesignInput worked_case() {
  DesignInput in;  // design.h defaults are the worked case of analytical-methods.md §9
  in.fill.friction_angle_rad = 44.0 * std::numbers::pi / 180.0;
  in.interfaces.upper_friction_angle_rad = 30.0 * std::numbers::pi / 180.0;
  in.interfaces.lower_friction_angle_rad = 25.0 * std::numbers::pi / 180.0;
  return in;
}

// Best of `reps` batches of `n` calls: the per-call time least disturbed by the OS.
template <class F>
double time_per_call(F&& f, int n, int reps = 5) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) f();
    best = std::fmin(best, seconds_since(t0) / n);
  }
  return best;
}

BVInput bv_input(const DesignResult& r, const DesignInput& in, int points) {
  BVInput b;
  b.span_m = in.cavity.width_m;
  b.load_Pa = r.q_Pa;
  b.stiffness_N_per_m = in.sheet.stiffness_N_per_m;
  b.edge_friction = r.edge_friction_coefficient;
  b.left = {b.stiffness_N_per_m, r.tau_max_Pa, in.interfaces.mobilisation_displacement_m, in.anchorage.left_length_m};
  b.right = {b.stiffness_N_per_m, r.tau_max_Pa, in.interfaces.mobilisation_displacement_m, in.anchorage.right_length_m};
  b.quadrature_points = points;
  return b;
}

// Times are only comparable at a low load; print it beside them.
std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace

int main() {
  std::printf("machine: %u hardware threads (nproc), CPU %s, load average %s; single-threaded run\n",
              std::thread::hardware_concurrency(), cpu_model().c_str(), load_average().c_str());

  const DesignInput wc = worked_case();
  const DesignResult ref = run_design(wc);
  volatile double sink = 0.0;
  const double t_design = time_per_call([&] { sink = sink + run_design(wc).sag_m; }, 2000);
  const BVInput b64 = bv_input(ref, wc, 64);
  const double t_solve = time_per_call([&] { sink = sink + solve_briancon_villard(b64).sag_m; }, 2000);
  std::printf("\nworked case (f = %.9f m, %d Brent iterations)\n", ref.sag_m, ref.root_iterations);
  std::printf("  run_design (solve + profiles + checks + report strings): %8.2f us  -> %9.0f designs/s\n",
              t_design * 1e6, 1.0 / t_design);
  std::printf("  solve_briancon_villard only:                           %8.2f us  -> %9.0f solves/s\n",
              t_solve * 1e6, 1.0 / t_solve);

  // 100 x 100 sweep: L in [1, 6] m, H in [0.3, 3] m; every regime may appear.
  constexpr int kN = 100;
  int counts[3] = {0, 0, 0}, elastic = 0, plastic = 0, sliding = 0;
  const auto t0 = Clock::now();
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < kN; ++j) {
      DesignInput in = wc;
      in.cavity.width_m = 1.0 + 5.0 * i / (kN - 1);
      in.fill.height_m = 0.3 + 2.7 * j / (kN - 1);
      const DesignResult r = run_design(in);
      ++counts[static_cast<int>(r.status)];
      elastic += r.left.regime == Regime::elastic;
      plastic += r.left.regime == Regime::elasto_plastic;
      sliding += r.left.regime == Regime::sliding;
    }
  }
  const double t_grid = seconds_since(t0);
  std::printf("\n100 x 100 sweep (L 1-6 m x H 0.3-3 m, full run_design): %.3f s -> %.0f designs/s\n", t_grid,
              kN * kN / t_grid);
  std::printf("  status ok %d, ok_with_sliding %d, anchorage_failure %d; left side elastic %d, "
              "elasto-plastic %d, sliding %d\n", counts[0], counts[1], counts[2], elastic, plastic, sliding);

  // Gauss-Legendre points vs the error in sag; the reference uses 1024 points, converged
  // to rounding (its change from 512 points is printed as the reference's own error).
  std::printf("\nGauss-Legendre points for S0 vs sag error (reference: 1024 points)\n");
  struct Case { const char* name; DesignInput in; };
  DesignInput deep = wc;
  deep.cavity.width_m = 5.0;
  deep.fill.height_m = 3.0;
  deep.sheet.stiffness_N_per_m = 2e5;
  for (const Case& c : {Case{"worked case", wc}, Case{"L 5 m, H 3 m, J 200 kN/m", deep}}) {
    const DesignResult r = run_design(c.in);
    const double f_ref = solve_briancon_villard(bv_input(r, c.in, 1024)).sag_m;
    const double f_512 = solve_briancon_villard(bv_input(r, c.in, 512)).sag_m;
    std::printf("  %s: f_ref = %.15f m (f/L = %.3f), |f_512 - f_ref|/f_ref = %.1e\n", c.name, f_ref,
                f_ref / c.in.cavity.width_m, std::fabs(f_512 - f_ref) / f_ref);
    std::printf("    %6s %14s %12s\n", "points", "rel. error", "solve (us)");
    for (int n : {2, 4, 8, 16, 32, 64}) {
      const BVInput b = bv_input(r, c.in, n);
      const double f = solve_briancon_villard(b).sag_m;
      const double t = time_per_call([&] { sink = sink + solve_briancon_villard(b).sag_m; }, 500);
      std::printf("    %6d %14.2e %12.2f\n", n, std::fabs(f - f_ref) / f_ref, t * 1e6);
    }
  }
  return sink == 12345.0 ? 1 : 0;  // keeps the timed calls alive
}
