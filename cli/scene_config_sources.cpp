// Scene config reader, part 2: the "sources" array (file, random cloud, lattice,
// explicit list; spheres or rigid clusters).
#include <algorithm>

#include "scene_config_util.h"

namespace voidspan::cli::scene_detail {

namespace {

using Kind = dem::ParticleSourceDef::Kind;

constexpr std::array<Named<Kind>, 4> kSourceKinds{
    {{"file", Kind::file}, {"random_cloud", Kind::random_cloud}, {"lattice", Kind::lattice}, {"list", Kind::list}}};
constexpr std::array<Named<dem::Mobility>, 4> kMobilities{{{"free", dem::Mobility::free},
                                                          {"no_rotation", dem::Mobility::no_rotation},
                                                          {"vertical_only", dem::Mobility::vertical_only},
                                                          {"fixed", dem::Mobility::fixed}}};
constexpr std::array<Named<bool>, 2> kShapes{{{"sphere", false}, {"cluster", true}}};
constexpr std::array<Named<bool>, 2> kOrientations{{{"aligned", false}, {"random", true}}};

// Only the JSON shape is checked here; every range, the member count, the lattice
// spacing and whether a random cloud can fit are the engine's rules (validate_scene).

void read_cluster_shape(ObjectReader r, dem::ClusterShapeDef& shape) {
  const bool offsets = r.given("offsets_D"), radii = r.given("radii_D");
  if (offsets != radii)
    r.errors().add(r.child_pointer(offsets ? "radii_D" : "offsets_D"),
                   "is required with " + std::string(offsets ? "offsets_D" : "radii_D") +
                       " (give both, or neither for the default two-sphere cluster)");
  if (offsets && radii) {
    shape.offsets.clear();
    shape.radii.clear();
    const std::string po = r.child_pointer("offsets_D"), pr = r.child_pointer("radii_D");
    const Json* o = r.raw("offsets_D");
    const Json* d = r.raw("radii_D");
    if (!o->is_array()) r.errors().add(po, "must be an array of [x, y, z] member offsets in units of D, got " + o->dump());
    if (!d->is_array()) r.errors().add(pr, "must be an array of member radii in units of D, got " + d->dump());
    if (o->is_array() && d->is_array()) {
      for (std::size_t i = 0; i < o->size(); ++i) {
        const Json& e = (*o)[i];
        const bool ok = e.is_array() && e.size() == 3 &&
                        std::all_of(e.begin(), e.end(), [](const Json& x) { return x.is_number(); });
        if (ok) shape.offsets.push_back({e[0].get<double>(), e[1].get<double>(), e[2].get<double>()});
        else r.errors().add(po + "/" + std::to_string(i), "must be [x, y, z] in units of D, got " + e.dump());
      }
      for (std::size_t i = 0; i < d->size(); ++i) {
        const Json& e = (*d)[i];
        if (e.is_number()) shape.radii.push_back(e.get<double>());
        else r.errors().add(pr + "/" + std::to_string(i), "must be a number in units of D, got " + e.dump());
      }
    }
  } else {
    r.mark_known("offsets_D");
    r.mark_known("radii_D");
  }
  r.resolved()["offsets_D"] = shape.offsets;
  r.resolved()["radii_D"] = shape.radii;
  r.finish();
}

void read_file_source(ObjectReader& r, const std::string& base_dir, dem::ParticleSourceDef& s) {
  // The file's lines (header included) are read and checked by the engine when the
  // scene is built; here only the path resolves and must exist.
  const std::string given = r.string("path");
  s.path = resolve_path(r.errors(), r.child_pointer("path"), base_dir, given, true);
  if (!given.empty()) r.resolved()["path"] = s.path;
  // "x y z r cluster_id" lines: member spheres grouped into clusters by the id column.
  s.cluster_id_column = r.boolean("cluster_id_column", false);
  if (s.cluster_id_column && s.clusters)
    r.errors().add(r.child_pointer("cluster_id_column"),
                   "cannot be combined with \"shape\": \"cluster\" (the id column groups the member spheres; use \"shape\": \"sphere\")");
  if (s.cluster_id_column) {
    s.max_overlap_ratio = r.number("max_overlap_ratio", "", NumberRule::open(0.0, 1.0), 0.05);
  } else if (r.present("max_overlap_ratio")) {
    r.mark_known("max_overlap_ratio");
    if (r.given("max_overlap_ratio"))
      r.errors().add(r.child_pointer("max_overlap_ratio"), "only applies with \"cluster_id_column\": true");
  }
}

void read_random_cloud(ObjectReader& r, dem::ParticleSourceDef& s) {
  s.seed = static_cast<std::uint64_t>(r.integer("seed", kUnsignedType, static_cast<long long>(s.seed)));
  s.count = r.integer("count", kInt64Type);
  if (auto b = r.box("box_min_m", "box_max_m", "m", true)) {
    s.box_min = b->min;
    s.box_max = b->max;
  }
  s.diameter_min_m = r.number("diameter_min_m", "m");
  s.diameter_max_m = r.number("diameter_max_m", "m", s.diameter_min_m);
  s.max_attempts_per_particle =
      r.integer32("max_attempts_per_particle", kIntType, s.max_attempts_per_particle);
}

void read_lattice(ObjectReader& r, dem::ParticleSourceDef& s) {
  // Random axes let clusters start closer than their length (a denser bed to settle).
  if (s.clusters) {
    s.random_orientation = r.enumeration("orientation", kOrientations, false).value_or(false);
    s.seed = static_cast<std::uint64_t>(r.integer("seed", kUnsignedType, static_cast<long long>(s.seed)));
    s.max_attempts_per_particle =
        r.integer32("max_attempts_per_particle", kIntType, s.max_attempts_per_particle);
  } else if (r.present("orientation")) {
    r.mark_known("orientation");
    if (r.given("orientation")) r.errors().add(r.child_pointer("orientation"), "only applies with \"shape\": \"cluster\"");
  }
  if (auto o = r.vec3("origin_m", "m", std::nullopt)) s.origin = *o;
  if (auto c = r.vec3("counts", "", kIntType, std::nullopt))
    for (std::size_t i = 0; i < 3; ++i) s.counts[i] = static_cast<int>((*c)[i]);
  s.spacing_m = r.number("spacing_m", "m");
  s.diameter_m = r.number("diameter_m", "m");
}

void read_list(ObjectReader& r, dem::ParticleSourceDef& s) {
  r.for_each_object("items", true, [&](ObjectReader& ir, std::size_t) {
    dem::ParticleSourceDef::Item item;
    if (auto p = ir.vec3("position_m", "m", std::nullopt)) item.position = *p;
    item.diameter_m = ir.number("diameter_m", "m");
    if (auto v = ir.vec3("velocity_m_per_s", "m/s", item.velocity)) item.velocity = *v;
    if (auto w = ir.vec3("angular_velocity_rad_per_s", "rad/s", item.angular_velocity)) item.angular_velocity = *w;
    if (auto a = ir.vec3("axis", "", item.axis)) item.axis = *a;
    s.items.push_back(item);
  });
}

}  // namespace

void read_sources(ObjectReader& root, const std::vector<std::string>& material_names,
                  const std::string& base_dir, bool required, std::vector<dem::ParticleSourceDef>& out) {
  root.for_each_object("sources", required, [&](ObjectReader& r, std::size_t) {
    dem::ParticleSourceDef s;
    const auto kind = r.enumeration("kind", kSourceKinds);
    if (!kind) r.errors().mark_unread(r.pointer());  // which keys belong here is unknown
    s.kind = kind.value_or(Kind::list);
    s.material = material_ref(r, material_names);
    s.mobility = r.enumeration("mobility", kMobilities, dem::Mobility::free).value_or(dem::Mobility::free);
    s.clusters = r.enumeration("shape", kShapes, false).value_or(false);
    if (s.clusters) {
      read_cluster_shape(r.object("cluster_shape", false), s.cluster_shape);
    } else if (r.present("cluster_shape")) {
      r.mark_known("cluster_shape");
      if (r.given("cluster_shape"))  // null = absent
        r.errors().add(r.child_pointer("cluster_shape"), "only applies with \"shape\": \"cluster\"");
    }
    if (kind == Kind::file) read_file_source(r, base_dir, s);
    else if (kind == Kind::random_cloud) read_random_cloud(r, s);
    else if (kind == Kind::lattice) read_lattice(r, s);
    else if (kind == Kind::list) read_list(r, s);
    if (r.given("elastic_support")) {
      ObjectReader e = r.object("elastic_support", true);
      dem::ElasticSupportDef sup;
      sup.modulus_Pa = e.number("modulus_Pa", "Pa");
      sup.thickness_m = e.number("thickness_m", "m");
      sup.tributary_area_m2 = e.optional_number("tributary_area_m2", "m2");
      e.finish();
      s.elastic_support = sup;
    } else if (r.present("elastic_support")) {
      r.mark_known("elastic_support");
    }
    out.push_back(std::move(s));
  });
}

}  // namespace voidspan::cli::scene_detail
