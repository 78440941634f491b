// Bad sheet input through the scene reader and the engine (issue 12 §6): every case is
// an InputError (exit 2) whose message names the JSON pointer of the field.
#include <filesystem>
#include <fstream>

#include "dem_fem/def/errors.h"
#include "thrown_error.h"
#include "validation/sheet_engine/sheet_engine_helpers.h"

namespace voidspan::test {
namespace {

/// The message of the InputError that reading + building `j` throws ("" and a test
/// failure if none).
std::string input_error(const Json& j) {
  return thrown_message<cli::InputError>([&] { build(j); });
}

std::string mesh_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

Json with_mesh_file(const std::string& path) {
  Json j = gap_scene(0.01);
  j["sheets"][0]["mesh"] = {{"kind", "file"}, {"path", path}};
  j["sheets"][0]["supports"] = Json::array();
  return j;
}

TEST(SheetEngineInput, DegenerateTriangleNamesTheTriangle) {
  const std::string m = mesh_file("degenerate.mesh", "nodes 4\n0 0 1\n1 0 1\n2 0 1\n0 1 1\ntriangles 2\n0 1 2\n0 1 3\n");
  const std::string e = input_error(with_mesh_file(m));
  EXPECT_NE(e.find("/sheets/0/mesh/triangles/0"), std::string::npos) << e;
}

TEST(SheetEngineInput, InvertedTriangleNamesTheTriangle) {
  const std::string m = mesh_file("inverted.mesh", "nodes 3\n0 0 1\n0 1 1\n1 0 1\ntriangles 1\n0 1 2\n");
  const std::string e = input_error(with_mesh_file(m));
  EXPECT_NE(e.find("/sheets/0/mesh/triangles/0"), std::string::npos) << e;
}

TEST(SheetEngineInput, UnreferencedNodeNamesTheNode) {
  const std::string m = mesh_file("unreferenced.mesh", "nodes 4\n0 0 1\n1 0 1\n0 1 1\n5 5 1\ntriangles 1\n0 1 2\n");
  const std::string e = input_error(with_mesh_file(m));
  EXPECT_NE(e.find("/sheets/0/mesh/nodes/3"), std::string::npos) << e;
}

TEST(SheetEngineInput, FibreFamilyWithoutStiffness) {
  Json j = gap_scene(0.01);
  j["sheets"][0]["fibres"][0]["stiffness_N_per_m"] = 0;
  const std::string e = input_error(j);
  EXPECT_NE(e.find("/sheets/0/fibres/0/stiffness_N_per_m"), std::string::npos) << e;
}

TEST(SheetEngineInput, SupportNamingAMissingEdge) {
  Json j = gap_scene(0.01);
  j["sheets"][0]["supports"][0]["edge"] = "zmin";
  const std::string e = input_error(j);
  EXPECT_NE(e.find("/sheets/0/supports/0/edge"), std::string::npos) << e;
}

TEST(SheetEngineInput, SupportSelectingNoNode) {
  Json j = gap_scene(0.01);
  j["sheets"][0]["supports"][0] = {{"nodes", "box"}, {"box_min_m", {5, 5, 5}}, {"box_max_m", {6, 6, 6}}};
  const std::string e = input_error(j);
  EXPECT_NE(e.find("/sheets/0/supports/0"), std::string::npos) << e;
}

TEST(SheetEngineInput, UnknownKeyWithSuggestion) {
  Json j = gap_scene(0.01);
  j["sheets"][0]["areal_mass_kg_per_m3"] = 0.5;
  const std::string e = input_error(j);
  EXPECT_NE(e.find("/sheets/0/areal_mass_kg_per_m3"), std::string::npos) << e;
  EXPECT_NE(e.find("areal_mass_kg_per_m2"), std::string::npos) << e;
}

TEST(SheetEngineInput, SheetStartingInsideParticles) {
  Json j = gap_scene(0.01);
  j["sheets"][0]["mesh"]["origin_m"] = {0, 0, 0.1};  // through the middle of the cloud
  const std::string e = input_error(j);
  EXPECT_NE(e.find("/sheets/0"), std::string::npos) << e;
  EXPECT_NE(e.find("starts inside the sheet"), std::string::npos) << e;
}

TEST(SheetEngineInput, TimeStepAboveTheSheetLimitNamesTheSheet) {
  Json j = gap_scene(0.01);
  j["time_step"] = {{"dt_s", 1e-4}};
  const std::string e = input_error(j);
  EXPECT_NE(e.find("/time_step/dt_s"), std::string::npos) << e;
  EXPECT_NE(e.find("/sheets/0"), std::string::npos) << e;
}

TEST(SheetEngineInput, AutoMassScalingLetsTheParticlesSetTheStep) {
  Json j = gap_scene(0.01);
  const double dt_physical = dem::time_step_s(build(j));
  j["sheets"][0]["mass_scaling"] = "auto";
  dem::Simulation sim = build(j);
  const dem::SheetOutput o = dem::sheets(sim);
  EXPECT_GT(o.mass_scaling[0], 1.0);
  EXPECT_GT(dem::time_step_s(sim), dt_physical);
}

}  // namespace
}  // namespace voidspan::test

namespace voidspan::test {
namespace {

// A fast sphere on a sheet whose interface is far too soft to stop it: it goes through
// a face (inside a triangle: the held side of §2.8 makes the overlap exceed R + e/2),
// and the run must stop naming the step, the particle and the element (issue 12 §6).
TEST(SheetEngineFaults, ParticlePassingThroughStopsTheRun) {
  Json j = gap_scene(0.01);
  j["sources"] = Json::array({{{"kind", "list"},
                               {"items", Json::array({{{"position_m", {0.3085, 0.0815, 0.013}},
                                                       {"diameter_m", 0.02},
                                                       {"velocity_m_per_s", {0, 0, -5}}}})}}});
  j["sheets"][0]["interface"]["E_ni_N_per_m3"] = 1e3;
  j["sheets"][0]["interface"]["E_ti_N_per_m3"] = 1e3;
  dem::Simulation sim = build(j);
  // The sphere must not go through the sheet unnoticed.
  EXPECT_TRUE(contains_all(thrown_message<dem::SimulationFailure>([&] { dem::run(sim, read_scene(j).def.run); }),
                           {"particle id 0 passed through sheet /sheets/0", "at element", "at step"}));
}

}  // namespace
}  // namespace voidspan::test
