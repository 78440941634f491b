// The contact law and its energy terms (fem-dem §2.4, §2.5, §4.12), and the dt bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem_fem/sheet/sheet_contact_energy.h"
#include "dem_fem/sheet/sheet_contact_law.h"
#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using scv::V3;
using namespace scv;

/// Energy sums of ~1e3 steps of terms of ~1e-6 J: round-off relative to the total work.
constexpr double kEnergyRel = 1e-10;

TEST(SheetContactLaw, RotationKeepsMagnitudeOrDropsWithHeat) {
  const V3 ft_old{3.0, 0.0, 0.0};
  const double a = 0.5;
  const V3 n{std::sin(a), 0.0, std::cos(a)};  // normal tilted from +z towards +x
  SheetLawResult r = sheet_contact_law({n, 1e-4, {}, 1e5, 5e4, 1.0, 1e-6}, ft_old, 5e4);
  EXPECT_NEAR(norm(r.ft), 3.0, 1e-14);
  EXPECT_NEAR(dot(r.ft, n), 0.0, 1e-14);
  EXPECT_EQ(r.heat, 0.0);
  EXPECT_FALSE(r.sliding);
  // The old spring along the new normal has no tangential projection: lost, booked.
  r = sheet_contact_law({{1, 0, 0}, 1e-4, {}, 1e5, 5e4, 1.0, 1e-6}, ft_old, 5e4);
  EXPECT_EQ(norm(r.ft), 0.0);
  EXPECT_DOUBLE_EQ(r.heat, 0.5 * 9.0 / 5e4);
  // Cap: tan(delta) k_n U_n.
  r = sheet_contact_law({{0, 0, 1}, 1e-4, {-1.0, 0, 0}, 1e5, 5e4, 0.5, 1e-3}, {}, 5e4);
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(norm(r.ft), 0.5 * 1e5 * 1e-4, 1e-14);
  EXPECT_GT(r.ft.x, 0.0);  // opposes the relative motion
}

TEST(SheetContactLaw, TangentialWorkSplitsExactly) {
  // -F_t.dU_t = dE_spring + heat + centring each step (sheet_contact_law.h), over a random
  // stick/slip history with a normal that also wobbles.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  const double kn = 1e5, kt = 5e4, mu = 0.4, dt = 1e-4;
  V3 ft{};
  double work = 0.0, heat = 0.0, centring = 0.0;
  int slides = 0;
  for (int it = 0; it < 2000; ++it) {
    const V3 n0{0.02 * g(rng), 0.02 * g(rng), 1.0};
    const V3 n = (1.0 / norm(n0)) * n0;
    const double un = 1e-4 * (1.0 + 0.3 * std::sin(0.01 * it));
    const V3 v{0.3 * g(rng), 0.3 * g(rng), 0.1 * g(rng)};
    const SheetLawResult r = sheet_contact_law({n, un, v, kn, kt, mu, dt}, ft, kt);
    const V3 vt = v - dot(v, n) * n;
    work += -dot(r.ft, vt) * dt;
    heat += r.heat;
    centring += r.centring;
    slides += r.sliding ? 1 : 0;
    ft = r.ft;
  }
  EXPECT_GT(slides, 100);
  EXPECT_LT(slides, 1900);
  const double stored = 0.5 * norm2(ft) / kt;
  EXPECT_NEAR(work, stored + heat + centring, kEnergyRel * (std::fabs(work) + heat));
  EXPECT_GT(heat, 0.0);
}

TEST(SheetContactLaw, NormalCentringIsTheSumByParts) {
  // A sphere bouncing on a pinned flat sheet (leapfrog, no gravity after release): the
  // step's centring_normal, summed over the episode including the lost slot's lag, must
  // equal k_n dt/2 sum_n U_n^n (v^{n+1/2} - v^{n-1/2}) computed directly.
  const double R = 0.01, kn = 1e5, m = 0.01, dt = 1e-5;
  const SheetProps p = test::sphere_props(0.002, kn, kn, R);
  test::Harness H(test::flat_sheet(4, 4, 0.01, -2, -2, test::Diagonals::kSame, p));
  test::TestSpheres sp;
  sp.add(0.003, 0.001, R + 0.001 + 1e-5, R);
  sp.vz[0] = -0.2;
  double booked = 0.0, direct = 0.0;
  bool touched = false;
  for (int it = 0; it < 4000; ++it) {
    const SheetContactResult& r = H.step(sp, dt);
    booked += r.energy.centring_normal;
    const double fz = r.sphere.empty() ? 0.0 : r.fz[0];
    const double un = H.slots.size() == 1 ? H.slots.un[0] : 0.0;
    const double v_old = sp.vz[0];
    sp.vz[0] += dt * fz / m;
    direct += 0.5 * kn * dt * un * (sp.vz[0] - v_old);
    sp.z[0] += dt * sp.vz[0];
    touched = touched || !r.sphere.empty();
    if (touched && r.sphere.empty()) break;
  }
  ASSERT_TRUE(touched);
  EXPECT_GT(sp.vz[0], 0.19);  // bounced (elastic)
  EXPECT_NEAR(booked, direct, 1e-12 * std::fabs(direct));
  EXPECT_NE(direct, 0.0);
}

TEST(SheetContactDt, SingleAndGershgorinBounds) {
  const double k = 1e5, ip = 3.5 / 0.01, in = 1.0 / 0.002;
  EXPECT_DOUBLE_EQ(sheet_contact_dt_single(k, ip, in), 2.0 / std::sqrt(k * (ip + in)));
  EXPECT_TRUE(std::isinf(sheet_contact_dt_single(k, 0.0, 0.0)));
  // One node contact (weight 1): rank-one, Gershgorin is within (1 + sqrt(in/ip)) of exact.
  const SheetProps p = test::sphere_props(0.002, k, 0.5 * k, 0.01);
  test::Harness H(test::flat_sheet(2, 2, 0.01, 0, 0, test::Diagonals::kSame, p));
  test::TestSpheres sp;
  sp.add(0.01, 0.01, 0.0109, 0.01);  // over the centre node
  H.step(sp, 1e-6);
  ASSERT_EQ(H.slots.size(), 1u);
  std::vector<double> sp_im = {ip}, node_im(H.sheet.n_nodes(), in);
  const SheetContactDtEstimate e = sheet_contact_dt_bound(H.slots, H.topo, sp_im, node_im);
  const double exact = sheet_contact_dt_single(k, ip, H.topo.kind(H.slots.feature[0]) == SheetFeatureKind::kNode
                                                          ? in
                                                          : in * (H.slots.w0[0] * H.slots.w0[0] +
                                                                  H.slots.w1[0] * H.slots.w1[0] +
                                                                  H.slots.w2[0] * H.slots.w2[0]));
  EXPECT_LE(e.dt, exact * (1 + 1e-12));
  EXPECT_GT(e.dt, 0.5 * exact);
  // Pinned nodes: only the particle moves, the bound is that of a wall contact.
  std::fill(node_im.begin(), node_im.end(), 0.0);
  EXPECT_DOUBLE_EQ(sheet_contact_dt_bound(H.slots, H.topo, sp_im, node_im).dt, 2.0 / std::sqrt(k * ip));
}

}  // namespace
}  // namespace voidspan::dem
