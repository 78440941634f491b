// Time of the Delaunay strain post-processing (docs/strain.md) for the paper's fills:
// 10,000 bodies (scaled clusters) and 60,000 (the faithful gradation). Points: a
// jittered lattice (packing-like, every body has ~12 neighbours) and a uniform cloud.
//   bench_delaunay [count ...]   (default 10000 60000)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <random>
#include <vector>

#include "dem_fem/strain/strain_report.h"
#include "dem_fem/strain/strain_vtu.h"

using namespace voidspan::dem;
using namespace voidspan::dem::strain;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::vector<Vec3d> jittered_lattice(int n, std::mt19937_64& rng) {
  const int side = static_cast<int>(std::ceil(std::cbrt(n)));
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<Vec3d> p;
  for (int i = 0; i < side && static_cast<int>(p.size()) < n; ++i)
    for (int j = 0; j < side && static_cast<int>(p.size()) < n; ++j)
      for (int k = 0; k < side && static_cast<int>(p.size()) < n; ++k)
        p.push_back({0.03 * (i + u(rng)), 0.03 * (j + u(rng)), 0.03 * (k + u(rng))});
  return p;
}

std::vector<Vec3d> uniform_cloud(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3d> p(static_cast<std::size_t>(n));
  for (auto& x : p) x = {10 * u(rng), 0.5 * u(rng), 0.5 * u(rng)};
  return p;
}

void bench(const char* kind, const std::vector<Vec3d>& ref) {
  std::vector<Vec3d> now = ref;
  for (auto& x : now) x[2] *= 1.01;
  auto t = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const DelaunayMesh mesh = tessellate(ref);
  const double t_tess = seconds_since(t);
  const double cpu_tess = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;  // less hit by a loaded machine
  t = std::chrono::steady_clock::now();
  const StrainField f = volumetric_strain(mesh, now);
  const double t_strain = seconds_since(t);
  t = std::chrono::steady_clock::now();
  const Expansion e = region_expansion(mesh, f, Region{});
  const double t_region = seconds_since(t);
  const auto path = std::filesystem::temp_directory_path() / "bench_delaunay_strain.vtu";
  t = std::chrono::steady_clock::now();
  write_strain_vtu(path.string(), mesh, f, now);
  const double t_vtu = seconds_since(t);
  const auto bytes = std::filesystem::file_size(path);
  std::filesystem::remove(path);
  std::printf("%-8s %7zu points %8zu tets (%5.2f per point, %5zu slivers, %5zu oversized)  tessellate %.3f s (cpu %.3f s)  "
              "strain %.4f s  region %.4f s  vtu %.2f s (%.0f MB)  C_e %.5f\n",
              kind, ref.size(), mesh.size(), static_cast<double>(mesh.size()) / static_cast<double>(ref.size()),
              mesh.count(kSliver), mesh.count(kOversized), t_tess, cpu_tess, t_strain, t_region, t_vtu, bytes / 1e6,
              e.expansion_coefficient);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> counts;
  for (int i = 1; i < argc; ++i) counts.push_back(std::atoi(argv[i]));
  if (counts.empty()) counts = {10000, 60000};
  for (int n : counts) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(n));
    bench("lattice", jittered_lattice(n, rng));
    bench("uniform", uniform_cloud(n, rng));
  }
  return 0;
}
