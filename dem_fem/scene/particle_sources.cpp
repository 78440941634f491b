#include "dem_fem/scene/particle_sources.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include "dem_fem/def/errors.h"
#include "dem_fem/scene/random_stream.h"

namespace voidspan::dem {

namespace {

std::int32_t material_index(const SceneDef& def, const std::string& name, const std::string& field) {
  for (std::size_t m = 0; m < def.materials.size(); ++m)
    if (def.materials[m].name == name) return static_cast<std::int32_t>(m);
  throw SceneError(field + ": unknown material \"" + name + "\"");
}

BodySpec base_spec(const ParticleSourceDef& src, std::int32_t material, std::int32_t k) {
  BodySpec b;
  b.material = material;
  b.mobility = src.mobility;
  b.source = k;
  b.cluster = src.clusters;
  return b;
}

void read_file(const ParticleSourceDef& src, const std::string& field, BodySpec proto, std::vector<BodySpec>& out) {
  std::ifstream in(src.path);
  if (!in) throw SceneError(field + "/path: cannot open particle file \"" + src.path + "\"");
  std::string line;
  std::getline(in, line);
  std::istringstream head(line);
  char hash = 0;
  long long n = -1;
  double lx = 0, ly = 0, lz = 0;
  if (!(head >> hash >> n >> lx >> ly >> lz) || hash != '#' || n < 0)
    throw SceneError(field + "/path: \"" + src.path + "\" line 1 must be \"# N lx ly lz\"");
  for (long long k = 0; k < n; ++k) {
    if (!std::getline(in, line))
      throw SceneError(field + "/path: \"" + src.path + "\" ends after " + std::to_string(k) + " of " +
                       std::to_string(n) + " particles");
    std::istringstream ls(line);
    BodySpec b = proto;
    double r = 0;
    if (!(ls >> b.position[0] >> b.position[1] >> b.position[2] >> r))
      throw SceneError(field + "/path: \"" + src.path + "\" line " + std::to_string(k + 2) + " must be \"x y z r\"");
    if (!(r > 0))
      throw SceneError(field + "/path: \"" + src.path + "\" line " + std::to_string(k + 2) + ": radius must be > 0");
    b.diameter = 2.0 * r;
    out.push_back(b);
  }
}

/// Spheres already placed, hashed on a cell grid for the overlap test of the cloud.
class OverlapGrid {
 public:
  explicit OverlapGrid(double h) : inv_h_(1.0 / h) {}
  void add(const Vec3d& c, double r) {
    items_.push_back({c, r});
    cells_[key(cell(c[0]), cell(c[1]), cell(c[2]))].push_back(items_.size() - 1);
  }
  bool overlaps(const Vec3d& c, double r) const {
    const long cx = cell(c[0]), cy = cell(c[1]), cz = cell(c[2]);
    for (long ix = cx - 1; ix <= cx + 1; ++ix)
      for (long iy = cy - 1; iy <= cy + 1; ++iy)
        for (long iz = cz - 1; iz <= cz + 1; ++iz) {
          const auto it = cells_.find(key(ix, iy, iz));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) {
            const auto& [p, rr] = items_[k];
            const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
            if (dx * dx + dy * dy + dz * dz < (r + rr) * (r + rr)) return true;
          }
        }
    return false;
  }

 private:
  long cell(double v) const { return static_cast<long>(std::floor(v * inv_h_)); }
  static std::uint64_t key(long x, long y, long z) {
    return (static_cast<std::uint64_t>(x & 0x1fffff) << 42) | (static_cast<std::uint64_t>(y & 0x1fffff) << 21) |
           static_cast<std::uint64_t>(z & 0x1fffff);
  }
  double inv_h_;
  std::vector<std::pair<Vec3d, double>> items_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

Vec3d random_axis(RandomStream& rng) {
  const double z = rng.uniform(-1.0, 1.0), phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

void random_cloud(const ParticleSourceDef& src, const std::string& field, const ResolvedShape& shape, BodySpec proto,
                  const std::vector<BodySpec>& before, const std::vector<ResolvedShape>& shapes,
                  std::vector<BodySpec>& out) {
  RandomStream rng(src.seed);
  const double dmax = src.diameter_max_m;
  const double bound = src.clusters ? shape.bounding_radius : 0.5;  // per unit D
  OverlapGrid grid(std::max(dmax, 1e-12));
  auto add_body = [&](const BodySpec& b, const ResolvedShape* sh) {
    if (!b.cluster) {
      grid.add(b.position, 0.5 * b.diameter);
      return;
    }
    const Quat q = cluster_orientation(*sh, b.axis);
    const auto pos = member_world_positions(*sh, b.diameter, q, b.position);
    for (std::size_t m = 0; m < pos.size(); ++m) grid.add(pos[m], sh->radii[m] * b.diameter);
  };
  for (const BodySpec& b : before) add_body(b, &shapes[static_cast<std::size_t>(b.source)]);
  for (std::int64_t k = 0; k < src.count; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < src.max_attempts_per_particle && !placed; ++attempt) {
      BodySpec b = proto;
      b.diameter = rng.uniform(src.diameter_min_m, src.diameter_max_m);
      const double margin = bound * b.diameter;
      for (int a = 0; a < 3; ++a) {
        const auto ua = static_cast<std::size_t>(a);
        b.position[ua] = rng.uniform(src.box_min[ua] + margin, src.box_max[ua] - margin);
      }
      if (src.clusters) b.axis = random_axis(rng);
      bool hit = false;
      if (!src.clusters) {
        hit = grid.overlaps(b.position, 0.5 * b.diameter);
      } else {
        const Quat q = cluster_orientation(shape, b.axis);
        const auto pos = member_world_positions(shape, b.diameter, q, b.position);
        for (std::size_t m = 0; m < pos.size() && !hit; ++m) hit = grid.overlaps(pos[m], shape.radii[m] * b.diameter);
      }
      if (hit) continue;
      add_body(b, &shape);
      out.push_back(b);
      placed = true;
    }
    if (!placed) {
      std::ostringstream os;
      os << field << ": random cloud cannot be satisfied: placed " << k << " of " << src.count
         << " non-overlapping particles in the box after " << src.max_attempts_per_particle
         << " attempts for the next one; enlarge box_min/box_max, reduce count or the diameters";
      throw SceneError(os.str());
    }
  }
}

/// Simple cubic lattice. Spheres and aligned clusters cannot overlap (the reader keeps
/// the spacing >= the particle length). Randomly oriented clusters may sit closer: each
/// gets random axes until one misses the members already placed on the lattice.
void lattice(const ParticleSourceDef& src, const std::string& field, const ResolvedShape& shape, BodySpec proto,
             std::vector<BodySpec>& out) {
  const bool random = src.clusters && src.random_orientation;
  RandomStream rng(src.seed);
  double member_d = 0.0;  // largest member diameter: the overlap grid's cell size
  for (double r : shape.radii) member_d = std::max(member_d, 2.0 * r * src.diameter_m);
  OverlapGrid grid(std::max(member_d, 1e-12));
  for (int i = 0; i < src.counts[0]; ++i)
    for (int j = 0; j < src.counts[1]; ++j)
      for (int l = 0; l < src.counts[2]; ++l) {
        BodySpec b = proto;
        b.position = {src.origin[0] + i * src.spacing_m, src.origin[1] + j * src.spacing_m,
                      src.origin[2] + l * src.spacing_m};
        b.diameter = src.diameter_m;
        if (random) {
          std::vector<Vec3d> pos;
          bool placed = false;
          for (int attempt = 0; attempt < src.max_attempts_per_particle && !placed; ++attempt) {
            b.axis = random_axis(rng);
            pos = member_world_positions(shape, b.diameter, cluster_orientation(shape, b.axis), b.position);
            placed = true;
            for (std::size_t m = 0; m < pos.size() && placed; ++m)
              placed = !grid.overlaps(pos[m], shape.radii[m] * b.diameter);
          }
          if (!placed) {
            std::ostringstream os;
            os << field << ": lattice site [" << i << ", " << j << ", " << l << "]: no random orientation misses the "
               << "clusters placed before after " << src.max_attempts_per_particle
               << " attempts; enlarge spacing_m or max_attempts_per_particle";
            throw SceneError(os.str());
          }
          for (std::size_t m = 0; m < pos.size(); ++m) grid.add(pos[m], shape.radii[m] * b.diameter);
        }
        out.push_back(b);
      }
}

}  // namespace

std::vector<BodySpec> generate_bodies(const SceneDef& def, const std::vector<ResolvedShape>& shapes) {
  std::vector<BodySpec> out;
  for (std::size_t k = 0; k < def.sources.size(); ++k) {
    const ParticleSourceDef& src = def.sources[k];
    const std::string field = "/sources/" + std::to_string(k);
    const BodySpec proto = base_spec(src, material_index(def, src.material, field + "/material"), static_cast<std::int32_t>(k));
    switch (src.kind) {
      case ParticleSourceDef::Kind::file: read_file(src, field, proto, out); break;
      case ParticleSourceDef::Kind::random_cloud: {
        const std::vector<BodySpec> before = out;
        random_cloud(src, field, shapes[k], proto, before, shapes, out);
        break;
      }
      case ParticleSourceDef::Kind::lattice: lattice(src, field, shapes[k], proto, out); break;
      case ParticleSourceDef::Kind::list:
        for (const auto& it : src.items) {
          BodySpec b = proto;
          b.position = it.position;
          b.diameter = it.diameter_m;
          b.velocity = it.velocity;
          b.omega = it.angular_velocity;
          b.axis = it.axis;
          out.push_back(b);
        }
        break;
    }
  }
  return out;
}

}  // namespace voidspan::dem
