#include "dem_fem/scene/memory_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem_fem/sheet/sheet_scene_def.h"

namespace voidspan::dem {

namespace {

// A settled bed: random close packing, the densest a run from a loose cloud reaches.
constexpr double kSettledSolidFraction = 0.64;
// Contacts per sphere in such a bed (isostatic frictional spheres: 4 to 6).
constexpr double kContactsPerSphere = 6.0;
// Lines of a particle file read for its mean radius (its count is in the header).
constexpr int kFileSampleLines = 1000;

struct Count {
  double spheres = 0;
  double bodies = 0;
  double mean_diameter_m = 0;  ///< 0 = unknown
};

/// Spheres and mean diameter of a particle file: the header's N and the first lines.
Count file_count(const ParticleSourceDef& s) {
  Count c;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.path, ec)) return c;  // the build reports it
  std::ifstream in(s.path);
  std::string line;
  if (!std::getline(in, line) || line.size() > 4096) return c;
  std::istringstream head(line);
  char hash = 0;
  double n = 0;
  if (!(head >> hash >> n) || hash != '#' || !(n > 0)) return c;
  c.spheres = c.bodies = n;
  double sum = 0;
  int k = 0;
  for (; k < kFileSampleLines && std::getline(in, line) && line.size() < 4096; ++k) {
    std::istringstream ls(line);
    double x = 0, y = 0, z = 0, r = 0;
    if (!(ls >> x >> y >> z >> r)) break;
    sum += 2 * r;
  }
  if (k > 0) c.mean_diameter_m = sum / k;
  return c;
}

Count source_count(const ParticleSourceDef& s) {
  const double members = s.clusters ? static_cast<double>(std::max<std::size_t>(1, s.cluster_shape.offsets.size())) : 1.0;
  Count c;
  using Kind = ParticleSourceDef::Kind;
  switch (s.kind) {
    case Kind::file: return file_count(s);
    case Kind::random_cloud:
      c.bodies = static_cast<double>(s.count);
      c.mean_diameter_m = 0.5 * (s.diameter_min_m + s.diameter_max_m);
      break;
    case Kind::lattice:
      c.bodies = static_cast<double>(s.counts[0]) * s.counts[1] * s.counts[2];
      c.mean_diameter_m = s.diameter_m;
      break;
    case Kind::list: {
      c.bodies = static_cast<double>(s.items.size());
      double sum = 0;
      for (const auto& it : s.items) sum += it.diameter_m;
      if (!s.items.empty()) c.mean_diameter_m = sum / static_cast<double>(s.items.size());
      break;
    }
  }
  // Member spheres of a cluster are about half a nominal diameter (the default pair: 0.5 D).
  if (s.clusters) {
    double rmax = 0;
    for (double r : s.cluster_shape.radii) rmax = std::max(rmax, r);
    if (rmax > 0) c.mean_diameter_m *= 2 * rmax;
  }
  c.spheres = c.bodies * members;
  return c;
}

/// Verlet-list pairs per sphere of a settled bed: half of (the contacts plus the
/// centres in the shell of width skin beyond contact, at the bed's number density).
double pairs_per_sphere(double d, double skin) {
  if (!(d > 0)) return 0.5 * kContactsPerSphere;
  const double s = skin > 0 ? skin : 0.1 * d;  // automatic skin: 0.2 x the smallest radius
  const double g = 1.0 + s / d;
  const double shell = kSettledSolidFraction * 8.0 * (g * g * g - 1.0);
  return 0.5 * (kContactsPerSphere + shell);
}

}  // namespace

SceneMemoryEstimate estimate_scene_memory(const SceneDef& def, const SceneMemoryCosts& costs) {
  SceneMemoryEstimate e;
  for (const auto& src : def.sources) {
    const Count c = source_count(src);
    if (!(c.spheres > 0)) continue;  // invalid counts are the validator's
    e.spheres += c.spheres;
    if (src.clusters && c.spheres > c.bodies) e.clusters += c.bodies;
    e.neighbour_pairs += c.spheres * pairs_per_sphere(c.mean_diameter_m, def.neighbors.skin_m);
  }
  e.neighbour_pairs = std::min(e.neighbour_pairs, 0.5 * e.spheres * std::max(0.0, e.spheres - 1));
  for (const auto& sheet : def.sheets) {
    if (!sheet) continue;
    e.sheet_nodes += static_cast<double>(sheet->mesh.nodes.size());
    e.sheet_triangles += static_cast<double>(sheet->mesh.triangles.size());
  }
  e.bytes = costs.program_bytes + e.spheres * costs.sphere_bytes + e.clusters * costs.cluster_bytes +
            e.neighbour_pairs * costs.pair_bytes + e.sheet_nodes * costs.sheet_node_bytes +
            e.sheet_triangles * costs.sheet_triangle_bytes;
  return e;
}

std::string format_bytes(double bytes) {
  static const char* kUnit[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000 && u < 6) {
    bytes /= 1000;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, bytes < 10 ? "%.1f %s" : "%.0f %s", bytes, kUnit[u]);
  return buf;
}

std::string describe(const SceneMemoryEstimate& e) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.3g spheres, %.3g neighbour pairs", e.spheres, e.neighbour_pairs);
  std::string s = buf;
  if (e.clusters > 0) {
    std::snprintf(buf, sizeof buf, ", %.3g clusters", e.clusters);
    s += buf;
  }
  if (e.sheet_nodes > 0) {
    std::snprintf(buf, sizeof buf, ", %.3g sheet nodes", e.sheet_nodes);
    s += buf;
  }
  return s;
}

}  // namespace voidspan::dem
