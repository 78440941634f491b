// Sheet element convergence: element size against the error and run time of the
// plane-strain strip over a gap (fem-dem §4.2, closed form) and the clamped Hencky disc
// (§4.3, Föppl-Hencky shooting). Each case relaxes by Cundall-damped explicit steps
// (alpha 0.7, dt = 0.9 dt_crit / sqrt(1 + alpha)) to an unbalanced-force ratio of 1e-9
// (strip) / 1e-7 (disc). Run time is CPU time of the relaxation (the machine may be shared).
// The cases are the validation tests' (tests/validation/sheet/*_case.h).
//   bench_sheet_convergence [max_strip_cells=160] [max_disc_rings=32]
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#include "tests/validation/sheet/hencky_case.h"
#include "tests/validation/sheet/strip_case.h"

using namespace voidspan::dem;
using namespace voidspan::dem::test;

namespace {

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

double cpu_seconds(std::clock_t c0) { return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  const int max_cells = argc > 1 ? std::atoi(argv[1]) : 160;
  const int max_rings = argc > 2 ? std::atoi(argv[2]) : 32;
  std::printf("machine: %s, %u hardware threads; sheet kernels on 1 thread\n", cpu_model().c_str(),
              std::thread::hardware_concurrency());

  const StripSolution strip = strip_closed_form(kStripSpan, kStripPressure, kStripStiffness);
  std::printf("\nstrip b = %.1f m, p = %.0f kPa, J = %.0f kN/m: sag %.5f m, T %.2f N/m, eps %.5f\n", kStripSpan,
              kStripPressure / 1e3, kStripStiffness / 1e3, strip.sag_m, strip.tension_N_per_m, strip.strain);
  std::printf("| elements across | h [m] | triangles | steps | CPU [s] | sag error | T error | strain error |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int cells = 10; cells <= max_cells; cells *= 2) {
    const std::clock_t c0 = std::clock();
    const StripRun r = run_strip(cells, 1e-9);
    const double t = cpu_seconds(c0);
    std::printf("| %d | %.4f | %d | %lld%s | %.3f | %+.2e | %+.2e | %+.2e |\n", cells, kStripSpan / cells, 2 * cells,
                static_cast<long long>(r.relax.steps), r.relax.converged ? "" : " (not converged)", t,
                r.sag_m / strip.sag_m - 1, r.tension_N_per_m / strip.tension_N_per_m - 1, r.strain / strip.strain - 1);
  }

  const double young = kHenckyFamilies * (kHenckyStiffness / 3.0) / 3.0;
  const HenckySolution disc = hencky_solution(kHenckyRadius, kHenckyLoad, young, 1.0 / 3.0);
  std::printf("\nHencky a = %.2f m, q = %.0f Pa, Y = %.1f N/m, nu = 1/3: w0 %.5f m, N_r(0) %.2f N/m, N_r(a) %.2f N/m\n",
              kHenckyRadius, kHenckyLoad, young, disc.w0_m, disc.nr_centre_N_per_m, disc.nr_edge_N_per_m);
  std::printf("| rings | h [m] | triangles | steps | CPU [s] | w0 error | N_r(0) error | N_r(a) error |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int rings : {4, 8, 12, 16, 24, 32}) {
    if (rings > max_rings) break;
    const std::clock_t c0 = std::clock();
    const HenckyRun r = run_hencky(rings, 1e-7);
    const double t = cpu_seconds(c0);
    std::printf("| %d | %.4f | %zu | %lld%s | %.3f | %+.2e | %+.2e | %+.2e |\n", rings, kHenckyRadius / rings,
                r.elements, static_cast<long long>(r.relax.steps), r.relax.converged ? "" : " (not converged)", t,
                r.fe.w0_m / disc.w0_m - 1, r.fe.nr_centre_N_per_m / disc.nr_centre_N_per_m - 1,
                r.fe.nr_edge_N_per_m / disc.nr_edge_N_per_m - 1);
  }
  return 0;
}
