#include "compare_prepared.h"

#include <filesystem>

#include "compare_config.h"

namespace voidspan::cli {
namespace {

namespace fs = std::filesystem;

const Json* at(const Json& doc, const std::string& pointer) {
  const Json::json_pointer p(pointer);
  return doc.contains(p) ? &doc.at(p) : nullptr;
}

std::string shown(const Json* v) { return v ? v->dump() : std::string("absent"); }

/// The value with its null members dropped, at every depth: an optional key added by a
/// later version resolves to null, as if absent, and so matches an older file without it.
Json without_nulls(const Json& v) {
  if (!v.is_object()) return v;
  Json out = Json::object();
  for (const auto& [k, m] : v.items())
    if (!m.is_null()) out[k] = without_nulls(m);
  return out;
}

}  // namespace

const std::vector<std::string>& prepared_embankment_fields() {
  static const std::vector<std::string> fields = {
      "/geometry/length_m", "/geometry/width_m", "/geometry/fill_height_m",        // the box, the fill's layer
      "/geometry/sheet_start_m", "/geometry/sheet_length_m",                         // the mesh
      "/fill/porosity", "/fill/unit_weight_kN_per_m3", "/fill/grain_density_kg_per_m3",  // the clusters' size, mass
      "/sheet/thickness_m", "/sheet/areal_mass_kg_per_m2",                          // the mesh's place, its masses
      "/subsoil",                                                                   // the lattice and its supports
      "/numerical/particles", "/numerical/sheet_element_size_m",                    // the fill's cloud, the mesh
      "/numerical/sheet_mass_scaling", "/numerical/time_step_safety_factor",        // restored, not recomputed
      "/numerical/deposition", "/numerical/equilibrium", "/numerical/fill_porosity"};  // the preparation itself
  return fields;
}

void check_prepared_embankment(const CompareConfig& cfg, ConfigErrors& errors) {
  if (cfg.c.prepared_from.empty()) return;
  const std::string ptr = "/numerical/prepared_from";
  const fs::path dir = fs::path(cfg.c.prepared_from).parent_path().parent_path();
  const fs::path resolved_path = dir / "resolved_config.json", scene_path = dir / "scene.json";
  Json before, scene_before;
  try {
    before = load_json_file(resolved_path.string());
    scene_before = load_json_file(scene_path.string());
  } catch (const std::exception& e) {
    errors.add(ptr, "cannot check the prepared embankment against this config: " + std::string(e.what()) +
                        " (give the simulation/stage_equilibrium.checkpoint of a compare run's output directory, which "
                        "holds its resolved_config.json and scene.json)");
    return;
  }
  std::vector<std::string> fields = prepared_embankment_fields();
  if (cfg.c.subsoil_per_segment) fields.push_back("/geometry/cavity");
  std::size_t differing = 0;
  for (const std::string& f : fields) {
    const Json *was = at(before, f), *now = at(cfg.resolved, f);
    if ((was == nullptr) == (now == nullptr) && (!was || without_nulls(*was) == without_nulls(*now))) continue;
    ++differing;
    errors.add(f, "differs from the prepared embankment's (" + shown(was) + " in " + resolved_path.string() + ", " +
                      shown(now) + " here)" +
                      (f == "/geometry/cavity" ? ": with subsoil.layout \"per_segment\" the lattice follows the cavity; "
                                                 "use the uniform layout to reuse one embankment for other cavities"
                                               : ": a prepared embankment fixes the box, the fill, the subsoil lattice, "
                                                 "the sheet mesh and the preparation; restore the value or prepare "
                                                 "afresh (without numerical.prepared_from)"));
  }
  if (differing > 0) return;
  // Backstop: the same fields, another derivation (another version of voidspan).
  for (const char* part : {"/sources", "/walls", "/sheets/0/mesh"}) {
    const Json *was = at(scene_before, part), *now = at(cfg.scene_doc, part);
    if (was && now && *was == *now) continue;
    errors.add(ptr, std::string("the derived scene's ") + part + " differs from the prepared run's " +
                        scene_path.string() + " although the config's fields agree (written by another version of "
                        "voidspan?): prepare afresh");
  }
}

}  // namespace voidspan::cli
