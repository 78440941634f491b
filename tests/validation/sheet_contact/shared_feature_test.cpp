// A sphere over a shared edge or a shared node (valence 4, 6, 8) of a flat sheet: the
// 2..8 triangles that find it must give one contact and one force k_n U_n (fem-dem §2.3),
// both when placed with an overlap and when dropped (elastic impact: a doubled force
// would shorten the contact by sqrt(2)).
#include <gtest/gtest.h>

#include <cmath>

#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

using test::Diagonals;
using test::kPi;

constexpr double kR = 0.01, kH = 0.01, kKn = 1e5, kE = 0.002;
/// F = k_n (reach - z): z carries ~1e-18 m of round-off against U = 1e-4 m.
constexpr double kForceRel = 1e-11;

SheetProps props() { return test::sphere_props(kE, kKn, 0.5 * kKn, kR); }

struct Spot {
  const char* what;
  Diagonals mesh;
  double x, y;  // in units of h
  std::uint32_t valence;  // triangles around the node (0: an edge)
};

// Meshes span cells 0..6: node (3, 3) has valence 6 (same diagonals) or 8 (union jack,
// i + j even), node (3, 4) valence 4 (union jack).
const Spot kSpots[] = {
    {"node, valence 6", Diagonals::kSame, 3, 3, 6},
    {"node, valence 8", Diagonals::kUnionJack, 3, 3, 8},
    {"node, valence 4", Diagonals::kUnionJack, 3, 4, 4},
    {"grid edge (x)", Diagonals::kSame, 3.5, 3, 0},
    {"grid edge (y)", Diagonals::kSame, 3, 3.5, 0},
    {"diagonal edge", Diagonals::kSame, 3.5, 3.5, 0},
    {"diagonal edge, union jack", Diagonals::kUnionJack, 3.5, 3.5, 0},
};

TEST(SheetContactSharedFeature, PlacedOverEdgeOrNodeGivesOneForce) {
  const double U = 1e-4;
  for (const Spot& s : kSpots) {
    test::Harness H(test::flat_sheet(6, 6, kH, 0, 0, s.mesh, props()));
    if (s.valence > 0) {
      const std::uint32_t v = static_cast<std::uint32_t>(s.y * 7 + s.x);
      ASSERT_EQ(H.topo.node_tri_begin[v + 1] - H.topo.node_tri_begin[v], s.valence) << s.what;
    }
    test::TestSpheres sp;
    sp.add(s.x * kH, s.y * kH, kR + 0.5 * kE - U, kR);
    const SheetContactResult& r = H.step(sp, 1e-6);
    ASSERT_EQ(r.counts.contacts, 1u) << s.what;
    EXPECT_NEAR(r.fz[0], kKn * U, kForceRel * kKn * U) << s.what;
    EXPECT_NEAR(std::hypot(r.fx[0], r.fy[0]), 0.0, 1e-12 * kKn * U) << s.what;
    double fz_nodes = 0.0;
    for (double f : r.nfz) fz_nodes += f;
    EXPECT_NEAR(fz_nodes, -r.fz[0], 1e-14 * r.fz[0]);
    const char* kind[] = {"face", "edge", "node"};
    std::printf("[ shared feature ] %-26s -> 1 contact, %s feature, F = %.15g N (k_n U = %.15g)\n", s.what,
                kind[static_cast<int>(H.topo.kind(H.slots.feature[0]))], r.fz[0], kKn * U);
  }
}

TEST(SheetContactSharedFeature, DroppedOnNodeOrEdgeBouncesLikeOneSpring) {
  // No gravity, no damping: t_c = pi sqrt(m/k_n), rebound speed = impact speed,
  // U_max = v0 sqrt(m/k_n).
  const double m = 2650.0 * 4.0 / 3.0 * kPi * kR * kR * kR, v0 = 0.5, dt = 1e-6;
  const double tc = kPi * std::sqrt(m / kKn), umax = v0 * std::sqrt(m / kKn);
  for (const Spot& s : kSpots) {
    test::Harness H(test::flat_sheet(6, 6, kH, 0, 0, s.mesh, props()));
    test::TestSpheres sp;
    sp.add(s.x * kH, s.y * kH, kR + 0.5 * kE + 2e-5, kR);
    sp.vz[0] = -v0;
    std::uint32_t most = 0;
    long in_contact = 0;
    double fmax = 0.0;
    for (long k = 0; k < 4000; ++k) {
      const SheetContactResult& r = H.step(sp, dt);
      most = std::max(most, r.counts.contacts);
      const double fz = r.sphere.empty() ? 0.0 : r.fz[0];
      in_contact += r.sphere.empty() ? 0 : 1;
      fmax = std::max(fmax, fz);
      sp.vz[0] += dt * fz / m;
      sp.z[0] += dt * sp.vz[0];
    }
    EXPECT_EQ(most, 1u) << s.what;
    // Leapfrog with omega dt = 3e-3: duration within 2 steps, energy to (omega dt)^2.
    EXPECT_NEAR(static_cast<double>(in_contact) * dt, tc, 2 * dt) << s.what;
    EXPECT_NEAR(sp.vz[0], v0, 1e-5 * v0) << s.what;
    EXPECT_NEAR(fmax, kKn * umax, 1e-4 * kKn * umax) << s.what;
    std::printf("[ drop ] %-26s: t_c = %.6f ms (pi sqrt(m/k) = %.6f), rebound %.8f m/s, F_max = %.6f N (%.6f)\n",
                s.what, in_contact * dt * 1e3, tc * 1e3, sp.vz[0], fmax, kKn * umax);
  }
}

}  // namespace
}  // namespace voidspan::dem
