// How the scatter blocks split between 1, 2, 4, 8 and 16 threads on the bench beds
// (docs/dem-engine.md, "More than two threads"): counts from the state after a few
// hundred steps, so any machine computes them for any thread count (no timing).
//
//   bench_thread_split [steps=300] [examples=data/examples] [beds=packed,clusters,large] [--threads-detail]
//
// Beds: packed = bench_packed_10000.json; clusters = bench_clusters_10000.json, which
// restarts from the checkpoint that bench_clusters_settle.json writes (run that first:
// `voidspan simulate data/examples/bench_clusters_settle.json`); large = the packed
// bed's packing tiled 3 x 3 (90,000 spheres in a 2.142 x 2.142 m box, the same law),
// so that 16 threads have 11 blocks each. Each bed is also re-ordered into k parts
// (kpart_order.h) for k = nt, to see what a k-part order would change.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dem_fem/scene/simulation.h"
#include "kpart_order.h"
#include "scene_config.h"
#include "thread_split_stats.h"

using namespace voidspan;

namespace {

dem::SceneDef read_scene(const std::string& path) { return cli::read_scene_config(cli::load_json_file(path), path).def; }

/// The packed bed's packing ("# N lx ly lz" then "x y z r" lines) tiled nx x ny in x and y.
dem::SceneDef tiled_bed(const std::string& examples, int nx, int ny) {
  dem::SceneDef d = read_scene(examples + "/bench_packed_10000.json");
  std::ifstream in(d.sources.at(0).path);
  std::string header;
  std::getline(in, header);
  std::istringstream hs(header.substr(1));
  std::size_t count = 0;
  double lx = 0, ly = 0, lz = 0;
  hs >> count >> lx >> ly >> lz;
  dem::ParticleSourceDef list = d.sources[0];
  list.kind = dem::ParticleSourceDef::Kind::list;
  double x, y, z, r;
  while (in >> x >> y >> z >> r)
    for (int a = 0; a < nx; ++a)
      for (int b = 0; b < ny; ++b) {
        dem::ParticleSourceDef::Item item;
        item.position = {x + a * lx, y + b * ly, z};
        item.diameter_m = 2.0 * r;
        list.items.push_back(item);
      }
  d.sources = {list};
  d.walls.at(0).box_max = {nx * lx, ny * ly, lz};
  return d;
}

void report(const std::string& bed, dem::Simulation& sim, bool detail) {
  const std::vector<int> counts{1, 2, 4, 8, 16};
  dem::SimulationState& s = sim.state();
  std::printf("\n%s: %zu spheres, %zu blocks, %zu listed pairs, %zu tested, two-part cut at %u\n\n", bed.c_str(),
              s.p.size(), s.pairs.block_min_i.size(), s.pairs.size(), s.pairs.active.size(), s.neighbors.part_cut);
  bench::print_summary_header();
  for (int nt : counts) bench::print_summary_row(bed, "engine", nt, bench::thread_split(s, nt, bench::engine_split(s)));
  if (detail)
    for (int nt : counts) {
      std::printf("\n%s, engine split, %d threads:\n\n", bed.c_str(), nt);
      bench::print_thread_rows(bench::thread_split(s, nt, bench::engine_split(s)));
    }
  if (s.clusters.size() > 0) return;  // the k-part experiment handles free spheres only
  const std::string snapshot = [&] {
    std::string p;
    dem::state_snapshot(sim, p);
    return p;
  }();
  std::printf("\n");
  bench::print_summary_header();
  for (int k : {4, 8, 16}) {
    dem::restore_snapshot(sim, snapshot);
    const std::vector<std::size_t> first = bench::apply_kpart_order(s, k);
    for (int nt : counts)
      if (nt <= k) bench::print_summary_row(bed, std::to_string(k) + "-part", nt, bench::thread_split(s, nt, bench::part_split(first)));
    if (detail) {
      std::printf("\n%s, %d-part order, %d threads:\n\n", bed.c_str(), k, k);
      bench::print_thread_rows(bench::thread_split(s, k, bench::part_split(first)));
      std::printf("\n");
    }
  }
  dem::restore_snapshot(sim, snapshot);
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 300;
  const std::string examples = argc > 2 ? argv[2] : "data/examples";
  const std::string beds = argc > 3 ? argv[3] : "packed,clusters,large";
  const bool detail = argc > 4 && std::strcmp(argv[4], "--threads-detail") == 0;
  try {
    const auto settle = [&](dem::SceneDef d, const char* bed) {
      d.threads = 2;  // the statistics do not depend on it
      dem::Simulation sim = dem::build_simulation(d);
      dem::RunDef rd;
      rd.steps = steps;
      dem::run(sim, rd);
      report(bed, sim, detail);
    };
    if (beds.find("packed") != std::string::npos) settle(read_scene(examples + "/bench_packed_10000.json"), "packed 10k");
    if (beds.find("clusters") != std::string::npos) settle(read_scene(examples + "/bench_clusters_10000.json"), "clusters 10k");
    if (beds.find("large") != std::string::npos) settle(tiled_bed(examples, 3, 3), "tiled 90k");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_thread_split: %s\n", e.what());
    return 2;
  }
  return 0;
}
