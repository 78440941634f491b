#include "dem_fem/scene/particle_sources.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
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
    bool hit = false;
    for_each_near(c, [&](std::size_t, const Vec3d& p, double rr) {
      const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
      hit = hit || dx * dx + dy * dy + dz * dz < (r + rr) * (r + rr);
    });
    return hit;
  }
  /// f(index in insertion order, centre, radius) for every sphere in the 27 cells around c.
  template <class F>
  void for_each_near(const Vec3d& c, F&& f) const {
    const long cx = cell(c[0]), cy = cell(c[1]), cz = cell(c[2]);
    for (long ix = cx - 1; ix <= cx + 1; ++ix)
      for (long iy = cy - 1; iy <= cy + 1; ++iy)
        for (long iz = cz - 1; iz <= cz + 1; ++iz) {
          const auto it = cells_.find(key(ix, iy, iz));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) f(k, items_[k].first, items_[k].second);
        }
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

/// "x y z r cluster_id" lines (ParticleSourceDef::cluster_id_column): member spheres
/// grouped into rigid clusters by id. Equal two-sphere clusters share a shape per
/// centre distance (the exact two-sphere union); any other cluster gets its own shape in
/// the world frame (the union by quadrature).
void read_cluster_file(const ParticleSourceDef& src, const std::string& field, BodySpec proto,
                       std::vector<ResolvedShape>& shapes, std::vector<BodySpec>& out) {
  const std::string where = field + "/path: \"" + src.path + "\"";
  std::ifstream in(src.path);
  if (!in) throw SceneError(field + "/path: cannot open particle file \"" + src.path + "\"");
  struct Member {
    Vec3d c;
    double r;
    long long id, line;
  };
  std::vector<Member> ms;
  std::string line;
  for (long long ln = 1; std::getline(in, line); ++ln) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ls(line);
    Member m{{0, 0, 0}, 0, 0, ln};
    std::string extra;
    if (!(ls >> m.c[0] >> m.c[1] >> m.c[2] >> m.r >> m.id) || (ls >> extra))
      throw SceneError(where + " line " + std::to_string(ln) + " must be \"x y z r cluster_id\" (SI, an integer id)");
    if (!(m.r > 0) || !std::isfinite(m.r) || !std::isfinite(m.c[0] + m.c[1] + m.c[2]))
      throw SceneError(where + " line " + std::to_string(ln) + ": the position must be finite and the radius > 0");
    ms.push_back(m);
  }
  if (ms.empty()) throw SceneError(where + " holds no spheres (\"x y z r cluster_id\" per line)");
  long long lo = ms.front().id, hi = ms.front().id;
  double r_max = 0.0;
  for (const Member& m : ms) lo = std::min(lo, m.id), hi = std::max(hi, m.id), r_max = std::max(r_max, m.r);
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(hi - lo + 1));
  for (std::size_t i = 0; i < ms.size(); ++i) members[static_cast<std::size_t>(ms[i].id - lo)].push_back(i);
  for (std::size_t k = 0; k < members.size(); ++k)
    if (members[k].empty())
      throw SceneError(where + ": cluster ids must run without a gap from the smallest (" + std::to_string(lo) +
                       " to " + std::to_string(hi) + "): id " + std::to_string(lo + static_cast<long long>(k)) +
                       " is missing; renumber the clusters");
  OverlapGrid grid(2.0 * r_max);
  for (const Member& m : ms) grid.add(m.c, m.r);
  for (std::size_t i = 0; i < ms.size(); ++i)
    grid.for_each_near(ms[i].c, [&](std::size_t j, const Vec3d& p, double rj) {
      if (j <= i || ms[j].id == ms[i].id) return;
      const double dx = p[0] - ms[i].c[0], dy = p[1] - ms[i].c[1], dz = p[2] - ms[i].c[2];
      const double overlap = ms[i].r + rj - std::sqrt(dx * dx + dy * dy + dz * dz);
      const double ratio = overlap / std::min(ms[i].r, rj);
      if (ratio > src.max_overlap_ratio) {
        std::ostringstream o;
        o << where << ": the spheres of lines " << ms[i].line << " (cluster " << ms[i].id << ") and " << ms[j].line
          << " (cluster " << ms[j].id << ") overlap by " << ratio << " of the smaller radius, more than "
          << src.max_overlap_ratio << " (max_overlap_ratio): not a packing at rest, or the ids do not group the "
          << "members into their clusters";
        throw SceneError(o.str());
      }
    });
  std::unordered_map<long long, std::int32_t> two_sphere;  // d/D in 1e-9 -> shape index
  for (const auto& idx : members) {
    BodySpec b = proto;
    if (idx.size() == 1) {
      b.position = ms[idx[0]].c;
      b.diameter = 2.0 * ms[idx[0]].r;
      out.push_back(b);
      continue;
    }
    b.cluster = true;
    double r_big = 0.0;
    for (std::size_t i : idx) r_big = std::max(r_big, ms[i].r);
    b.diameter = 2.0 * r_big;
    const Member& m0 = ms[idx[0]];
    const Vec3d d{ms[idx.back()].c[0] - m0.c[0], ms[idx.back()].c[1] - m0.c[1], ms[idx.back()].c[2] - m0.c[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (idx.size() == 2 && m0.r == ms[idx[1]].r && len > 1e-9 * b.diameter) {
      // Along the shape's z axis, centroid at the midpoint.
      const auto key = std::llround(len / b.diameter * 1e9);
      auto it = two_sphere.find(key);
      if (it == two_sphere.end()) {
        ClusterShapeDef def;
        const double h = 0.5 * static_cast<double>(key) * 1e-9;
        def.offsets = {{0, 0, -h}, {0, 0, h}};
        def.radii = {0.5, 0.5};
        shapes.push_back(resolve_shape(def));
        it = two_sphere.emplace(key, static_cast<std::int32_t>(shapes.size() - 1)).first;
      }
      b.shape = it->second;
      b.axis = {d[0] / len, d[1] / len, d[2] / len};
      for (int a = 0; a < 3; ++a) b.position[static_cast<std::size_t>(a)] = m0.c[static_cast<std::size_t>(a)] + 0.5 * d[static_cast<std::size_t>(a)];
    } else {
      // The shape frame is the world frame (axis e_z: cluster_orientation gives the
      // principal axes), offsets from the first member.
      ClusterShapeDef def;
      def.offsets.clear();
      def.radii.clear();
      for (std::size_t i : idx) {
        const Member& m = ms[i];
        def.offsets.push_back({(m.c[0] - m0.c[0]) / b.diameter, (m.c[1] - m0.c[1]) / b.diameter, (m.c[2] - m0.c[2]) / b.diameter});
        def.radii.push_back(m.r / b.diameter);
      }
      shapes.push_back(resolve_shape(def));
      b.shape = static_cast<std::int32_t>(shapes.size() - 1);
      const Vec3d& g = shapes.back().unit.centroid;
      for (std::size_t a = 0; a < 3; ++a) b.position[a] = m0.c[a] + b.diameter * g[a];
      b.axis = {0, 0, 1};
    }
    out.push_back(b);
  }
}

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
  for (const BodySpec& b : before) add_body(b, &shapes[shape_index(b)]);
  // The diameters are drawn first and placed largest first; only a body's place is
  // retried. Redrawing the diameter with the place rejected large bodies more often in
  // a crowded cloud and delivered a finer gradation than the uniform one asked (E[D^3]
  // 3-12 % low, docs/compare.md "The delivered gradation"); largest first is also the
  // order in which a dense cloud can still be placed.
  std::vector<double> diameters(static_cast<std::size_t>(src.count));
  for (double& d : diameters) d = rng.uniform(src.diameter_min_m, src.diameter_max_m);
  std::stable_sort(diameters.begin(), diameters.end(), std::greater<>());
  for (std::int64_t k = 0; k < src.count; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < src.max_attempts_per_particle && !placed; ++attempt) {
      BodySpec b = proto;
      b.diameter = diameters[static_cast<std::size_t>(k)];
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

std::vector<BodySpec> generate_bodies(const SceneDef& def, std::vector<ResolvedShape>& shapes) {
  std::vector<BodySpec> out;
  for (std::size_t k = 0; k < def.sources.size(); ++k) {
    const ParticleSourceDef& src = def.sources[k];
    const std::string field = "/sources/" + std::to_string(k);
    const BodySpec proto = base_spec(src, material_index(def, src.material, field + "/material"), static_cast<std::int32_t>(k));
    switch (src.kind) {
      case ParticleSourceDef::Kind::file:
        if (src.cluster_id_column) read_cluster_file(src, field, proto, shapes, out);
        else read_file(src, field, proto, out);
        break;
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
