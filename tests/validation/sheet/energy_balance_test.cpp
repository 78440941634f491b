// Energy ledger of the sheet (fem-dem §3.11 item 13, §4.12): external work (loads,
// gravity) + supports' work = kinetic + elastic + damping + broken energy, to O(dt^2)
// per step. Checked undamped (smooth vibration of a pre-stretched clamped disc under
// gravity: the residual must fall as dt^2) and damped (the strip's relaxation under
// follower pressure).
#include <gtest/gtest.h>

#include <cmath>

#include "validation/sheet/sheet_test_helpers.h"
#include "validation/sheet/strip_case.h"

namespace voidspan::dem {
namespace {

using namespace test;

// Undamped vibration at 0.4 dt_crit: measured residual 1.5e-8 of the peak kinetic
// energy (3.7e-9 at 0.2 dt_crit); the bound leaves room for other platforms' round-off.
constexpr double kUndamped = 1e-6;
// Halving dt must divide the residual by ~4 (second order); allow 3.5-4.5.
constexpr double kOrderLo = 3.5, kOrderHi = 4.5;
// Damped relaxation, relative to the external work: measured 5.4e-5 (the flat start is
// tension-free, so the fibres go slack and taut while the strip sags: not smooth).
constexpr double kDamped = 1e-3;

/// Peak kinetic energy and |residual| at the end of a vibration of the clamped disc:
/// pre-stretched 1 % (fibres taut), released from a smooth bulge w = A (1 - r^2/a^2)
/// under gravity, for a fixed duration.
std::pair<double, double> vibrate(double dt_factor) {
  DiscMeshDef md;
  md.radius_m = 0.5;
  md.rings = 6;
  TestSheet t = make_sheet(disc_sheet_mesh(md), sheet_def({group(8, 25e3), group(1, 1.1e6)}, 0.5));
  SheetStore& s = t.store;
  apply_sheet_support(s, 0, support(NodeSelectorDef::Kind::boundary));
  affine(s, diag(1.01, 1.01));
  for (std::size_t i = 0; i < s.node_count(); ++i)
    s.z[i] = 2e-3 * (1 - (s.x_ref[i] * s.x_ref[i] + s.y_ref[i] * s.y_ref[i]) / 0.25);
  const double dt_crit = sheet_critical_time_step(s).critical_s;
  const double dt = dt_factor * dt_crit;
  const auto steps = static_cast<std::int64_t>(std::round(2000 * 0.4 / dt_factor));
  const SheetVec3 g{0, 0, -9.81};
  // Gravity is an external load: its work is booked through f, like the dead load.
  internal_forces(t);
  const SheetEnergy start = sheet_energy(s, t.gather);
  double peak = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    sheet_step(s, t.gather, {k, k * dt, g}, {dt, 0.0, true});
    peak = std::max(peak, sheet_kinetic_energy(s, t.gather));
  }
  return {peak, std::fabs(sheet_energy(s, t.gather).balance_residual(start))};
}

TEST(SheetEnergyBalance, UndampedVibrationClosesToSecondOrder) {
  const auto [peak, r1] = vibrate(0.4);
  const auto [peak2, r2] = vibrate(0.2);
  RecordProperty("residual_rel_04", sci(r1 / peak));
  RecordProperty("residual_rel_02", sci(r2 / peak2));
  EXPECT_LT(r1, kUndamped * peak);
  EXPECT_GT(r1 / r2, kOrderLo);
  EXPECT_LT(r1 / r2, kOrderHi);
}

TEST(SheetEnergyBalance, DampedRelaxationUnderFollowerPressure) {
  SheetDef d = sheet_def({group(1, kStripStiffness)}, kStripArealMass);
  d.loads.follower_pressure_Pa = -kStripPressure;
  TestSheet t = make_sheet(rectangle(kStripSpan, kStripSpan / 20, 20, 1), d);
  apply_sheet_support(t.store, 0, support(NodeSelectorDef::Kind::all, {false, true, false}));
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmin));
  apply_sheet_support(t.store, 0, edge_support(NodeSelectorDef::Edge::xmax));
  const double dt = 0.5 * damped_time_step_factor(0.5) * sheet_critical_time_step(t.store).critical_s;
  internal_forces(t);
  const SheetEnergy start = sheet_energy(t.store, t.gather);
  for (int k = 0; k < 20000; ++k) sheet_step(t.store, t.gather, {k, k * dt, {0, 0, 0}}, {dt, 0.5, true});
  const SheetEnergy end = sheet_energy(t.store, t.gather);
  const double w = end.ledger.work_external_J - start.ledger.work_external_J;
  RecordProperty("residual_rel", sci(end.balance_residual(start) / w));
  EXPECT_GT(end.ledger.damping_J, 0.1 * w);  // damping took a good share ...
  EXPECT_LT(end.kinetic_J, 1e-6 * w);        // ... and the strip is at rest
  EXPECT_LT(std::fabs(end.balance_residual(start)), kDamped * w);
  // Fixed supports do no work.
  EXPECT_NEAR(end.ledger.work_supports_J, 0.0, 1e-12 * w);
}

}  // namespace
}  // namespace voidspan::dem
