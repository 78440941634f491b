// Sheet meshes: generators, the text format, and one test per mesh error kind (each
// message must name the item).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "dem_fem/sheet/sheet_error.h"
#include "dem_fem/sheet/sheet_mesh_generate.h"
#include "dem_fem/sheet/sheet_mesh_io.h"

namespace voidspan::dem {
namespace {

constexpr double kRoundOff = 1e-12;

double mesh_area(const SheetMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles)
    a +=
        0.5 * svec::norm(svec::cross(svec::sub(m.nodes[t[1]], m.nodes[t[0]]), svec::sub(m.nodes[t[2]], m.nodes[t[0]])));
  return a;
}

/// The message of the SheetError thrown by check_sheet_mesh, "" if none.
std::string check_error(const SheetMesh& m, const MeshCheckDef& d = {}) {
  try {
    check_sheet_mesh(m, d);
  } catch (const SheetError& e) {
    return e.what();
  }
  return "";
}

SheetMesh square() {  // 2 x 2 cells of the unit square
  RectangularMeshDef d;
  d.cells_u = d.cells_v = 2;
  return rectangular_sheet_mesh(d);
}

TEST(SheetMesh, RectangleGeneratorPatterns) {
  for (DiagonalPattern p : {DiagonalPattern::uniform, DiagonalPattern::alternating, DiagonalPattern::crossed}) {
    RectangularMeshDef d;
    d.origin = {1.0, -2.0, 0.3};
    d.length_u_m = 2.0;
    d.length_v_m = 0.7;
    d.element_size_m = 0.1;  // -> 20 x 7 cells
    d.pattern = p;
    const SheetMesh m = rectangular_sheet_mesh(d);
    const bool crossed = p == DiagonalPattern::crossed;
    EXPECT_EQ(m.nodes.size(), 21u * 8u + (crossed ? 140u : 0u));
    EXPECT_EQ(m.triangles.size(), (crossed ? 4u : 2u) * 140u);
    EXPECT_NEAR(mesh_area(m), 1.4, kRoundOff);
    EXPECT_EQ(m.nodes[20][0], 3.0);  // far edge exactly at origin + length
    EXPECT_EQ(m.nodes[21 * 8 - 1][1], -1.3);
    for (const auto& x : m.nodes) EXPECT_EQ(x[2], 0.3);
    EXPECT_NO_THROW(check_sheet_mesh(m));
  }
}

TEST(SheetMesh, RectangleInAGivenFrame) {
  RectangularMeshDef d;
  d.axis_u = {0, 0, 1};
  d.axis_v = {1, 0, 0};  // u x v = +y
  d.cells_u = 3;
  d.cells_v = 2;
  const SheetMesh m = rectangular_sheet_mesh(d);
  MeshCheckDef c;
  c.reference_normal = {0, 1, 0};
  EXPECT_NO_THROW(check_sheet_mesh(m, c));
  EXPECT_NE(check_error(m), "");  // faces +y, not the default +z
  d.axis_v = {1, 1, 0};
  EXPECT_THROW(rectangular_sheet_mesh(d), SheetError);
}

TEST(SheetMesh, DiscGenerator) {
  DiscMeshDef d;
  d.radius_m = 0.5;
  d.rings = 12;
  const SheetMesh m = disc_sheet_mesh(d);
  EXPECT_EQ(m.nodes.size(), 1u + 3u * 12u * 13u);
  EXPECT_EQ(m.triangles.size(), 6u * 144u);
  // Polygon of 72 sides inscribed in the circle.
  EXPECT_NEAR(mesh_area(m), 0.5 * 72 * 0.25 * std::sin(2 * std::numbers::pi / 72), kRoundOff);
  EXPECT_NEAR(std::hypot(m.nodes.back()[0], m.nodes.back()[1]), 0.5, kRoundOff);
  EXPECT_NO_THROW(check_sheet_mesh(m));
}

TEST(SheetMesh, TextFormatRoundTripsBitwise) {
  DiscMeshDef d;
  d.rings = 3;
  d.centre = {0.1, 0.2, 0.3};
  const SheetMesh m = disc_sheet_mesh(d);
  std::stringstream s;
  write_sheet_mesh(s, m);
  const SheetMesh r = read_sheet_mesh(s, "test");
  EXPECT_EQ(r.nodes, m.nodes);
  EXPECT_EQ(r.triangles, m.triangles);
}

TEST(SheetMesh, TextFormatCommentsAndBlanks) {
  std::istringstream in(
      "# a mesh\n\nnodes 3   # three\n0 0 0\n1 0 0 # right\n  0 1 +0.5e0\n# now the triangle\ntriangles 1\n0 1 2\n\n");
  const SheetMesh m = read_sheet_mesh(in, "t");
  ASSERT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.nodes[2][2], 0.5);
  EXPECT_EQ(m.triangles[0][2], 2);
}

std::string read_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_sheet_mesh(in, "mesh file 'm.txt'");
  } catch (const SheetError& e) {
    return e.what();
  }
  return "";
}

TEST(SheetMesh, TextFormatErrorsNameTheLine) {
  EXPECT_NE(read_error("nodes 2\n0 0 0\n1 0\n").find("mesh file 'm.txt' line 3"), std::string::npos);
  EXPECT_NE(read_error("# c\nnode 2\n").find("line 2: expected 'nodes <count>'"), std::string::npos);
  EXPECT_NE(read_error("nodes 1\n0 0 0\ntriangles 1\n0 1 x\n").find("line 4"), std::string::npos);
  EXPECT_NE(read_error("nodes 2\n0 0 0\n").find("at end of file"), std::string::npos);
  EXPECT_NE(read_error("nodes 1\n0 0 0\ntriangles 0\n5 5 5\n").find("unexpected content"), std::string::npos);
  EXPECT_NE(read_error("nodes 1\n0 0 0.5.1\n").find("line 2"), std::string::npos);
  EXPECT_THROW(read_sheet_mesh_file("/nonexistent/mesh.txt"), SheetError);
}

TEST(SheetMeshErrors, OutOfRangeIndex) {
  SheetMesh m = square();
  m.triangles[3][1] = 99;
  EXPECT_NE(check_error(m).find("mesh.triangles[3]: node index 99"), std::string::npos) << check_error(m);
}

TEST(SheetMeshErrors, RepeatedNodeIsDegenerate) {
  SheetMesh m = square();
  m.triangles[2] = {4, 5, 4};
  const std::string e = check_error(m);
  EXPECT_NE(e.find("mesh.triangles[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("degenerate"), std::string::npos) << e;
}

TEST(SheetMeshErrors, ZeroAreaTriangle) {
  SheetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 3}, {0, 1, 2}};  // the second one is collinear
  const std::string e = check_error(m);
  EXPECT_NE(e.find("mesh.triangles[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("degenerate: area 0"), std::string::npos) << e;
}

TEST(SheetMeshErrors, InvertedTriangle) {
  SheetMesh m = square();
  std::swap(m.triangles[5][1], m.triangles[5][2]);
  const std::string e = check_error(m);
  EXPECT_NE(e.find("mesh.triangles[5]"), std::string::npos) << e;
  EXPECT_NE(e.find("inverted"), std::string::npos) << e;
}

TEST(SheetMeshErrors, OrientationInconsistentWithNeighbour) {
  // A duplicated triangle faces the right way but runs its edges like its twin.
  SheetMesh m = square();
  m.triangles.push_back(m.triangles[1]);
  const std::string e = check_error(m);
  EXPECT_NE(e.find("mesh.triangles[8]"), std::string::npos) << e;
  EXPECT_NE(e.find("inconsistent with its neighbour triangles[1]"), std::string::npos) << e;
}

TEST(SheetMeshErrors, NonManifoldEdge) {
  SheetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0.5, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  MeshCheckDef d;
  d.reference_normal = {0, -1, 1};  // all three face it
  const std::string e = check_error(m, d);
  EXPECT_NE(e.find("is shared by 3 triangles"), std::string::npos) << e;
}

TEST(SheetMeshErrors, DuplicateNode) {
  SheetMesh m = square();
  m.nodes.push_back({0.5, 0.5, 1e-12});
  m.triangles.push_back({4, 5, 9});
  const std::string e = check_error(m);
  EXPECT_NE(e.find("mesh.nodes[9]: duplicates nodes[4]"), std::string::npos) << e;
}

TEST(SheetMeshErrors, UnreferencedNode) {
  SheetMesh m = square();
  m.nodes.push_back({3, 3, 0});
  EXPECT_NE(check_error(m).find("mesh.nodes[9]: is referenced by no triangle"), std::string::npos) << check_error(m);
}

TEST(SheetMeshErrors, NonFiniteCoordinate) {
  SheetMesh m = square();
  m.nodes[7][1] = NAN;
  EXPECT_NE(check_error(m).find("mesh.nodes[7]: has a non-finite coordinate"), std::string::npos);
}

TEST(SheetMeshErrors, EmptyMesh) {
  EXPECT_NE(check_error(SheetMesh{}).find("at least one triangle"), std::string::npos);
}

TEST(SheetMeshErrors, SeveralProblemsAreListedTogether) {
  SheetMesh m = square();
  m.triangles[0][0] = -1;
  m.nodes.push_back({5, 5, 5});
  try {
    check_sheet_mesh(m);
    FAIL();
  } catch (const SheetError& e) {
    EXPECT_EQ(e.field(), "mesh.triangles[0]");
    EXPECT_NE(std::string(e.what()).find("mesh.nodes[9]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace voidspan::dem
