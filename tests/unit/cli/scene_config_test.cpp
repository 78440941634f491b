// The scene config reader (cli/scene_config.h): defaults in the resolved config and in
// SceneDef, enum mappings, every error collected with its JSON pointer, and file paths
// resolved against the scene file's directory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "calibrate_config.h"
#include "compare_config.h"
#include "design_config.h"
#include "scene_config.h"
#include "triaxial_config.h"

namespace voidspan::cli {
namespace {

namespace fs = std::filesystem;
using dem::Vec3d;

Json parse(const std::string& text) { return parse_json_text(text, "test.json"); }

/// The smallest scene the reader accepts: one material, one explicit sphere, a run length.
constexpr const char* kMinimal = R"({
  "kind": "scene",
  "materials": [{"name": "sand", "density_kg_per_m3": 2650, "normal_stiffness_N_per_m": 1e5,
                 "tangential_stiffness_N_per_m": 5e4, "friction_coefficient": 0.5}],
  "sources": [{"kind": "list", "items": [{"position_m": [0, 0, 0.011], "diameter_m": 0.02}]}],
  "run": {"steps": 10}
})";

Json minimal() { return parse(kMinimal); }

/// The error lines ("<pointer>: <message>") of the InputError thrown for `doc`; empty
/// when the scene is accepted.
std::vector<std::string> error_lines(const Json& doc, const std::string& source = "test.json") {
  try {
    read_scene_config(doc, source);
  } catch (const InputError& e) {
    std::vector<std::string> lines;
    std::istringstream in(e.what());
    std::string line;
    std::getline(in, line);  // "<source>: N errors"
    while (std::getline(in, line))
      if (line.rfind("  ", 0) == 0) lines.push_back(line.substr(2));
    return lines;
  }
  return {};
}

/// The one error line whose pointer is exactly `pointer` ("" when there is none or several).
std::string error_at(const std::vector<std::string>& lines, const std::string& pointer) {
  std::string found;
  int n = 0;
  for (const auto& l : lines)
    if (l.rfind(pointer + ": ", 0) == 0) found = l, ++n;
  return n == 1 ? found : std::string();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + '\n';
  return s;
}

/// Success when, for every (pointer, text), the one error line at the pointer holds the
/// text; else a failure naming the first that does not, with every line.
::testing::AssertionResult errors_hold(const std::vector<std::string>& lines,
                                       std::initializer_list<std::pair<std::string, std::string>> expected) {
  for (const auto& [pointer, text] : expected)
    if (error_at(lines, pointer).find(text) == std::string::npos)
      return ::testing::AssertionFailure() << "no one line at " << pointer << " holds \"" << text << "\" in:\n"
                                           << joined(lines);
  return ::testing::AssertionSuccess();
}

TEST(SceneConfig, MinimalSceneResolvesWithTheDocumentedDefaults) {
  const SceneConfig cfg = read_scene_config(minimal(), "test.json");
  const Json& r = cfg.resolved;
  EXPECT_EQ(r["kind"], "scene");
  EXPECT_EQ(r["threads"], 1);
  EXPECT_TRUE(r["restart_from"].is_null());
  EXPECT_EQ(r["gravity_m_per_s2"], Json::array({0.0, 0.0, -9.81}));
  EXPECT_EQ(r["walls"], Json::array());

  const Json& m = r["materials"][0];
  EXPECT_EQ(m["viscous_damping"]["mode"], "none");

  const Json& s = r["sources"][0];
  EXPECT_EQ(s["material"], "sand") << "the first material is the default";
  EXPECT_EQ(s["mobility"], "free");
  EXPECT_EQ(s["shape"], "sphere");
  const Json& item = s["items"][0];
  EXPECT_EQ(item["velocity_m_per_s"], Json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(item["angular_velocity_rad_per_s"], Json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(item["axis"], Json::array({0.0, 0.0, 1.0}));

  EXPECT_TRUE(r["time_step"]["dt_s"].is_null());
  EXPECT_EQ(r["time_step"]["safety_factor"], 0.2);
  EXPECT_EQ(r["damping"]["local_alpha"], 0.0);
  EXPECT_EQ(r["run"]["steps"], 10);
  EXPECT_TRUE(r["run"]["time_s"].is_null());
  EXPECT_TRUE(r["run"]["unbalanced_force_ratio"].is_null());
  EXPECT_EQ(r["run"]["max_steps"], 10'000'000);
  EXPECT_TRUE(r["domain"]["min_m"].is_null());
  EXPECT_TRUE(r["domain"]["max_m"].is_null());
  EXPECT_EQ(r["domain"]["leave_policy"], "error");
  EXPECT_EQ(r["neighbors"]["skin_m"], 0.0);
  EXPECT_EQ(r["neighbors"]["sort_every_rebuilds"], 50);
  EXPECT_EQ(r["output"]["directory"], "");
  EXPECT_EQ(r["output"]["vtu_every_steps"], 0);
  EXPECT_EQ(r["output"]["csv_every_steps"], 0);
  EXPECT_EQ(r["output"]["checkpoint_every_steps"], 0);
  EXPECT_EQ(r["output"]["contacts_in_vtu"], true);
  EXPECT_EQ(r["output"]["energy_ledger"], true);
}

TEST(SceneConfig, MinimalSceneFillsSceneDefInSI) {
  const dem::SceneDef def = read_scene_config(minimal(), "test.json").def;
  ASSERT_EQ(def.materials.size(), 1u);
  const dem::MaterialDef& m = def.materials[0];
  EXPECT_EQ(m.name, "sand");
  EXPECT_EQ(m.density_kg_per_m3, 2650.0);
  EXPECT_EQ(m.normal_stiffness_N_per_m, 1e5);
  EXPECT_EQ(m.tangential_stiffness_N_per_m, 5e4);
  EXPECT_EQ(m.friction_coefficient, 0.5);
  EXPECT_EQ(m.viscous.mode, dem::ViscousDampingDef::Mode::none);

  ASSERT_EQ(def.sources.size(), 1u);
  const dem::ParticleSourceDef& s = def.sources[0];
  EXPECT_EQ(s.kind, dem::ParticleSourceDef::Kind::list);
  EXPECT_EQ(s.material, "sand");
  EXPECT_EQ(s.mobility, dem::Mobility::free);
  EXPECT_FALSE(s.clusters);
  ASSERT_EQ(s.items.size(), 1u);
  EXPECT_EQ(s.items[0].position, (Vec3d{0, 0, 0.011}));
  EXPECT_EQ(s.items[0].diameter_m, 0.02);

  EXPECT_TRUE(def.walls.empty());
  EXPECT_EQ(def.gravity_m_per_s2, (Vec3d{0, 0, -9.81}));
  EXPECT_FALSE(def.time_step.dt_s.has_value());
  EXPECT_EQ(def.time_step.safety_factor, 0.2);
  EXPECT_EQ(def.damping.local_alpha, 0.0);
  ASSERT_TRUE(def.run.steps.has_value());
  EXPECT_EQ(*def.run.steps, 10);
  EXPECT_FALSE(def.run.time_s.has_value());
  EXPECT_FALSE(def.run.unbalanced_force_ratio.has_value());
  EXPECT_EQ(def.run.max_steps, 10'000'000);
  EXPECT_EQ(def.threads, 1);
  EXPECT_FALSE(def.domain.min.has_value());
  EXPECT_FALSE(def.domain.max.has_value());
  EXPECT_EQ(def.domain.leave_policy, dem::DomainDef::LeavePolicy::error);
  EXPECT_EQ(def.neighbors.skin_m, 0.0);
  EXPECT_EQ(def.neighbors.sort_every_rebuilds, 50);
  EXPECT_TRUE(def.output.directory.empty()) << "no directory: simulate picks one";
  EXPECT_EQ(def.output.vtu_every_steps, 0);
  EXPECT_EQ(def.output.csv_every_steps, 0);
  EXPECT_EQ(def.output.checkpoint_every_steps, 0);
  EXPECT_TRUE(def.output.contacts_in_vtu);
  EXPECT_TRUE(def.output.energy_ledger);
  EXPECT_FALSE(def.restart_from.has_value());
  Json off = minimal();
  off["output"] = {{"energy_ledger", false}};
  EXPECT_FALSE(read_scene_config(off, "test.json").def.output.energy_ledger);
}

TEST(SceneConfig, ValuesAreTakenAsSIWithoutConversion) {
  // Every scene key is already SI (the unit is in the name): the reader must pass the
  // numbers through unchanged, not scale them like the design reader's kN or degrees.
  Json doc = minimal();
  doc["materials"][0]["density_kg_per_m3"] = 1234.5;
  doc["materials"][0]["normal_stiffness_N_per_m"] = 3.25e6;
  doc["gravity_m_per_s2"] = {0.5, 0, -1.62};
  doc["time_step"] = {{"dt_s", 2.5e-6}};
  doc["neighbors"] = {{"skin_m", 0.004}};
  doc["run"] = {{"time_s", 0.75}};
  doc["sources"][0]["items"][0]["velocity_m_per_s"] = {0, 0, -0.1};
  doc["sources"][0]["items"][0]["angular_velocity_rad_per_s"] = {3.0, 0, 0};
  const dem::SceneDef def = read_scene_config(doc, "t").def;
  EXPECT_EQ(def.materials[0].density_kg_per_m3, 1234.5);
  EXPECT_EQ(def.materials[0].normal_stiffness_N_per_m, 3.25e6);
  EXPECT_EQ(def.gravity_m_per_s2, (Vec3d{0.5, 0, -1.62}));
  ASSERT_TRUE(def.time_step.dt_s.has_value());
  EXPECT_EQ(*def.time_step.dt_s, 2.5e-6);
  EXPECT_EQ(def.neighbors.skin_m, 0.004);
  ASSERT_TRUE(def.run.time_s.has_value());
  EXPECT_EQ(*def.run.time_s, 0.75);
  EXPECT_FALSE(def.run.steps.has_value());
  EXPECT_EQ(def.sources[0].items[0].velocity, (Vec3d{0, 0, -0.1}));
  EXPECT_EQ(def.sources[0].items[0].angular_velocity, (Vec3d{3.0, 0, 0}));
}

TEST(SceneConfig, PlaneNormalIsNormalisedInDefAndResolved) {
  Json doc = minimal();
  doc["walls"] = Json::parse(R"([{"kind": "plane", "point_m": [0, 0, 0], "normal": [0, 3, 4]}])");
  const SceneConfig cfg = read_scene_config(doc, "t");
  ASSERT_EQ(cfg.def.walls.size(), 1u);
  const dem::WallDef& w = cfg.def.walls[0];
  EXPECT_EQ(w.kind, dem::WallDef::Kind::plane);
  EXPECT_EQ(w.name, "wall0") << "unnamed walls are called wall<index>";
  EXPECT_EQ(w.material, "sand");
  EXPECT_NEAR(w.normal[0], 0.0, 1e-15);
  EXPECT_NEAR(w.normal[1], 0.6, 1e-15);
  EXPECT_NEAR(w.normal[2], 0.8, 1e-15);
  EXPECT_NEAR(cfg.resolved["walls"][0]["normal"][1].get<double>(), 0.6, 1e-15);
  EXPECT_EQ(cfg.resolved["walls"][0]["velocity_m_per_s"], Json::array({0.0, 0.0, 0.0}));
}

TEST(SceneConfig, ViscousDampingModesMapToTheirFields) {
  using Mode = dem::ViscousDampingDef::Mode;
  Json doc = minimal();
  auto viscous = [&](const char* json) {
    doc["materials"][0]["viscous_damping"] = Json::parse(json);
    return read_scene_config(doc, "t").def.materials[0].viscous;
  };
  dem::ViscousDampingDef v = viscous(R"({"mode": "ratio", "normal_ratio": 0.3, "tangential_ratio": 0.1})");
  EXPECT_EQ(v.mode, Mode::ratio);
  EXPECT_EQ(v.normal, 0.3);
  EXPECT_EQ(v.tangential, 0.1);
  v = viscous(R"({"mode": "ratio", "normal_ratio": 0.3})");
  EXPECT_EQ(v.tangential, 0.3) << "tangential_ratio defaults to normal_ratio";
  v = viscous(R"({"mode": "restitution", "restitution_coefficient": 0.5})");
  EXPECT_EQ(v.mode, Mode::restitution);
  EXPECT_EQ(v.normal, 0.5) << "the engine converts e to zeta, the reader keeps e";
  v = viscous(R"({"mode": "rate", "normal_rate_per_s": 2770, "tangential_rate_per_s": 1385})");
  EXPECT_EQ(v.mode, Mode::rate);
  EXPECT_EQ(v.normal, 2770.0);
  EXPECT_EQ(v.tangential, 1385.0);
  v = viscous(R"({"mode": "none"})");
  EXPECT_EQ(v.mode, Mode::none);

  // Keys of another mode are unknown keys, and every mode checks its range.
  doc["materials"][0]["viscous_damping"] = Json::parse(R"({"mode": "rate", "normal_ratio": 0.3})");
  auto lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/materials/0/viscous_damping/normal_ratio", "unknown key"},
                                  {"/materials/0/viscous_damping/normal_rate_per_s", "is required"}}));
  doc["materials"][0]["viscous_damping"] = Json::parse(R"({"mode": "ratio", "normal_ratio": 1})");
  lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/materials/0/viscous_damping/normal_ratio", "must be in [0, 1), got 1"}}));
  doc["materials"][0]["viscous_damping"] = Json::parse(R"({"mode": "restitution", "restitution_coefficient": 0})");
  lines = error_lines(doc);
  EXPECT_TRUE(
      errors_hold(lines, {{"/materials/0/viscous_damping/restitution_coefficient", "must be in (0, 1], got 0"}}));
}

TEST(SceneConfig, SourceWallAndDomainChoicesMapToEnums) {
  Json doc = parse(R"({
    "kind": "scene",
    "materials": [{"name": "a", "density_kg_per_m3": 2650, "normal_stiffness_N_per_m": 1e5,
                   "tangential_stiffness_N_per_m": 5e4, "friction_coefficient": 0.5},
                  {"name": "b", "density_kg_per_m3": 1000, "normal_stiffness_N_per_m": 2e5,
                   "tangential_stiffness_N_per_m": 0, "friction_coefficient": 0}],
    "sources": [
      {"kind": "lattice", "material": "b", "mobility": "fixed", "origin_m": [0, 0, 0],
       "counts": [2, 3, 1], "spacing_m": 0.03, "diameter_m": 0.02},
      {"kind": "random_cloud", "mobility": "no_rotation", "shape": "cluster", "seed": 5, "count": 4,
       "box_min_m": [0, 0, 0.1], "box_max_m": [0.2, 0.2, 0.3], "diameter_min_m": 0.01},
      {"kind": "list", "mobility": "vertical_only", "items": [{"position_m": [0, 0, 0.5], "diameter_m": 0.02}]}
    ],
    "walls": [{"kind": "box", "name": "bin", "material": "b", "min_m": [-1, -1, -1], "max_m": [1, 1, 2],
               "velocity_m_per_s": [0, 0, 0.01]}],
    "domain": {"min_m": [-2, -2, -2], "max_m": [2, 2, 3], "leave_policy": "remove"},
    "run": {"unbalanced_force_ratio": 0.01, "max_steps": 5000}
  })");
  const SceneConfig cfg = read_scene_config(doc, "t");
  const dem::SceneDef& def = cfg.def;
  using Kind = dem::ParticleSourceDef::Kind;
  ASSERT_EQ(def.sources.size(), 3u);
  EXPECT_EQ(def.sources[0].kind, Kind::lattice);
  EXPECT_EQ(def.sources[0].material, "b");
  EXPECT_EQ(def.sources[0].mobility, dem::Mobility::fixed);
  EXPECT_EQ(def.sources[0].counts, (std::array<int, 3>{2, 3, 1}));
  EXPECT_EQ(def.sources[0].spacing_m, 0.03);

  EXPECT_EQ(def.sources[1].kind, Kind::random_cloud);
  EXPECT_EQ(def.sources[1].material, "a");
  EXPECT_EQ(def.sources[1].mobility, dem::Mobility::no_rotation);
  EXPECT_TRUE(def.sources[1].clusters);
  EXPECT_EQ(def.sources[1].seed, 5u);
  EXPECT_EQ(def.sources[1].count, 4);
  EXPECT_EQ(def.sources[1].diameter_max_m, 0.01) << "diameter_max_m defaults to diameter_min_m";
  EXPECT_EQ(def.sources[1].max_attempts_per_particle, 1000);
  const dem::ClusterShapeDef default_shape;
  EXPECT_EQ(def.sources[1].cluster_shape.offsets, default_shape.offsets);
  EXPECT_EQ(def.sources[1].cluster_shape.radii, default_shape.radii);
  EXPECT_EQ(cfg.resolved["sources"][1]["cluster_shape"]["radii_D"], Json::array({0.5, 0.5}));

  EXPECT_EQ(def.sources[2].kind, Kind::list);
  EXPECT_EQ(def.sources[2].mobility, dem::Mobility::vertical_only);

  ASSERT_EQ(def.walls.size(), 1u);
  EXPECT_EQ(def.walls[0].kind, dem::WallDef::Kind::box);
  EXPECT_EQ(def.walls[0].name, "bin");
  EXPECT_EQ(def.walls[0].material, "b");
  EXPECT_EQ(def.walls[0].box_min, (Vec3d{-1, -1, -1}));
  EXPECT_EQ(def.walls[0].box_max, (Vec3d{1, 1, 2}));
  EXPECT_EQ(def.walls[0].velocity_m_per_s, (Vec3d{0, 0, 0.01}));

  ASSERT_TRUE(def.domain.min && def.domain.max);
  EXPECT_EQ(*def.domain.max, (Vec3d{2, 2, 3}));
  EXPECT_EQ(def.domain.leave_policy, dem::DomainDef::LeavePolicy::remove);
  doc["domain"]["leave_policy"] = "warn";
  EXPECT_EQ(read_scene_config(doc, "t").def.domain.leave_policy, dem::DomainDef::LeavePolicy::warn);

  ASSERT_TRUE(def.run.unbalanced_force_ratio.has_value());
  EXPECT_EQ(*def.run.unbalanced_force_ratio, 0.01);
  EXPECT_EQ(def.run.max_steps, 5000);
  EXPECT_FALSE(def.run.steps || def.run.time_s);
}

TEST(SceneConfig, ExplicitClusterShapeIsRead) {
  Json doc = minimal();
  doc["sources"][0]["shape"] = "cluster";
  doc["sources"][0]["cluster_shape"] =
      Json::parse(R"({"offsets_D": [[0, 0, -0.3], [0, 0, 0], [0, 0, 0.3]], "radii_D": [0.4, 0.5, 0.4]})");
  const dem::ParticleSourceDef s = read_scene_config(doc, "t").def.sources[0];
  EXPECT_TRUE(s.clusters);
  ASSERT_EQ(s.cluster_shape.offsets.size(), 3u);
  EXPECT_EQ(s.cluster_shape.offsets[2], (Vec3d{0, 0, 0.3}));
  EXPECT_EQ(s.cluster_shape.radii, (std::vector<double>{0.4, 0.5, 0.4}));

  // cluster_shape without shape: cluster is an error, not silently ignored.
  doc["sources"][0].erase("shape");
  const auto lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/sources/0/cluster_shape", "only applies with \"shape\": \"cluster\""}}));
}

TEST(SceneConfig, RunNeedsExactlyOneCriterion) {
  Json doc = minimal();
  doc["run"] = {{"steps", 10}, {"time_s", 1.0}};
  auto lines = error_lines(doc);
  // More than one is the engine's rule (a C++ driver may give none), none the reader's.
  EXPECT_EQ(error_at(lines, "/run"), "/run: must give at most one run-length criterion, got 2 (\"steps\" and "
                                     "\"time_s\"); keep one (\"max_steps\" is only the guard of "
                                     "\"unbalanced_force_ratio\")")
      << joined(lines);
  doc["run"] = {{"max_steps", 10}};
  lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/run", "must give one run-length criterion"}, {"/run", "got none"}}));
  doc.erase("run");
  lines = error_lines(doc);
  EXPECT_NE(joined(lines).find("/run: is required (an object)\n"), std::string::npos) << joined(lines);
  doc["run"] = {{"steps", 2.5}};
  lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/run/steps", "whole number"}}));
  doc["run"] = {{"unbalanced_force_ratio", 1.0}};
  lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/run/unbalanced_force_ratio", "must be in (0, 1), got 1"}}));
}

TEST(SceneConfig, EveryErrorIsCollectedWithItsPointer) {
  Json doc = minimal();
  doc["time_step"] = {{"dt", 1e-5}};                              // unknown key, a typo of dt_s
  doc["materials"][0]["normal_stiffness_N_per_m"] = -1;            // negative stiffness
  doc["materials"][0]["friction_coefficient"] = -0.1;              // mu < 0
  doc["sources"][0]["items"][0]["diameter_m"] = 0;                 // zero diameter
  doc["walls"] = Json::parse(R"([{"kind": "box", "min_m": [1, 0, 0], "max_m": [0, 1, 1]}])");  // inverted box
  doc["sources"][0]["material"] = "snad";                          // unknown material name
  const auto lines = error_lines(doc);
  ASSERT_EQ(lines.size(), 6u) << joined(lines);
  EXPECT_EQ(error_at(lines, "/time_step/dt"), "/time_step/dt: unknown key (did you mean \"dt_s\"?)") << joined(lines);
  EXPECT_EQ(error_at(lines, "/materials/0/normal_stiffness_N_per_m"),
            "/materials/0/normal_stiffness_N_per_m: must be a finite number > 0 N/m, got -1")
      << joined(lines);
  EXPECT_EQ(error_at(lines, "/materials/0/friction_coefficient"),
            "/materials/0/friction_coefficient: must be a finite number >= 0, got -0.1")
      << joined(lines);
  EXPECT_EQ(error_at(lines, "/sources/0/items/0/diameter_m"),
            "/sources/0/items/0/diameter_m: must be a finite number > 0 m, got 0")
      << joined(lines);
  EXPECT_EQ(error_at(lines, "/walls/0/max_m/0"),
            "/walls/0/max_m/0: must be > 1 m, the value of /walls/0/min_m/0 (a box needs min < max on every axis), "
            "got 0 m; swap or correct the two corners")
      << joined(lines);
  EXPECT_EQ(error_at(lines, "/sources/0/material"), "/sources/0/material: unknown material \"snad\" (did you mean \"sand\"?)")
      << joined(lines);

  try {
    read_scene_config(doc, "scenes/broken.json");
    FAIL() << "an invalid scene was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("scenes/broken.json: 6 errors\n", 0), 0u) << e.what();
  }
}

TEST(SceneConfig, MoreRangeAndStructureErrors) {
  Json doc = minimal();
  doc["kind"] = "secne";
  doc["materials"].push_back(doc["materials"][0]);                 // duplicate name
  doc["sources"][0]["items"][0]["position_m"] = {0, 0};            // not 3 numbers
  doc["damping"] = {{"local_alpha", 1}};
  doc["domain"] = {{"min_m", {0, 0, 0}}};                          // max_m missing
  doc["gravity_m_per_s2"] = {0, 0, "down"};
  const auto lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/kind", "did you mean \"scene\"?"},
                                  {"/materials/1/name", "duplicate material name \"sand\""},
                                  {"/sources/0/items/0/position_m", "must be an array of 3 numbers in m"},
                                  {"/damping/local_alpha", "must be in [0, 1), got 1"},
                                  {"/domain", "give both \"min_m\" and \"max_m\""},
                                  {"/gravity_m_per_s2/2", "must be a number in m/s2"}}));
}

TEST(SceneConfig, ClusterLatticeOrientation) {
  Json doc = minimal();
  doc["sources"] = Json::parse(R"([
    {"kind": "lattice", "shape": "cluster", "orientation": "random", "seed": 9, "origin_m": [0, 0, 0],
     "counts": [2, 2, 2], "spacing_m": 0.025, "diameter_m": 0.02},
    {"kind": "lattice", "shape": "cluster", "origin_m": [1, 0, 0], "counts": [2, 2, 2], "spacing_m": 0.03,
     "diameter_m": 0.02}
  ])");
  const dem::SceneDef def = read_scene_config(doc, "t").def;
  ASSERT_EQ(def.sources.size(), 2u);
  EXPECT_TRUE(def.sources[0].random_orientation);
  EXPECT_EQ(def.sources[0].seed, 9u);
  EXPECT_FALSE(def.sources[1].random_orientation) << "aligned (axis along z) is the default";

  // Random axes only need one member diameter of spacing; aligned clusters need their
  // length; spheres have no orientation.
  doc["sources"] = Json::parse(R"([
    {"kind": "lattice", "shape": "cluster", "orientation": "random", "origin_m": [0, 0, 0],
     "counts": [2, 2, 2], "spacing_m": 0.019, "diameter_m": 0.02},
    {"kind": "lattice", "shape": "cluster", "orientation": "aligned", "origin_m": [0, 0, 0],
     "counts": [2, 2, 2], "spacing_m": 0.025, "diameter_m": 0.02},
    {"kind": "lattice", "orientation": "random", "origin_m": [0, 0, 0], "counts": [2, 2, 2],
     "spacing_m": 0.03, "diameter_m": 0.02}
  ])");
  const auto lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/sources/0/spacing_m", "largest member diameter"},
                                  {"/sources/1/spacing_m", "particle length"},
                                  {"/sources/2/orientation", "only applies with \"shape\": \"cluster\""}}));
}

TEST(SceneConfig, ImpossibleGeneratorRequestsAreInputErrors) {
  Json doc = minimal();
  doc["sources"] = Json::parse(R"([
    {"kind": "random_cloud", "count": 100000, "box_min_m": [0, 0, 0], "box_max_m": [0.1, 0.1, 0.1],
     "diameter_min_m": 0.02},
    {"kind": "lattice", "origin_m": [0, 0, 0], "counts": [2, 2, 2], "spacing_m": 0.01, "diameter_m": 0.02},
    {"kind": "random_cloud", "count": 10, "box_min_m": [0, 0, 0], "box_max_m": [1, 1, 1],
     "diameter_min_m": 0.02, "diameter_max_m": 0.01}
  ])");
  const auto lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/sources/0/count", "cannot be satisfied"},
                                  {"/sources/1/spacing_m", "lattice neighbours do not overlap"},
                                  {"/sources/2/diameter_max_m", "must be >= diameter_min_m"}}));
}

TEST(SceneConfig, EngineChecksFailAsInputErrorNamingTheSource) {
  Json doc = minimal();
  doc["time_step"] = {{"dt_s", 0.01}};  // far above sqrt(m/k) ~ 2e-4 s
  const SceneConfig cfg = read_scene_config(doc, "scene.json");  // the reader cannot know
  try {
    build_scene(cfg.def, "scene.json");
    FAIL() << "an unstable time step was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("scene.json: ", 0), 0u) << what;
    EXPECT_NE(what.find("/time_step/dt_s = 0.01 s is above the stable limit"), std::string::npos) << what;
  }
}

/// A scratch directory holding a scene folder, removed at the end of the test.
class SceneConfigPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / (std::string("voidspan_scene_paths_") + info->name() + "_" +
                                         std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenes" / "data");
    fs::create_directories(root_ / "packings");
    write(root_ / "scenes" / "data" / "one.txt", "# 1 1 1 1\n0.5 0.5 0.5 0.01\n");
    write(root_ / "packings" / "two.txt", "# 2 1 1 1\n0.2 0.5 0.5 0.01\n0.8 0.5 0.5 0.01\n");
    write(root_ / "state.checkpoint", "not a real checkpoint: the reader only checks that it exists");
  }
  void TearDown() override { fs::remove_all(root_); }

  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

  /// The minimal scene with its particles from `path`.
  static Json file_scene(const std::string& path) {
    Json doc = minimal();
    doc["sources"] = Json::array({{{"kind", "file"}, {"path", path}}});
    return doc;
  }

  std::string scene_file() const { return (root_ / "scenes" / "scene.json").string(); }
  std::string canonical(const fs::path& p) const { return fs::absolute(p).lexically_normal().string(); }

  fs::path root_;
};

TEST_F(SceneConfigPaths, RelativePathsResolveAgainstTheSceneDirectory) {
  Json doc = file_scene("data/one.txt");
  doc["sources"].push_back({{"kind", "file"}, {"path", "../packings/two.txt"}});
  doc["output"] = {{"directory", "out/run1"}};
  doc["restart_from"] = "../state.checkpoint";
  const SceneConfig cfg = read_scene_config(doc, scene_file());
  const std::string one = canonical(root_ / "scenes" / "data" / "one.txt");
  const std::string two = canonical(root_ / "packings" / "two.txt");
  ASSERT_EQ(cfg.def.sources.size(), 2u);
  EXPECT_EQ(cfg.def.sources[0].kind, dem::ParticleSourceDef::Kind::file);
  EXPECT_EQ(cfg.def.sources[0].path, one);
  EXPECT_EQ(cfg.def.sources[1].path, two) << "\"..\" is folded away";
  EXPECT_EQ(cfg.resolved["sources"][0]["path"], one);
  EXPECT_EQ(cfg.resolved["sources"][1]["path"], two);
  const std::string out = canonical(root_ / "scenes" / "out" / "run1");
  EXPECT_EQ(cfg.def.output.directory, out);
  EXPECT_EQ(cfg.resolved["output"]["directory"], out);
  ASSERT_TRUE(cfg.def.restart_from.has_value());
  EXPECT_EQ(*cfg.def.restart_from, canonical(root_ / "state.checkpoint"));
  EXPECT_EQ(cfg.resolved["restart_from"], canonical(root_ / "state.checkpoint"));
}

TEST_F(SceneConfigPaths, PathsDoNotResolveAgainstTheWorkingDirectory) {
  // From another working directory the same scene still finds its files.
  const fs::path before = fs::current_path();
  fs::current_path(root_ / "packings");
  SceneConfig cfg, relative;
  std::vector<std::string> lines;
  try {
    cfg = read_scene_config(file_scene("data/one.txt"), scene_file());
    lines = error_lines(file_scene("two.txt"), scene_file());  // exists in the cwd, not next to the scene
    fs::current_path(root_);
    relative = read_scene_config(file_scene("data/one.txt"), "scenes/scene.json");  // a relative scene path
  } catch (...) {
    fs::current_path(before);
    throw;
  }
  fs::current_path(before);
  EXPECT_EQ(cfg.def.sources[0].path, canonical(root_ / "scenes" / "data" / "one.txt"));
  EXPECT_EQ(relative.def.sources[0].path, canonical(root_ / "scenes" / "data" / "one.txt"))
      << "a relative scene path is taken from the working directory, then its files from the scene's";
  const std::string e = error_at(lines, "/sources/0/path");
  EXPECT_EQ(e.rfind("/sources/0/path: file not found: \"two.txt\"", 0), 0u) << joined(lines);
  EXPECT_NE(e.find(canonical(root_ / "scenes" / "two.txt")), std::string::npos) << e;
}

TEST_F(SceneConfigPaths, AbsolutePathsAreKept) {
  const std::string abs = canonical(root_ / "packings" / "two.txt");
  const SceneConfig cfg = read_scene_config(file_scene(abs), scene_file());
  EXPECT_EQ(cfg.def.sources[0].path, abs);
}

TEST_F(SceneConfigPaths, MissingFilesAndBadHeadersAreReportedAtTheirPointer) {
  write(root_ / "scenes" / "data" / "headless.txt", "0.5 0.5 0.5 0.01\n");
  Json doc = file_scene("data/missing.txt");
  doc["sources"].push_back({{"kind", "file"}, {"path", "data/headless.txt"}});
  doc["restart_from"] = "nowhere.checkpoint";
  const auto lines = error_lines(doc, scene_file());
  ASSERT_EQ(lines.size(), 2u) << joined(lines);
  EXPECT_TRUE(errors_hold(lines, {{"/sources/0/path", "file not found: \"data/missing.txt\""},
                                  {"/restart_from", "file not found: \"nowhere.checkpoint\""}}));
  // The file's contents, header included, are the engine's to check when it reads them.
  Json headless = file_scene("data/headless.txt");
  const SceneConfig cfg = read_scene_config(headless, scene_file());
  try {
    build_scene(cfg.def, scene_file());
    FAIL() << "a particle file without its header was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/sources/0/path: \""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 1 must be \"# N lx ly lz\""), std::string::npos) << e.what();
  }
}

TEST_F(SceneConfigPaths, RestartMayOmitTheSources) {
  Json doc = minimal();
  doc.erase("sources");
  EXPECT_TRUE(errors_hold(error_lines(doc, scene_file()), {{"/sources", "is required"}}));
  doc["restart_from"] = "../state.checkpoint";
  const SceneConfig cfg = read_scene_config(doc, scene_file());
  EXPECT_TRUE(cfg.def.sources.empty());
  EXPECT_EQ(cfg.resolved["sources"], Json::array());
}

/// An example that restarts from a checkpoint another example writes (absent in a
/// fresh clone) points at an existing placeholder instead: reading a scene only checks
/// that the file exists, the engine reads it.
Json load_example(const std::string& path) {
  Json doc = load_json_file(path);
  if (doc.contains("restart_from")) {
    const fs::path placeholder = fs::temp_directory_path() / "voidspan_example_restart_placeholder.bin";
    std::ofstream(placeholder).put('\n');
    doc["restart_from"] = placeholder.string();
  }
  return doc;
}

TEST(SceneConfig, BundledExampleScenesAreRead) {
  const std::string dir = std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/";
  for (const char* name : {"settle_small_scene.json", "clusters_small_scene.json", "bench_packed_10000.json",
                           "bench_clusters_settle.json"}) {
    SCOPED_TRACE(name);
    const std::string path = dir + name;
    const SceneConfig cfg = read_scene_config(load_json_file(path), path);
    EXPECT_FALSE(cfg.def.sources.empty());
    EXPECT_EQ(cfg.resolved["kind"], "scene");
  }
  // The cluster benchmark takes its particles from the settled checkpoint.
  const std::string clusters = dir + "bench_clusters_10000.json";
  const SceneConfig restart = read_scene_config(load_example(clusters), clusters);
  EXPECT_TRUE(restart.def.sources.empty());
  EXPECT_TRUE(restart.def.restart_from.has_value());
  const std::string packed = dir + "bench_packed_10000.json";
  const SceneConfig cfg = read_scene_config(load_json_file(packed), packed);
  EXPECT_EQ(cfg.def.sources[0].path,
            fs::path(std::string(VOIDSPAN_SOURCE_DIR) + "/data/packings/scene_packed_10000.txt").lexically_normal().string());
  ASSERT_TRUE(cfg.def.time_step.dt_s.has_value());
  EXPECT_EQ(*cfg.def.time_step.dt_s, 1e-5);
  EXPECT_EQ(cfg.def.materials[0].viscous.mode, dem::ViscousDampingDef::Mode::rate);
}

// null = absent for every optional key: the criteria a resolved config leaves null,
// an automatic domain, whole numbers and the version a resolved config carries.
TEST(SceneConfig, NullMeansAbsentForOptionalKeys) {
  Json doc = minimal();
  doc["voidspan_version"] = "0.0.0-some-other-build";
  doc["description"] = nullptr;
  doc["threads"] = nullptr;
  doc["walls"] = nullptr;
  doc["time_step"] = nullptr;
  doc["run"] = {{"steps", 10}, {"time_s", nullptr}, {"unbalanced_force_ratio", nullptr}, {"max_steps", nullptr}};
  doc["domain"] = {{"min_m", nullptr}, {"max_m", nullptr}, {"leave_policy", nullptr}};
  doc["neighbors"] = {{"sort_every_rebuilds", nullptr}};
  doc["output"] = {{"vtu_every_steps", nullptr}, {"csv_every_steps", nullptr},
                   {"checkpoint_every_steps", nullptr}, {"contacts_in_vtu", nullptr}, {"directory", nullptr}};
  doc["sources"][0]["material"] = nullptr;
  doc["sources"][0]["cluster_shape"] = nullptr;
  const auto lines = error_lines(doc);
  ASSERT_TRUE(lines.empty()) << joined(lines);
  const SceneConfig cfg = read_scene_config(doc, "test.json");
  EXPECT_EQ(cfg.def.threads, 1);
  ASSERT_TRUE(cfg.def.run.steps.has_value());
  EXPECT_EQ(*cfg.def.run.steps, 10);
  EXPECT_EQ(cfg.def.run.max_steps, 10'000'000);
  EXPECT_FALSE(cfg.def.domain.min.has_value());
  EXPECT_FALSE(cfg.def.domain.max.has_value());
  EXPECT_EQ(cfg.resolved["threads"], 1);
  EXPECT_EQ(cfg.resolved["run"]["max_steps"], 10'000'000);
  EXPECT_EQ(cfg.resolved["neighbors"]["sort_every_rebuilds"], 50);
  EXPECT_EQ(cfg.resolved["output"]["vtu_every_steps"], 0);
  EXPECT_EQ(cfg.resolved["output"]["contacts_in_vtu"], true);
  EXPECT_EQ(cfg.resolved["domain"]["leave_policy"], "error");
  EXPECT_EQ(cfg.resolved["sources"][0]["material"], "sand");
  EXPECT_TRUE(cfg.resolved["voidspan_version"].is_string());
  EXPECT_NE(cfg.resolved["voidspan_version"], "0.0.0-some-other-build") << "the value used is this build's";

  // A null count in a random cloud is still a missing count, not zero particles.
  Json cloud = minimal();
  cloud["sources"][0] = {{"kind", "random_cloud"}, {"count", nullptr}, {"seed", nullptr},
                         {"box_min_m", {0, 0, 0}}, {"box_max_m", {1, 1, 1}}, {"diameter_min_m", 0.01}};
  const auto cloud_lines = error_lines(cloud);
  EXPECT_TRUE(errors_hold(cloud_lines, {{"/sources/0/count", "is required"}}));
  // Only one of min_m/max_m given (the other null) is still an error.
  Json half = minimal();
  half["domain"] = {{"min_m", {-1, -1, -1}}, {"max_m", nullptr}};
  EXPECT_TRUE(errors_hold(error_lines(half), {{"/domain", "give both"}}));
}

TEST(SceneConfig, UnknownKeyListsEachAllowedKeyOnce) {
  Json doc = minimal();
  doc["zzzzzzzzzzzzzzzzzz"] = 1;
  const std::string line = error_at(error_lines(doc), "/zzzzzzzzzzzzzzzzzz");
  ASSERT_NE(line.find("allowed here: "), std::string::npos) << line;
  const std::string list = line.substr(line.find("allowed here: ") + 14);
  std::vector<std::string> keys;
  std::istringstream in(list);
  for (std::string k; std::getline(in, k, ',');) {
    if (!k.empty() && k[0] == ' ') k.erase(0, 1);
    EXPECT_EQ(std::count(keys.begin(), keys.end(), k), 0) << k << " listed twice in: " << list;
    keys.push_back(k);
  }
  EXPECT_NE(std::find(keys.begin(), keys.end(), "restart_from"), keys.end()) << list;
  EXPECT_NE(std::find(keys.begin(), keys.end(), "voidspan_version"), keys.end()) << list;
}

/// Every bundled example, by its "kind": the resolved config read back resolves to
/// itself, so a resolved_config.json (or `voidspan check` output) can be fed in again.
/// A kind this test has no reader for fails, so a new kind of example is not skipped.
TEST(SceneConfig, ResolvedConfigOfEveryExampleResolvesToItself) {
  const fs::path dir = fs::path(VOIDSPAN_SOURCE_DIR) / "data" / "examples";
  std::vector<fs::path> examples;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") examples.push_back(e.path());
  std::sort(examples.begin(), examples.end());
  ASSERT_GE(examples.size(), 10u);
  int scenes = 0;
  for (const auto& path : examples) {
    SCOPED_TRACE(path.string());
    const Json doc = load_example(path.string());
    const std::string kind = doc.value("kind", "");
    std::function<Json(const Json&)> resolve;
    if (kind == "scene") {
      ++scenes;
      resolve = [&](const Json& d) { return read_scene_config(d, path.string()).resolved; };
    } else if (kind == "design") {
      resolve = [&](const Json& d) { return read_design_config(d, path.string()).resolved; };
    } else if (kind == "triaxial") {
      resolve = [&](const Json& d) { return read_triaxial_config(d, path.string()).resolved; };
    } else if (kind == "calibration") {
      resolve = [&](const Json& d) { return read_calibrate_config(d, path.string()).resolved; };
    } else if (kind == "compare") {
      resolve = [&](const Json& d) { return read_compare_config(d, path.string()).resolved; };
    } else {
      ADD_FAILURE() << "no reader for kind \"" << kind << "\" in this test: add it";
      continue;
    }
    const Json first = resolve(doc);
    // Through text, as a file would go: number formatting must survive too.
    const Json again = parse_json_text(first.dump(2), path.string());
    Json second;
    try {
      second = resolve(again);
    } catch (const InputError& e) {
      FAIL() << e.what();
    }
    EXPECT_EQ(second, first) << "first:\n" << first.dump(2) << "\nsecond:\n" << second.dump(2);
  }
  EXPECT_GE(scenes, 4);
}

// The --steps override rewrites "run" with nulls for the unused criteria; that too reads back.
TEST(SceneConfig, StepsOverrideShapeOfRunReadsBack) {
  Json doc = minimal();
  doc["run"] = Json{{"steps", 20}, {"time_s", nullptr}, {"unbalanced_force_ratio", nullptr}, {"max_steps", 10'000'000}};
  const auto lines = error_lines(doc);
  EXPECT_TRUE(lines.empty()) << joined(lines);
}

}  // namespace
}  // namespace voidspan::cli

namespace voidspan::cli {
namespace {

// Issue 15, what the malformed-config test found in the scene reader: counts beyond 2^53
// (converting 1e300 to an integer is undefined behaviour), thread counts that crash
// OpenMP, attempts that turn the guard into a hang, positions where doubles no longer
// resolve a grain (and the engine's cell indices overflow), and a particle "file" that
// never ends a line.
TEST(SceneConfig, ExtremeValuesFoundByTheMalformedConfigTest) {
  Json doc = minimal();
  doc["threads"] = 1e5;
  doc["run"] = {{"steps", 3e31}};  // was converted to int64 although refused (fuzz_scene_config)
  doc["sources"] = Json::parse(R"([
    {"kind": "random_cloud", "count": 10, "seed": 1e19, "max_attempts_per_particle": 1e6,
     "box_min_m": [0, 0, 0], "box_max_m": [1e7, 1, 1], "diameter_min_m": 0.02},
    {"kind": "lattice", "origin_m": [1e19, 0, 0], "counts": [2, 2, 2], "spacing_m": 0.03, "diameter_m": 0.02},
    {"kind": "lattice", "origin_m": [0, 0, 0], "counts": [100, 2, 2], "spacing_m": 1e5, "diameter_m": 0.02},
    {"kind": "file", "path": "/dev/zero"}
  ])");
  const auto lines = error_lines(doc);
  EXPECT_TRUE(errors_hold(lines, {{"/threads", "must be a whole number in [1, 1024], got 1e+05"},
                                  {"/run/steps", "got 3e+31"},
                                  {"/sources/0/seed", "got 1e+19"},
                                  {"/sources/0/max_attempts_per_particle", "[1, 1e+05], got 1e+06"},
                                  {"/sources/0/box_max_m/0", "must be in [-1e+06, 1e+06] m, got 1e+07"},
                                  {"/sources/1/origin_m/0", "got 1e+19"},
                                  {"/sources/2/spacing_m", "puts the last lattice site at 9900000 m"},
                                  {"/sources/3/path", "file not found: \"/dev/zero\""}}));
}

}  // namespace
}  // namespace voidspan::cli
