// Every rule of dem::scene_problems, seen from both sides (issue 14, "The config layer
// checks ranges twice"): a SceneDef built in C++ with one field wrong gets a problem
// whose pointer exists in the resolved config of a scene that has every field
// (data/every_field_scene.json), and the same field written wrong in that config gets
// the very same line from the reader and from `voidspan check` (exit 2). Rules a JSON
// config cannot break (non-finite numbers: JSON has none, 1e999 is a parse error) are
// checked from the C++ side only.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "dem_fem/def/errors.h"
#include "dem_fem/def/validate_scene.h"
#include "scene_config.h"

namespace voidspan::cli {
namespace {

namespace fs = std::filesystem;
using dem::SceneDef;

const std::string kScene = std::string(VOIDSPAN_SOURCE_DIR) + "/tests/unit/cli/data/every_field_scene.json";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Json& scene_doc() {
  static const Json doc = load_json_file(kScene);
  return doc;
}

const SceneConfig& scene() {
  static const SceneConfig cfg = read_scene_config(scene_doc(), kScene);
  return cfg;
}

struct RuleCase {
  std::string name;     ///< test name
  std::string pointer;  ///< where the problem must be reported
  std::function<void(SceneDef&)> cxx;
  std::vector<std::pair<std::string, Json>> json;  ///< the same mistake in the config; empty: JSON cannot make it
};

/// Whether `text` has the line "  <line>" (the layout of every error list).
bool has_line(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l == "  " + line) return true;
  return false;
}

std::string all_lines(const std::vector<dem::FieldProblem>& problems) {
  std::string s;
  for (const auto& p : problems) s += p.pointer + ": " + p.message + "\n";
  return s;
}

/// stderr of `voidspan check FILE` and its exit code.
std::pair<int, std::string> run_check(const fs::path& config) {
  const fs::path err = config.string() + ".stderr";
  const std::string cmd = std::string("\"") + VOIDSPAN_EXE + "\" check \"" + config.string() + "\" >/dev/null 2>\"" +
                          err.string() + "\"";
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

void PrintTo(const RuleCase& c, std::ostream* os) { *os << c.name; }

class SceneRule : public ::testing::TestWithParam<RuleCase> {};

TEST(SceneRuleTable, TheSceneWithEveryFieldIsValidAndChecks) {
  ASSERT_TRUE(dem::scene_problems(scene().def).empty()) << all_lines(dem::scene_problems(scene().def));
  const auto [code, err] = run_check(kScene);
  EXPECT_EQ(code, 0) << err;
}

TEST_P(SceneRule, SameMessageFromCxxAndFromTheConfig) {
  const RuleCase& c = GetParam();
  SceneDef def = scene().def;
  c.cxx(def);
  const auto problems = dem::scene_problems(def);
  const auto it = std::find_if(problems.begin(), problems.end(), [&](const auto& p) { return p.pointer == c.pointer; });
  ASSERT_NE(it, problems.end()) << "no problem at " << c.pointer << ":\n" << all_lines(problems);
  const std::string line = c.pointer + ": " + it->message;
  EXPECT_TRUE(scene().resolved.contains(Json::json_pointer(c.pointer)))
      << c.pointer << " is not a field of the resolved config: " << line;
  try {
    dem::validate_scene(def);
    ADD_FAILURE() << "validate_scene accepted: " << line;
  } catch (const dem::SceneError& e) {
    EXPECT_TRUE(has_line(e.what(), line)) << e.what();
  }
  if (c.json.empty()) return;

  Json doc = scene_doc();
  // The copy lives in a scratch folder: its particle file path must not be relative.
  doc["sources"][3]["path"] = scene().resolved["sources"][3]["path"];
  for (const auto& [pointer, value] : c.json) doc[Json::json_pointer(pointer)] = value;
  try {
    read_scene_config(doc, kScene);
    ADD_FAILURE() << "the reader accepted the config of: " << line;
  } catch (const InputError& e) {
    EXPECT_TRUE(has_line(e.what(), line)) << e.what();
  }
  const fs::path dir = fs::temp_directory_path() / "voidspan_scene_rules";
  fs::create_directories(dir);
  const fs::path file = dir / (c.name + ".json");
  std::ofstream(file) << doc.dump(2);
  const auto [code, err] = run_check(file);
  EXPECT_EQ(code, 2) << err;
  EXPECT_TRUE(has_line(err, line)) << err;
}

std::vector<RuleCase> cases() {
  using J = Json;
  return {
      {"no_material", "/materials", [](SceneDef& d) { d.materials.clear(); }, {{"/materials", J::array()}}},
      {"duplicate_material", "/materials/1/name", [](SceneDef& d) { d.materials[1].name = "sand"; },
       {{"/materials/1/name", "sand"}}},
      {"density", "/materials/0/density_kg_per_m3", [](SceneDef& d) { d.materials[0].density_kg_per_m3 = -1; },
       {{"/materials/0/density_kg_per_m3", -1}}},
      {"density_not_set", "/materials/0/density_kg_per_m3",
       [](SceneDef& d) { d.materials[0].density_kg_per_m3 = kNaN; }, {}},
      {"normal_stiffness", "/materials/0/normal_stiffness_N_per_m",
       [](SceneDef& d) { d.materials[0].normal_stiffness_N_per_m = 0; }, {{"/materials/0/normal_stiffness_N_per_m", 0}}},
      {"tangential_stiffness", "/materials/0/tangential_stiffness_N_per_m",
       [](SceneDef& d) { d.materials[0].tangential_stiffness_N_per_m = -1; },
       {{"/materials/0/tangential_stiffness_N_per_m", -1}}},
      {"friction", "/materials/0/friction_coefficient", [](SceneDef& d) { d.materials[0].friction_coefficient = -0.5; },
       {{"/materials/0/friction_coefficient", -0.5}}},
      {"normal_ratio", "/materials/0/viscous_damping/normal_ratio", [](SceneDef& d) { d.materials[0].viscous.normal = 1; },
       {{"/materials/0/viscous_damping/normal_ratio", 1}}},
      {"tangential_ratio", "/materials/0/viscous_damping/tangential_ratio",
       [](SceneDef& d) { d.materials[0].viscous.tangential = -0.1; },
       {{"/materials/0/viscous_damping/tangential_ratio", -0.1}}},
      {"restitution", "/materials/1/viscous_damping/restitution_coefficient",
       [](SceneDef& d) { d.materials[1].viscous.normal = 0; },
       {{"/materials/1/viscous_damping/restitution_coefficient", 0}}},
      {"normal_rate", "/materials/2/viscous_damping/normal_rate_per_s",
       [](SceneDef& d) { d.materials[2].viscous.normal = -1; }, {{"/materials/2/viscous_damping/normal_rate_per_s", -1}}},
      {"tangential_rate", "/materials/2/viscous_damping/tangential_rate_per_s",
       [](SceneDef& d) { d.materials[2].viscous.tangential = -1; },
       {{"/materials/2/viscous_damping/tangential_rate_per_s", -1}}},

      {"source_material", "/sources/0/material", [](SceneDef& d) { d.sources[0].material = "sandd"; },
       {{"/sources/0/material", "sandd"}}},
      {"no_items", "/sources/0/items", [](SceneDef& d) { d.sources[0].items.clear(); }, {{"/sources/0/items", J::array()}}},
      {"item_position_not_set", "/sources/0/items/0/position_m",
       [](SceneDef& d) { d.sources[0].items[0].position = dem::kNotSet3; }, {}},
      {"item_diameter", "/sources/0/items/0/diameter_m", [](SceneDef& d) { d.sources[0].items[0].diameter_m = 0; },
       {{"/sources/0/items/0/diameter_m", 0}}},
      {"item_velocity", "/sources/0/items/0/velocity_m_per_s/1",
       [](SceneDef& d) { d.sources[0].items[0].velocity[1] = kInf; }, {}},
      {"item_spin", "/sources/0/items/0/angular_velocity_rad_per_s/0",
       [](SceneDef& d) { d.sources[0].items[0].angular_velocity[0] = kNaN; }, {}},
      {"item_axis", "/sources/0/items/0/axis", [](SceneDef& d) { d.sources[0].items[0].axis = {0, 0, 0}; },
       {{"/sources/0/items/0/axis", J::array({0, 0, 0})}}},
      {"cloud_count", "/sources/1/count", [](SceneDef& d) { d.sources[1].count = 0; }, {{"/sources/1/count", 0}}},
      {"cloud_too_dense", "/sources/1/count", [](SceneDef& d) { d.sources[1].count = 100000; },
       {{"/sources/1/count", 100000}}},
      {"cloud_diameter_min", "/sources/1/diameter_min_m", [](SceneDef& d) { d.sources[1].diameter_min_m = -0.01; },
       {{"/sources/1/diameter_min_m", -0.01}}},
      {"cloud_diameter_max", "/sources/1/diameter_max_m", [](SceneDef& d) { d.sources[1].diameter_max_m = 0.005; },
       {{"/sources/1/diameter_max_m", 0.005}}},
      {"cloud_attempts", "/sources/1/max_attempts_per_particle",
       [](SceneDef& d) { d.sources[1].max_attempts_per_particle = 0; }, {{"/sources/1/max_attempts_per_particle", 0}}},
      {"cloud_box", "/sources/1/box_max_m/2", [](SceneDef& d) { d.sources[1].box_max[2] = 0.05; },
       {{"/sources/1/box_max_m/2", 0.05}}},
      {"cloud_box_not_finite", "/sources/1/box_min_m/0", [](SceneDef& d) { d.sources[1].box_min[0] = -kInf; }, {}},
      {"no_members", "/sources/1/cluster_shape/offsets_D",
       [](SceneDef& d) {
         d.sources[1].cluster_shape.offsets.clear();
         d.sources[1].cluster_shape.radii.clear();
       },
       {{"/sources/1/cluster_shape/offsets_D", J::array()}, {"/sources/1/cluster_shape/radii_D", J::array()}}},
      {"radius_per_offset", "/sources/1/cluster_shape/radii_D",
       [](SceneDef& d) { d.sources[1].cluster_shape.radii.pop_back(); },
       {{"/sources/1/cluster_shape/radii_D", J::array({0.5})}}},
      {"member_radius", "/sources/1/cluster_shape/radii_D/0", [](SceneDef& d) { d.sources[1].cluster_shape.radii[0] = -0.5; },
       {{"/sources/1/cluster_shape/radii_D/0", -0.5}}},
      {"member_offset", "/sources/1/cluster_shape/offsets_D/1/2",
       [](SceneDef& d) { d.sources[1].cluster_shape.offsets[1][2] = kNaN; }, {}},
      {"lattice_origin", "/sources/2/origin_m", [](SceneDef& d) { d.sources[2].origin = dem::kNotSet3; }, {}},
      {"lattice_counts", "/sources/2/counts/1", [](SceneDef& d) { d.sources[2].counts[1] = 0; },
       {{"/sources/2/counts/1", 0}}},
      {"lattice_spacing", "/sources/2/spacing_m", [](SceneDef& d) { d.sources[2].spacing_m = 0.005; },
       {{"/sources/2/spacing_m", 0.005}}},
      {"lattice_diameter", "/sources/2/diameter_m", [](SceneDef& d) { d.sources[2].diameter_m = 0; },
       {{"/sources/2/diameter_m", 0}}},
      {"lattice_attempts", "/sources/2/max_attempts_per_particle",
       [](SceneDef& d) { d.sources[2].max_attempts_per_particle = 0; }, {{"/sources/2/max_attempts_per_particle", 0}}},
      {"file_path", "/sources/3/path", [](SceneDef& d) { d.sources[3].path.clear(); }, {{"/sources/3/path", ""}}},

      {"duplicate_wall", "/walls/1/name", [](SceneDef& d) { d.walls[1].name = "floor"; }, {{"/walls/1/name", "floor"}}},
      {"wall_material", "/walls/1/material", [](SceneDef& d) { d.walls[1].material = "sandd"; },
       {{"/walls/1/material", "sandd"}}},
      {"wall_velocity", "/walls/0/velocity_m_per_s/0", [](SceneDef& d) { d.walls[0].velocity_m_per_s[0] = kInf; }, {}},
      {"wall_point", "/walls/0/point_m", [](SceneDef& d) { d.walls[0].point = dem::kNotSet3; }, {}},
      {"wall_normal", "/walls/0/normal", [](SceneDef& d) { d.walls[0].normal = {0, 0, 0}; },
       {{"/walls/0/normal", J::array({0, 0, 0})}}},
      {"wall_box", "/walls/1/max_m/2", [](SceneDef& d) { d.walls[1].box_max[2] = -1; }, {{"/walls/1/max_m/2", -1}}},

      {"gravity", "/gravity_m_per_s2/2", [](SceneDef& d) { d.gravity_m_per_s2[2] = kNaN; }, {}},
      {"dt", "/time_step/dt_s", [](SceneDef& d) { d.time_step.dt_s = -1e-6; }, {{"/time_step/dt_s", -1e-6}}},
      {"safety_factor", "/time_step/safety_factor", [](SceneDef& d) { d.time_step.safety_factor = 0; },
       {{"/time_step/safety_factor", 0}}},
      {"local_alpha", "/damping/local_alpha", [](SceneDef& d) { d.damping.local_alpha = 1; }, {{"/damping/local_alpha", 1}}},
      {"two_criteria", "/run", [](SceneDef& d) { d.run.time_s = 1.0; }, {{"/run/time_s", 1.0}}},
      {"run_steps", "/run/steps", [](SceneDef& d) { d.run.steps = -1; }, {{"/run/steps", -1}}},
      {"run_time", "/run/time_s",
       [](SceneDef& d) {
         d.run.steps.reset();
         d.run.time_s = -1.0;
       },
       {{"/run", J{{"time_s", -1.0}}}}},
      {"run_ratio", "/run/unbalanced_force_ratio",
       [](SceneDef& d) {
         d.run.steps.reset();
         d.run.unbalanced_force_ratio = 1.0;
       },
       {{"/run", J{{"unbalanced_force_ratio", 1.0}}}}},
      {"run_max_steps", "/run/max_steps", [](SceneDef& d) { d.run.max_steps = 0; }, {{"/run/max_steps", 0}}},
      {"threads", "/threads", [](SceneDef& d) { d.threads = 0; }, {{"/threads", 0}}},
      {"domain", "/domain/max_m/0", [](SceneDef& d) { (*d.domain.max)[0] = -0.2; }, {{"/domain/max_m/0", -0.2}}},
      {"skin", "/neighbors/skin_m", [](SceneDef& d) { d.neighbors.skin_m = -1; }, {{"/neighbors/skin_m", -1}}},
      {"sort", "/neighbors/sort_every_rebuilds", [](SceneDef& d) { d.neighbors.sort_every_rebuilds = -1; },
       {{"/neighbors/sort_every_rebuilds", -1}}},
      {"inner_skin", "/neighbors/inner_skin_fraction", [](SceneDef& d) { d.neighbors.inner_skin_fraction = 2; },
       {{"/neighbors/inner_skin_fraction", 2}}},
      {"vtu_every", "/output/vtu_every_steps", [](SceneDef& d) { d.output.vtu_every_steps = -1; },
       {{"/output/vtu_every_steps", -1}}},
      {"csv_every", "/output/csv_every_steps", [](SceneDef& d) { d.output.csv_every_steps = -1; },
       {{"/output/csv_every_steps", -1}}},
      {"checkpoint_every", "/output/checkpoint_every_steps", [](SceneDef& d) { d.output.checkpoint_every_steps = -1; },
       {{"/output/checkpoint_every_steps", -1}}},
      {"restart_path", "/restart_from", [](SceneDef& d) { d.restart_from = ""; }, {{"/restart_from", ""}}},
  };
}

INSTANTIATE_TEST_SUITE_P(EveryRule, SceneRule, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<RuleCase>& info) { return info.param.name; });

// The message the issue asks for, word for word, from a SceneDef built in C++.
TEST(SceneRuleTable, AnUnknownWallMaterialIsNamedWithASuggestion) {
  SceneDef def = scene().def;
  def.walls[1].material = "sandd";
  try {
    dem::validate_scene(def);
    FAIL() << "an unknown wall material was accepted";
  } catch (const dem::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/walls/1/material: unknown material \"sandd\" (did you mean \"sand\"?)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace voidspan::cli
