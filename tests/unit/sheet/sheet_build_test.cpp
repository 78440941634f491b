// Building the store: reference data, lumped masses, mass scaling, supports, the time
// step bound and the mass scaling needed at a target step.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>

#include "dem_fem/sheet/sheet_error.h"
#include "unit/sheet/sheet_error_message.h"
#include "validation/sheet/sheet_test_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

constexpr double kRoundOff = 1e-12;

SheetMesh plate(int nu = 4, int nv = 3, DiagonalPattern p = DiagonalPattern::alternating) {
  return rectangle(2.0, 1.5, nu, nv, p);
}

TEST(SheetBuild, ReferenceDataAndLumpedMasses) {
  SheetDef d = sheet_def({group(8, 25e3), group(1, 1.1e6)}, 0.4);
  d.mass_scaling = 3.0;
  TestSheet t = make_sheet(plate(), d);
  const SheetStore& s = t.store;
  ASSERT_EQ(s.sheets.size(), 1u);
  EXPECT_EQ(s.element_family_count(), s.element_count() * 9);
  EXPECT_NEAR(std::accumulate(s.area0.begin(), s.area0.end(), 0.0), 3.0, kRoundOff);
  EXPECT_NEAR(std::accumulate(s.area.begin(), s.area.end(), 0.0), 3.0, kRoundOff);
  // m_i = scaling rho_s sum A0/3: total = 3 x 0.4 x 3 m^2.
  EXPECT_NEAR(std::accumulate(s.mass.begin(), s.mass.end(), 0.0), 3.6, kRoundOff);
  for (std::size_t q = 0; q < s.element_family_count(); ++q) EXPECT_NEAR(s.c0[q] + s.c1[q] + s.c2[q], 0.0, 1e-12);
  // a0_k = sum c_ik X_i is the unit fibre direction of the reference configuration.
  for (std::size_t e = 0; e < s.element_count(); ++e)
    for (int k = 0; k < 9; ++k) {
      const SheetVec3 a = reference_fibre_direction(s, e, k);
      const double th = s.families[k].orientation_deg * M_PI / 180;
      EXPECT_NEAR(a[0], std::cos(th), kRoundOff);
      EXPECT_NEAR(a[1], std::sin(th), kRoundOff);
      EXPECT_EQ(a[2], 0.0);
    }
  set_mass_scaling(t.store, 0, 1.0);
  EXPECT_NEAR(std::accumulate(t.store.mass.begin(), t.store.mass.end(), 0.0), 1.2, kRoundOff);
}

TEST(SheetBuild, FibreAxisAndTiltedSheet) {
  // The same plate tilted by 30 deg about x; fibre axis x (in its plane), normal tilted.
  const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  RectangularMeshDef md;
  md.axis_v = {0, c, sn};
  md.cells_u = 2;
  md.cells_v = 2;
  SheetDef d = sheet_def({group(4, 1e4)});
  d.reference_normal = {0, -sn, c};
  TestSheet t = make_sheet(rectangular_sheet_mesh(md), d);
  const SheetVec3 a = reference_fibre_direction(t.store, 3, 2);  // 90 deg: along axis_v
  EXPECT_NEAR(a[0], 0.0, kRoundOff);
  EXPECT_NEAR(a[1], c, kRoundOff);
  EXPECT_NEAR(a[2], sn, kRoundOff);
  d.fibre_axis = {0, -sn, c};
  EXPECT_NE(sheet_error([&] { make_sheet(rectangular_sheet_mesh(md), d); }).find("sheet.fibre_axis"),
            std::string::npos);
}

TEST(SheetBuild, DefErrorsNameTheField) {
  SheetDef d = sheet_def({group(8, 25e3)});
  d.areal_mass_kg_per_m2 = 0;
  EXPECT_NE(sheet_error([&] { make_sheet(plate(), d); }).find("sheet.areal_mass_kg_per_m2"), std::string::npos);
  d = sheet_def({group(8, -1)});
  EXPECT_NE(sheet_error([&] { make_sheet(plate(), d); }).find("sheet.fibres[0].stiffness_N_per_m"), std::string::npos);
  d = sheet_def({group(8, 1)});
  SheetMesh m = plate();
  std::swap(m.triangles[0][0], m.triangles[0][1]);
  EXPECT_NE(sheet_error([&] { make_sheet(m, d); }).find("sheet.mesh.triangles[0]"), std::string::npos);
}

TEST(SheetBuild, TwoSheetsInOneStore) {
  SheetStore s;
  add_sheet(s, plate(2, 2), sheet_def({group(8, 25e3)}));
  RectangularMeshDef md;
  md.origin = {0, 0, 1};
  md.cells_u = md.cells_v = 3;
  const int b = add_sheet(s, rectangular_sheet_mesh(md), sheet_def({group(1, 1e5)}));
  EXPECT_EQ(b, 1);
  EXPECT_EQ(s.sheets[1].node_first, 9);
  EXPECT_EQ(s.sheets[1].ef_first, 8u * 8u);
  EXPECT_EQ(s.n0[s.sheets[1].element_first], 9);
  EXPECT_EQ(s.node_sheet.back(), 1);
  std::size_t sizes = 0;
  s.for_each_node_array([&](auto& v) {
    EXPECT_EQ(v.size(), 25u);
    ++sizes;
  });
  EXPECT_EQ(sizes, 25u);
}

TEST(SheetSupports, EdgesBoxesAndDofs) {
  TestSheet t = make_sheet(plate(4, 3), sheet_def({group(8, 25e3)}));
  SheetStore& s = t.store;
  using K = NodeSelectorDef::Kind;
  using E = NodeSelectorDef::Edge;
  // Plane strain first (y of every node), then the clamped ends.
  EXPECT_EQ(apply_sheet_support(s, 0, support(K::all, {false, true, false})), 20u);
  EXPECT_EQ(apply_sheet_support(s, 0, edge_support(E::xmin)), 4u);
  EXPECT_EQ(apply_sheet_support(s, 0, edge_support(E::ymax, {false, false, true})), 5u);
  SupportDef pull = support(K::box, {true, false, false}, Motion::prescribed);
  pull.nodes.box_min = {1.9, -1, -1};
  pull.nodes.box_max = {2.1, 0.6, 1};
  pull.velocity_m_per_s = {0.25, 9, 9};
  EXPECT_EQ(apply_sheet_support(s, 0, pull), 2u);  // (2, 0) and (2, 0.5)
  const auto F = static_cast<std::uint8_t>(Motion::free), X = static_cast<std::uint8_t>(Motion::fixed),
             P = static_cast<std::uint8_t>(Motion::prescribed);
  EXPECT_EQ(s.motion_x[0], X);
  EXPECT_EQ(s.motion_y[0], X);
  EXPECT_EQ(s.inv_mass[0], 0.0);  // no free DOF left
  EXPECT_EQ(s.motion_x[6], F);
  EXPECT_EQ(s.motion_y[6], X);
  EXPECT_GT(s.inv_mass[6], 0.0);
  EXPECT_EQ(s.motion_z[17], X);  // top edge z
  EXPECT_EQ(s.motion_x[4], P);
  EXPECT_EQ(s.v_prescribed_x[4], 0.25);
  EXPECT_EQ(s.vx[4], 0.25);
  EXPECT_EQ(s.v_prescribed_y[4], 0.0);  // DOF not selected: untouched (fixed by plane strain)
  EXPECT_EQ(s.motion_z[4], F);
  // Errors: selects nothing, no DOF, no such sheet.
  SupportDef none = support(K::box);
  none.nodes.box_min = {5, 5, 5};
  none.nodes.box_max = {6, 6, 6};
  EXPECT_NE(
      sheet_error([&] { apply_sheet_support(s, 0, none, "supports[3]"); }).find("supports[3].nodes: selects no node"),
      std::string::npos);
  EXPECT_NE(sheet_error([&] {
              apply_sheet_support(s, 0, support(K::all, {false, false, false}));
            }).find("dofs"),
            std::string::npos);
  EXPECT_THROW(apply_sheet_support(s, 4, support(K::all)), SheetError);
}

TEST(SheetSupports, BoundaryOfADisc) {
  DiscMeshDef d;
  d.rings = 5;
  TestSheet t = make_sheet(disc_sheet_mesh(d), sheet_def({group(8, 25e3)}));
  EXPECT_EQ(apply_sheet_support(t.store, 0, support(NodeSelectorDef::Kind::boundary)), 30u);
  EXPECT_EQ(t.store.inv_mass.back(), 0.0);
  EXPECT_GT(t.store.inv_mass[0], 0.0);
}

TEST(SheetTimeStep, NodalBoundAndMassScaling) {
  // fem-dem §1.8's example element family: right-isosceles h = 0.05, fibre along a leg:
  // |c|^2 = 2/h^2. On a uniform strip the interior nodes are chains: K_i = 4 (J/2).
  TestSheet t = make_sheet(rectangle(1.0, 0.05, 20, 1, DiagonalPattern::uniform), sheet_def({group(1, 1125e3)}, 0.5));
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmin));
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmax));
  const SheetTimeStep ts = sheet_critical_time_step(t.store);
  const double m = 0.5 * 0.05 * 0.05 / 2, k = 1125e3 / 2;
  EXPECT_NEAR(ts.critical_s, std::sqrt(m / k), kRoundOff * ts.critical_s);
  EXPECT_NEAR(ts.critical_s, 3.33e-5, 1e-7);  // the §1.8 order of magnitude (2/omega = 2.7e-5 for a lone element)
  // A particle step 4x the sheet's needs 16x the mass; at the new scaling it is stable.
  const SheetMassScaling ms = required_mass_scaling(t.store, 0, 4 * ts.critical_s);
  EXPECT_NEAR(ms.factor, 16.0, 1e-9);
  set_mass_scaling(t.store, 0, ms.factor);
  EXPECT_NEAR(sheet_critical_time_step(t.store).critical_s, 4 * ts.critical_s, 1e-9 * ts.critical_s);
  EXPECT_NEAR(ms.critical_s_scaled, 4 * ts.critical_s, 1e-9 * ts.critical_s);
  // Asking from a scaled state reports the factor against the physical mass; a shorter
  // step than the sheet's needs none.
  EXPECT_NEAR(required_mass_scaling(t.store, 0, 8 * ts.critical_s).factor, 64.0, 1e-9);
  EXPECT_EQ(required_mass_scaling(t.store, 0, 0.5 * ts.critical_s).factor, 1.0);
  EXPECT_NEAR(required_mass_scaling(t.store, 0, 0.5 * ts.critical_s).critical_s_physical, ts.critical_s,
              1e-9 * ts.critical_s);
  // Broken families no longer limit the step.
  std::fill(t.store.broken.begin(), t.store.broken.end(), std::uint8_t{1});
  EXPECT_TRUE(std::isinf(sheet_critical_time_step(t.store).critical_s));
}

}  // namespace
}  // namespace voidspan::dem
