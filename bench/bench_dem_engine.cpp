// DEM engine benchmark on the LAMMPS peer scene (bench/lammps_packed.in): 10,000 settled
// spheres, Hooke + history + Coulomb + mass-proportional dashpots, six walls, gravity,
// dt 1e-5 s, skin 5 mm. Prints machine, size, run time, particle-steps/s, the per-stage
// table and the end state (kinetic energy, max z, contacts) to compare with LAMMPS's
// thermo output (LAMMPS's "ke" is translational only).
//   bench_dem_engine [scene.txt] [steps=5000] [threads=1] [ledger=0]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <thread>

#include "dem_fem/scene/simulation.h"

using namespace voidspan::dem;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "data/packings/scene_packed_10000.txt";
  const long steps = argc > 2 ? std::atol(argv[2]) : 5000;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  const bool ledger = argc > 4 && std::atoi(argv[4]) != 0;

  SceneDef def;
  MaterialDef& m = def.materials[0];
  m.density_kg_per_m3 = 2650;
  m.normal_stiffness_N_per_m = 1e6;
  m.tangential_stiffness_N_per_m = 5e5;
  m.friction_coefficient = 0.5;
  m.viscous.mode = ViscousDampingDef::Mode::rate;
  m.viscous.normal = 2770;
  m.viscous.tangential = 1385;
  ParticleSourceDef src;
  src.kind = ParticleSourceDef::Kind::file;
  src.path = path;
  def.sources.push_back(src);
  WallDef box;
  box.kind = WallDef::Kind::box;
  box.name = "box";
  box.box_min = {0, 0, 0};
  box.box_max = {0.714, 0.714, 1.512};
  def.walls.push_back(box);
  def.time_step.dt_s = 1e-5;
  def.neighbors.skin_m = 0.005;
  def.output.energy_ledger = ledger;
  def.threads = threads;

  Simulation sim = build_simulation(def);
  RunDef rd;
  rd.steps = steps;
  const std::clock_t c0 = std::clock();
  const RunSummary sum = run(sim, rd);
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const ParticleView p = particles(sim);
  double ke = 0, zmax = -1e300;
  const EnergyLedger e = energies(sim);
  ke = e.kinetic_translational;
  for (std::size_t i = 0; i < p.size(); ++i) zmax = std::max(zmax, p.z[i]);
  std::printf("machine: %u hardware threads; threads used %d\n", std::thread::hardware_concurrency(), threads);
  std::printf("size: %zu spheres, %ld steps, dt %.3g s (critical %.3g s), ledger %s\n", p.size(), steps,
              time_step_s(sim), time_step_estimate(sim).critical_s, ledger ? "on" : "off");
  std::printf("run time: %.3f s wall, %.3f s cpu (all threads)  ->  %.3f M particle-steps/s (wall), %.3f M per cpu-second\n",
              sum.wall_seconds, cpu, sum.particle_steps_per_s / 1e6,
              static_cast<double>(p.size()) * static_cast<double>(steps) / cpu / 1e6);
  std::printf("end state: ke_trans %.9g J, max z %.8f m, contacts %lld, Z %.3f\n", ke, zmax,
              static_cast<long long>(contact_count(sim)), coordination_number(sim));
  std::printf("%s", format_stage_table(sum.timings).c_str());
  return 0;
}
