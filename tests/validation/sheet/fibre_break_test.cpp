// Fibre breaks (fem-dem §1.3 law with the paper's "break at strength / strain"): a family
// past its strain at break (or strength) breaks for good in that element and carries
// nothing after; each break is logged (element, family, step, time) with the released
// elastic energy.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/sheet/sheet_test_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

constexpr double kJ = 1e6;

TEST(SheetBreak, StrainAtBreakOnThePatch) {
  SheetDef d = sheet_def({group(1, kJ)});
  d.fibres[0].strain_at_break = 0.05;
  TestSheet t = make_sheet(unit_square(), d);
  affine(t.store, diag(1.04, 1));
  internal_forces(t);
  EXPECT_TRUE(t.store.breaks.empty());
  EXPECT_GT(t.store.fint_x[1], 0.0);
  affine(t.store, diag(1.06, 1));
  clear_sheet_forces(t.store);
  EXPECT_EQ(compute_sheet_forces(t.store, t.gather, {17, 0.25, {0, 0, 0}}), 2u);
  ASSERT_EQ(t.store.breaks.size(), 2u);
  for (int e = 0; e < 2; ++e) {
    const SheetBreakEvent& b = t.store.breaks[e];
    EXPECT_EQ(b.element, e);  // logged in element order
    EXPECT_EQ(b.family, 0);
    EXPECT_EQ(b.step, 17);
    EXPECT_EQ(b.time_s, 0.25);
    EXPECT_NEAR(b.stretch, 1.06, 1e-14);
    EXPECT_NEAR(b.tension_N_per_m, 0.06 * kJ, 1e-8 * kJ);
    EXPECT_NEAR(b.energy_J, 0.5 * 0.5 * kJ * 0.06 * 0.06, 1e-8);  // A0 J eps^2 / 2, A0 = 1/2
  }
  EXPECT_NEAR(t.store.ledger.broken_J, 0.5 * kJ * 0.06 * 0.06, 1e-8);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(t.store.fint_x[i], 0.0);
  EXPECT_EQ(sheet_elastic_energy(t.store, t.gather), 0.0);
  // Permanent: back below the strain at break it still carries nothing, and logs nothing new.
  affine(t.store, diag(1.01, 1));
  internal_forces(t);
  EXPECT_EQ(t.store.breaks.size(), 2u);
  EXPECT_EQ(t.store.fint_x[1], 0.0);
  EXPECT_NEAR(t.store.stretch[0], 1.01, 1e-14);  // the stretch is still reported
  EXPECT_EQ(t.store.tension[0], 0.0);
}

TEST(SheetBreak, StrengthBreaksOnlyTheOverloadedFamily) {
  SheetDef d = sheet_def({group(2, kJ)});  // 0 and 90 deg
  d.fibres[0].strength_N_per_m = 30e3;
  TestSheet t = make_sheet(unit_square(), d);
  affine(t.store, diag(1.031, 1.02));  // T_x = 31 kN/m > 30, T_y = 20 kN/m
  internal_forces(t);
  ASSERT_EQ(t.store.breaks.size(), 2u);
  EXPECT_EQ(t.store.breaks[0].family, 0);
  EXPECT_EQ(t.store.breaks[1].family, 0);
  EXPECT_NEAR(edge_force(t.store, 0, 1.0, 0), 0.0, 1e-9);
  EXPECT_NEAR(edge_force(t.store, 1, 1.0, 1), 0.02 * kJ, 1e-6 * kJ);
}

/// Strip 0.5 x 0.2 m (10 x 4 cells, uniform diagonals), non-woven 8 families (never
/// break) + yarns along x (break at 2 %), left edge clamped, in-plane (z fixed); the
/// bottom-right corner node is pulled along +x at a prescribed velocity. A point load
/// concentrates the strain in the one element holding that node, and along the pull
/// the stiff yarn family carries it: that element's yarns must break first.
TEST(SheetBreak, StripPulledAtACornerBreaksTheYarnsOfTheCornerElementFirst) {
  SheetDef d = sheet_def({group(8, 25e3), group(1, 1.1e6)});
  d.fibres[0].strain_at_break = 0.5;
  d.fibres[1].strain_at_break = 0.02;
  TestSheet t = make_sheet(rectangle(0.5, 0.2, 10, 4, DiagonalPattern::uniform), d);
  SheetStore& s = t.store;
  apply_sheet_support(s, 0, support(NodeSelectorDef::Kind::all, {false, false, true}));
  apply_sheet_support(s, 0, edge_support(NodeSelectorDef::Edge::xmin));
  SupportDef pull = support(NodeSelectorDef::Kind::box, {true, true, false}, Motion::prescribed);
  pull.nodes.box_min = {0.5, 0, 0};
  pull.nodes.box_max = {0.5, 0, 0};
  pull.velocity_m_per_s = {0.05, 0, 0};
  ASSERT_EQ(apply_sheet_support(s, 0, pull), 1u);
  const std::int32_t corner = 10;  // node (10, 0)
  int holders = 0, corner_element = -1;
  for (std::size_t e = 0; e < s.element_count(); ++e)
    if (s.n0[e] == corner || s.n1[e] == corner || s.n2[e] == corner) ++holders, corner_element = static_cast<int>(e);
  ASSERT_EQ(holders, 1);

  constexpr double kAlpha = 0.3;
  const double dt = 0.5 * damped_time_step_factor(kAlpha) * sheet_critical_time_step(s).critical_s;
  internal_forces(t);
  const SheetEnergy start = sheet_energy(s, t.gather);
  double reaction_before = 0;
  std::int64_t break_step = -1;
  for (std::int64_t k = 0; k < 200000 && break_step < 0; ++k) {
    reaction_before = s.fint_x[corner];
    if (sheet_step(s, t.gather, {k, k * dt, {0, 0, 0}}, {dt, kAlpha, true}) > 0) break_step = k;
  }
  ASSERT_GE(break_step, 0) << "no break";
  const SheetBreakEvent& first = s.breaks.front();
  EXPECT_EQ(first.element, corner_element);
  EXPECT_EQ(first.family, 8);  // the yarns (family 8: after the 8 non-woven ones)
  EXPECT_EQ(first.step, break_step);
  EXPECT_EQ(first.time_s, break_step * dt);
  EXPECT_GT(first.stretch - 1, 0.02);
  // Only the yarns of that element broke in that step.
  for (const SheetBreakEvent& b : s.breaks) EXPECT_EQ(b.step, break_step);
  EXPECT_EQ(s.breaks.size(), 1u);
  // The corner's reaction drops to what the non-woven carries (J 25 kN/m vs 1100 kN/m).
  const std::size_t ef = element_family_index(s.sheets[0], static_cast<std::size_t>(corner_element), 8);
  EXPECT_EQ(s.tension[ef], 0.0);
  EXPECT_LT(s.fint_x[corner], 0.2 * reaction_before);
  // ... and its yarns stay unloaded while the pull goes on.
  for (std::int64_t k = break_step + 1; k < break_step + 200; ++k) {
    sheet_step(s, t.gather, {k, k * dt, {0, 0, 0}}, {dt, kAlpha, true});
    ASSERT_EQ(s.tension[ef], 0.0);
  }
  EXPECT_GT(s.stretch[ef] - 1, 0.02);
  // Energy: the supports' work went into elastic energy, damping, kinetic and the break.
  const SheetEnergy end = sheet_energy(s, t.gather);
  EXPECT_GT(end.ledger.broken_J, 0.0);
  RecordProperty("break_step", std::to_string(break_step));
  // The balance relative to the supports' work: 2e-8 up to the break; the released
  // energy then sets the strip ringing with fibres going slack and taut, where the
  // leapfrog's O(dt^2) terms are largest (sheet_time_step.h): measured -8.5e-4 at the end.
  constexpr double kBalance = 5e-3;
  const double work = end.ledger.work_supports_J - start.ledger.work_supports_J;
  RecordProperty("balance_residual_rel", sci(end.balance_residual(start) / work));
  EXPECT_LT(std::fabs(end.balance_residual(start)), kBalance * work);
}

}  // namespace
}  // namespace voidspan::dem
