// Scenes with sheets for the engine tests, written as the JSON a user would write and
// read through the CLI's scene reader (so the config path is tested with the engine).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "dem_fem/core/simulation_state.h"
#include "dem_fem/coupling/sheet_system.h"
#include "dem_fem/scene/simulation.h"
#include "scene_config.h"

namespace voidspan::test {

using cli::Json;

/// The bundled example (spheres dropped on a sheet over a gap), run for `time_s`.
inline Json gap_scene(double time_s) {
  std::ifstream in(std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/sheet_over_gap_scene.json");
  Json j = Json::parse(in);
  j["run"] = {{"time_s", time_s}};
  j["output"] = Json::object();
  return j;
}

/// A scene holding one sheet and no gravity, with the tests' one material "m" (for the
/// particles a caller adds under "sources"), run for `steps`.
inline Json sheet_scene(const Json& sheet, const Json& time_step, double local_alpha, std::int64_t steps) {
  return Json{{"kind", "scene"},
              {"materials", Json::array({{{"name", "m"},
                                          {"density_kg_per_m3", 2000},
                                          {"normal_stiffness_N_per_m", 1e5},
                                          {"tangential_stiffness_N_per_m", 5e4},
                                          {"friction_coefficient", 0.5}}})},
              {"sheets", Json::array({sheet})},
              {"gravity_m_per_s2", {0, 0, 0}},
              {"time_step", time_step},
              {"damping", {{"local_alpha", local_alpha}}},
              {"run", {{"steps", steps}}}};
}

inline cli::SceneConfig read_scene(const Json& j, const std::string& name = "test_scene.json") {
  return cli::read_scene_config(j, (std::filesystem::temp_directory_path() / name).string());
}

inline dem::Simulation build(const Json& j) {
  const cli::SceneConfig c = read_scene(j);
  return cli::build_scene(c.def, "test_scene.json");
}

/// Every position and velocity of particles and sheet nodes equal, bit for bit.
inline void expect_same_state(const dem::Simulation& a, const dem::Simulation& b) {
  const dem::SimulationState& s = a.state();
  const dem::SimulationState& t = b.state();
  ASSERT_EQ(s.p.size(), t.p.size());
  EXPECT_EQ(s.step, t.step);
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    ASSERT_EQ(s.cold.id[i], t.cold.id[i]) << i;
    ASSERT_EQ(s.p.x[i], t.p.x[i]) << i;
    ASSERT_EQ(s.p.z[i], t.p.z[i]) << i;
    ASSERT_EQ(s.p.vz[i], t.p.vz[i]) << i;
  }
  const dem::SheetStore& u = s.sheets->store;
  const dem::SheetStore& v = t.sheets->store;
  ASSERT_EQ(u.node_count(), v.node_count());
  for (std::size_t i = 0; i < u.node_count(); ++i) {
    ASSERT_EQ(u.x[i], v.x[i]) << i;
    ASSERT_EQ(u.z[i], v.z[i]) << i;
    ASSERT_EQ(u.vz[i], v.vz[i]) << i;
  }
  ASSERT_EQ(s.sheets->slots.size(), t.sheets->slots.size());
  for (std::size_t k = 0; k < s.sheets->slots.size(); ++k) ASSERT_EQ(s.sheets->slots.ftx[k], t.sheets->slots.ftx[k]);
  const dem::EnergyLedger ea = dem::energies(a), eb = dem::energies(b);
  EXPECT_EQ(ea.residual(), eb.residual());
}

}  // namespace voidspan::test
