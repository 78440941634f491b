// Bad sheet input through the scene reader and the engine (issue 12 §6): every case is
// an InputError (exit 2) whose message names the JSON pointer of the field.
#include <array>
#include <cstdio>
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

// A fast sphere on a sheet whose interface is far too soft to stop it must stop the run
// naming the step, the particle and the element (issue 12 §6), wherever it goes through:
// inside a triangle (the held side of §2.8 makes the overlap exceed R + e/2), across a
// shared edge or a shared node (unsigned distance there: the contact's normal reverses
// from one step to the next). The gap example's mesh has h = 0.025 m, nodes on its
// multiples, and the sheet at z = 0; on its flat interior a centre over an edge projects
// into a triangle (a face contact), so the edge case uses the free border.
void expect_pass_through_stops(Json j, const std::array<double, 2>& xy, const std::string& kind) {
  j["sources"] = Json::array({{{"kind", "list"},
                               {"items", Json::array({{{"position_m", {xy[0], xy[1], 0.013}},
                                                       {"diameter_m", 0.02},
                                                       {"velocity_m_per_s", {0, 0, -5}}}})}}});
  j["sheets"][0]["interface"]["E_ni_N_per_m3"] = 1e3;
  j["sheets"][0]["interface"]["E_ti_N_per_m3"] = 1e3;
  dem::Simulation sim = build(j);
  // The sphere must not go through the sheet unnoticed.
  const std::string m = thrown_message<dem::SimulationFailure>([&] { dem::run(sim, read_scene(j).def.run); });
  std::printf("[ pass-through ] %s: %s\n", kind.c_str(), m.c_str());
  EXPECT_TRUE(contains_all(m, {"particle id 0 passed through sheet /sheets/0", "at element", "at step"})) << m;
  if (!kind.empty()) {
    EXPECT_NE(m.find("(" + kind + " contact)"), std::string::npos) << m;
  }
}

TEST(SheetEngineFaults, ParticlePassingThroughAFaceStopsTheRun) {
  expect_pass_through_stops(gap_scene(0.01), {0.3085, 0.0815}, "face");
}

TEST(SheetEngineFaults, ParticlePassingThroughASharedEdgeStopsTheRun) {
  // The midpoint of an interior edge along x: the centre projects into a triangle (tie)
  // and the face rule catches it; whichever feature wins, the run must stop.
  expect_pass_through_stops(gap_scene(0.01), {0.3125, 0.075}, "");
}

TEST(SheetEngineFaults, ParticlePassingThroughASharedNodeStopsTheRun) {
  expect_pass_through_stops(gap_scene(0.01), {0.3, 0.075}, "node");  // an interior node of the flat sheet
}

TEST(SheetEngineFaults, ParticlePassingThroughAnEdgeStopsTheRun) {
  // On the sheet's free border y = 0 (walls removed), 1 mm outside it, inside the
  // sheet's material (e/2 = 2 mm): the closest point is on the border edge before and
  // after the centre crosses the sheet's plane, its normal turns gradually (< 90 deg a
  // step) and the side changes there. (Over a convex ridge the crossing shows as the
  // face beyond it, past its mid-plane.)
  Json j = gap_scene(0.01);
  j["walls"] = Json::array();
  expect_pass_through_stops(j, {0.3125, -0.001}, "edge");
}

}  // namespace
}  // namespace voidspan::test
