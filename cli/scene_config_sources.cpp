// Scene config reader, part 2: the "sources" array (file, random cloud, lattice,
// explicit list; spheres or rigid clusters).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "scene_config_util.h"

namespace voidspan::cli::scene_detail {

namespace {

// Random close packing of monodisperse spheres: no random placement of the requested
// particles can reach a higher solid fraction, so above it the request is impossible
// rather than merely slow (the engine reports the slower failures after its attempts).
constexpr double kMaxRandomSolidFraction = 0.64;

// "# N lx ly lz" fits in far fewer bytes.
constexpr std::size_t kMaxHeaderBytes = 256;

/// Geometry of one item in units of its nominal diameter D.
struct ShapeExtent {
  double length = 1.0;        ///< largest extent (1 for a sphere, 1.5 for the default cluster)
  double min_volume = 1.0;    ///< lower bound of the solid volume / (pi/6 D^3)
  double member = 1.0;        ///< largest member sphere diameter (1 for a sphere)
};

std::string three_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

ShapeExtent read_cluster_shape(ObjectReader r, dem::ClusterShapeDef& shape) {
  const Json* offsets = r.raw("offsets_D");
  const Json* radii = r.raw("radii_D");
  const std::string po = r.child_pointer("offsets_D"), pr = r.child_pointer("radii_D");
  if (offsets || radii) {
    shape.offsets.clear();
    shape.radii.clear();
    if (!offsets || !offsets->is_array() || offsets->empty())
      r.errors().add(po, "must be a non-empty array of [x, y, z] member offsets in units of D");
    if (!radii || !radii->is_array() || radii->empty())
      r.errors().add(pr, "must be a non-empty array of member radii in units of D");
    if (offsets && radii && offsets->is_array() && radii->is_array()) {
      if (offsets->size() != radii->size())
        r.errors().add(pr, "must have one radius per offset: " + std::to_string(radii->size()) +
                               " radii for " + std::to_string(offsets->size()) + " offsets");
      for (std::size_t i = 0; i < offsets->size(); ++i) {
        const Json& o = (*offsets)[i];
        const bool ok = o.is_array() && o.size() == 3 &&
                        std::all_of(o.begin(), o.end(), [](const Json& x) { return x.is_number(); });
        if (!ok) r.errors().add(po + "/" + std::to_string(i), "must be [x, y, z] in units of D, got " + o.dump());
        else shape.offsets.push_back({o[0].get<double>(), o[1].get<double>(), o[2].get<double>()});
      }
      for (std::size_t i = 0; i < radii->size(); ++i) {
        const Json& x = (*radii)[i];
        if (!x.is_number() || !(x.get<double>() > 0))
          r.errors().add(pr + "/" + std::to_string(i), "must be a member radius > 0 in units of D, got " + x.dump());
        else shape.radii.push_back(x.get<double>());
      }
    }
  }
  r.resolved()["offsets_D"] = shape.offsets;
  r.resolved()["radii_D"] = shape.radii;
  r.finish();
  ShapeExtent e{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < std::min(shape.offsets.size(), shape.radii.size()); ++i) {
    const auto& o = shape.offsets[i];
    const double reach = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) + shape.radii[i];
    e.length = std::max(e.length, 2 * reach);
    e.min_volume = std::max(e.min_volume, std::pow(2 * shape.radii[i], 3));  // one member alone
    e.member = std::max(e.member, 2 * shape.radii[i]);
  }
  return e;
}

void read_file_source(ObjectReader& r, const std::string& base_dir, dem::ParticleSourceDef& s) {
  const bool present = r.present("path");
  const std::string given = r.string("path");
  if (present && given.empty()) r.errors().add(r.child_pointer("path"), "must name a particle file, got \"\"");
  if (given.empty()) return;
  s.path = scene_path(r.errors(), r.child_pointer("path"), base_dir, given, true);
  r.resolved()["path"] = s.path;
  // Only a regular file is read (anything else is already reported): /dev/zero or a
  // FIFO would never end a line. Of that file, only the first line's first few hundred
  // bytes: a header is short, and a file without newlines must not be read whole.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.path, ec)) return;
  std::ifstream in(s.path, std::ios::binary);
  std::string header(kMaxHeaderBytes, '\0');
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  header.resize(static_cast<std::size_t>(in.gcount()));
  header = header.substr(0, header.find('\n'));
  std::istringstream h(header);
  std::string hash;
  long long n = -1;
  double lx = 0, ly = 0, lz = 0;
  if (!(h >> hash >> n >> lx >> ly >> lz) || hash != "#" || n < 1) {
    r.errors().add(r.child_pointer("path"), "\"" + given + "\" does not start with the header "
                   "\"# N lx ly lz\" (then \"x y z r\" per line, SI units)");
  }
}

void read_random_cloud(ObjectReader& r, const ShapeExtent& shape, dem::ParticleSourceDef& s) {
  s.seed = static_cast<std::uint64_t>(r.integer("seed", NumberRule::count(0), 1));
  s.count = r.integer("count", NumberRule::count(1), 0);
  if (!r.given("count")) r.errors().add(r.child_pointer("count"), "is required (a whole number >= 1)");
  auto lo = vec3(r, "box_min_m", "m", kCoordinate, std::nullopt);
  auto hi = vec3(r, "box_max_m", "m", kCoordinate, std::nullopt);
  s.diameter_min_m = r.number("diameter_min_m", "m", NumberRule::positive());
  s.diameter_max_m = r.number("diameter_max_m", "m", NumberRule::positive(), s.diameter_min_m);
  s.max_attempts_per_particle =
      static_cast<int>(r.integer("max_attempts_per_particle", kMaxAttemptsRule, 1000));
  const bool box_ok = lo && hi && check_box(r.errors(), r.child_pointer("box_max_m"), *lo, *hi);
  if (s.diameter_max_m < s.diameter_min_m) {
    r.errors().add(r.child_pointer("diameter_max_m"), "must be >= diameter_min_m = " +
                   format_number(s.diameter_min_m) + " m, got " + format_number(s.diameter_max_m));
    return;
  }
  if (!box_ok) return;
  s.box_min = *lo;
  s.box_max = *hi;
  if (!(s.count > 0 && s.diameter_min_m > 0)) return;
  // Mean of D^3 for D uniform in [a, b]: (b^4 - a^4) / (4 (b - a)).
  const double a = s.diameter_min_m, b = s.diameter_max_m;
  const double mean_d3 = b > a ? (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a)) : a * a * a;
  const double solid = static_cast<double>(s.count) * std::numbers::pi / 6 * mean_d3 * shape.min_volume;
  // Centres lie in the box, so the particles may reach half a length beyond it.
  double container = 1.0;
  for (int i = 0; i < 3; ++i) container *= s.box_max[i] - s.box_min[i] + shape.length * b;
  if (solid > kMaxRandomSolidFraction * container) {
    r.errors().add(r.child_pointer("count"),
                   "cannot be satisfied: " + std::to_string(s.count) + " particles need at least " +
                       three_digits(solid) + " m3 of solid, but a random packing fills at most " +
                       three_digits(kMaxRandomSolidFraction) + " of the " + three_digits(container) +
                       " m3 around the box; enlarge the box or lower the count");
  }
}

void read_lattice(ObjectReader& r, const ShapeExtent& shape, dem::ParticleSourceDef& s) {
  // Random axes let clusters start closer than their length (a denser bed to settle).
  if (s.clusters) {
    s.random_orientation = r.choice("orientation", {"aligned", "random"}, "aligned") == "random";
    s.seed = static_cast<std::uint64_t>(r.integer("seed", NumberRule::count(0), 1));
    s.max_attempts_per_particle = static_cast<int>(r.integer("max_attempts_per_particle", kMaxAttemptsRule, 1000));
  } else if (r.present("orientation")) {
    r.mark_known("orientation");
    if (r.given("orientation")) r.errors().add(r.child_pointer("orientation"), "only applies with \"shape\": \"cluster\"");
  }
  const auto origin = vec3(r, "origin_m", "m", kCoordinate, std::nullopt);
  if (origin) s.origin = *origin;
  const Json* c = r.raw("counts");
  const std::string pc = r.child_pointer("counts");
  const bool counts_ok = c && c->is_array() && c->size() == 3 &&
                         std::all_of(c->begin(), c->end(), [](const Json& x) {
                           return x.is_number_integer() && x.get<long long>() >= 1 && x.get<long long>() <= 100000;
                         });
  if (!counts_ok) {
    r.errors().add(pc, "must be [nx, ny, nz], whole numbers in [1, 100000], got " + (c ? c->dump() : "nothing"));
  } else {
    for (int i = 0; i < 3; ++i) s.counts[i] = (*c)[i].get<int>();
    r.resolved()["counts"] = s.counts;
  }
  s.spacing_m = r.number("spacing_m", "m", NumberRule::positive());
  s.diameter_m = r.number("diameter_m", "m", NumberRule::positive());
  // The last site must be a position too (kCoordinate), whatever the counts and spacing.
  if (origin && counts_ok && s.spacing_m > 0) {
    for (int i = 0; i < 3; ++i) {
      const double last = s.origin[i] + (s.counts[i] - 1) * s.spacing_m;
      if (kCoordinate.accepts(last)) continue;
      r.errors().add(r.child_pointer("spacing_m"), "puts the last lattice site at " + format_number(last) +
                                                       " m, beyond the positions allowed (" + kCoordinate.describe() +
                                                       " m); lower the spacing or the counts");
      break;
    }
  }
  // Aligned: neighbours must not overlap whatever the shape. Random: the generator
  // turns each cluster until it fits, which needs at least one member diameter.
  const double min_spacing = (s.random_orientation ? shape.member : shape.length) * s.diameter_m;
  if (s.spacing_m > 0 && s.diameter_m > 0 && s.spacing_m < min_spacing) {
    r.errors().add(r.child_pointer("spacing_m"),
                   "must be >= the " + std::string(s.random_orientation ? "largest member diameter " : "particle length ") +
                       format_number(min_spacing) + " m so that lattice neighbours do not overlap, got " +
                       format_number(s.spacing_m));
  }
}

void read_list(ObjectReader& r, dem::ParticleSourceDef& s) {
  const auto any = NumberRule::any();
  for_each_object(r, "items", true, "must list at least one particle", [&](ObjectReader& ir, std::size_t) {
    dem::ParticleSourceDef::Item item;
    if (auto p = vec3(ir, "position_m", "m", kCoordinate, std::nullopt)) item.position = *p;
    item.diameter_m = ir.number("diameter_m", "m", NumberRule::positive());
    if (auto v = vec3(ir, "velocity_m_per_s", "m/s", any, dem::Vec3d{0, 0, 0})) item.velocity = *v;
    if (auto w = vec3(ir, "angular_velocity_rad_per_s", "rad/s", any, dem::Vec3d{0, 0, 0}))
      item.angular_velocity = *w;
    if (auto a = vec3(ir, "axis", "", any, dem::Vec3d{0, 0, 1})) {
      if (!((*a)[0] != 0 || (*a)[1] != 0 || (*a)[2] != 0))
        ir.errors().add(ir.child_pointer("axis"), "must be a non-zero direction");
      item.axis = *a;
    }
    s.items.push_back(item);
  });
}

}  // namespace

void read_sources(ObjectReader& root, const std::vector<std::string>& material_names,
                  const std::string& base_dir, bool allow_empty,
                  std::vector<dem::ParticleSourceDef>& out) {
  const std::string empty_rule = allow_empty ? "" : "must list at least one particle source (or give restart_from)";
  for_each_object(root, "sources", !allow_empty, empty_rule, [&](ObjectReader& r, std::size_t) {
    dem::ParticleSourceDef s;
    const std::string kind = r.choice("kind", {"file", "random_cloud", "lattice", "list"});
    s.material = material_ref(r, material_names);
    const std::string mob = r.choice("mobility", {"free", "no_rotation", "vertical_only", "fixed"}, "free");
    s.mobility = mob == "no_rotation"     ? dem::Mobility::no_rotation
                 : mob == "vertical_only" ? dem::Mobility::vertical_only
                 : mob == "fixed"         ? dem::Mobility::fixed
                                          : dem::Mobility::free;
    s.clusters = r.choice("shape", {"sphere", "cluster"}, "sphere") == "cluster";
    ShapeExtent extent;
    if (s.clusters) {
      extent = read_cluster_shape(r.object("cluster_shape", false), s.cluster_shape);
    } else if (r.present("cluster_shape")) {
      r.mark_known("cluster_shape");
      if (r.given("cluster_shape"))  // null = absent
        r.errors().add(r.child_pointer("cluster_shape"), "only applies with \"shape\": \"cluster\"");
    }
    if (kind == "file") {
      s.kind = dem::ParticleSourceDef::Kind::file;
      read_file_source(r, base_dir, s);
    } else if (kind == "random_cloud") {
      s.kind = dem::ParticleSourceDef::Kind::random_cloud;
      read_random_cloud(r, extent, s);
    } else if (kind == "lattice") {
      s.kind = dem::ParticleSourceDef::Kind::lattice;
      read_lattice(r, extent, s);
    } else if (kind == "list") {
      s.kind = dem::ParticleSourceDef::Kind::list;
      read_list(r, s);
    }
    out.push_back(std::move(s));
  });
}

}  // namespace voidspan::cli::scene_detail
