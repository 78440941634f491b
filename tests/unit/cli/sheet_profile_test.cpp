// The extraction along the sheet on hand-made states with a known answer: a sheet
// deformed to a prescribed parabola (sag and strain profiles), fibre tensions of known
// value (tension along x), and contact forces of known magnitude on each face (the
// binned stresses).
#include <gtest/gtest.h>

#include <cmath>

#include "sheet_profile.h"

namespace voidspan::cli {
namespace {

using dem::Vec3d;

/// A flat rectangular mesh [x0, x0 + L] x [0, W], nx x ny cells of two triangles each
/// (counter-clockwise seen from +z), displaced by u(x, y).
template <class U>
dem::SheetOutput grid(double x0, double L, double W, int nx, int ny, std::size_t families, U u) {
  dem::SheetOutput s;
  s.names = {"sheet"};
  s.mass_scaling = {1.0};
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const Vec3d ref{x0 + L * i / nx, W * j / ny, 0.0};
      const Vec3d d = u(ref[0], ref[1]);
      s.displacement.push_back(d);
      s.position.push_back({ref[0] + d[0], ref[1] + d[1], ref[2] + d[2]});
      s.node_sheet.push_back(0);
    }
  const auto id = [ny](int i, int j) { return static_cast<std::int32_t>(i * (ny + 1) + j); };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  s.element_sheet.assign(s.triangles.size(), 0);
  s.families = families;
  s.strain.assign(s.triangles.size() * families, 0.0);
  s.tension_N_per_m.assign(s.triangles.size() * families, 0.0);
  return s;
}

TEST(SheetProfile, ParabolaGivesTheSagAndTheChordStrain) {
  // w(x) = 4 f x (L - x) / L^2 downwards (x from the sheet's left end), u_x = a sin(pi x / L).
  const double x0 = 1.5, L = 2.0, W = 0.5, f = 0.2, a = 0.01;
  const int nx = 40, ny = 5;
  const auto w = [&](double x) { return 4 * f * x * (L - x) / (L * L); };
  const auto ux = [&](double x) { return a * std::sin(M_PI * x / L); };
  const dem::SheetOutput s = grid(x0, L, W, nx, ny, 1, [&](double x, double) {
    return Vec3d{ux(x - x0), 0.0, -w(x - x0)};
  });
  const SheetProfile p = extract_sheet_profile(s, {}, {x0, W, 0.1, {0.0}});
  ASSERT_EQ(p.node_x_m.size(), static_cast<std::size_t>(nx + 1));
  ASSERT_EQ(p.x_m.size(), static_cast<std::size_t>(nx));
  const double h = L / nx;
  for (int i = 0; i <= nx; ++i) {
    EXPECT_NEAR(p.node_x_m[i], i * h, 1e-12);
    EXPECT_NEAR(p.node_sag_m[i], w(i * h), 1e-9);
    EXPECT_NEAR(p.node_ux_m[i], ux(i * h), 1e-9);
  }
  for (int i = 0; i < nx; ++i) {
    const double xa = i * h, xb = xa + h;
    const double chord = std::hypot(h + ux(xb) - ux(xa), w(xb) - w(xa));
    EXPECT_NEAR(p.x_m[i], xa + 0.5 * h, 1e-12);
    EXPECT_NEAR(p.strain[i], chord / h - 1.0, 1e-9) << i;
    EXPECT_NEAR(p.sag_m[i], 0.5 * (w(xa) + w(xb)), 1e-9);
  }
  // Interpolation at the middle of the span (a row boundary: the mean of two rows).
  EXPECT_NEAR(p.at(p.sag_m, 1.0), 0.5 * (p.sag_m[19] + p.sag_m[20]), 1e-12);
}

TEST(SheetProfile, ReferenceDisplacementsAreSubtracted) {
  const dem::SheetOutput s = grid(0.0, 1.0, 0.2, 10, 2, 1, [](double x, double) { return Vec3d{0.0, 0.0, -0.1 * x}; });
  const std::vector<Vec3d> ref(s.position.size(), Vec3d{0.0, 0.0, -0.05});
  const SheetProfile p = extract_sheet_profile(s, {}, {0.0, 0.2, 0.1, {0.0}}, ref);
  for (std::size_t i = 0; i < p.node_x_m.size(); ++i) EXPECT_NEAR(p.node_sag_m[i], 0.1 * p.node_x_m[i] - 0.05, 1e-12);
}

TEST(SheetProfile, TensionAlongXSumsTheFamiliesWithCosSquared) {
  // Families at 0, 45 and 90 deg with tensions 3, 2 and 7 N/m in every element:
  // T_x = 3 + 2 / 2 + 0 = 4 N/m; one column at 8 N/m more yarn tension.
  dem::SheetOutput s = grid(0.0, 1.0, 0.2, 10, 2, 3, [](double, double) { return Vec3d{0, 0, 0}; });
  for (std::size_t e = 0; e < s.triangles.size(); ++e) {
    const double extra = (e / 4 == 3) ? 8.0 : 0.0;  // elements 12..15: column 3 (2 per cell, 2 cells across)
    s.tension_N_per_m[e * 3 + 0] = 3.0 + extra;
    s.tension_N_per_m[e * 3 + 1] = 2.0;
    s.tension_N_per_m[e * 3 + 2] = 7.0;
  }
  const SheetProfile p = extract_sheet_profile(s, {}, {0.0, 0.2, 0.1, {0.0, 45.0, 90.0}});
  ASSERT_EQ(p.tension_N_per_m.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(p.tension_N_per_m[k], k == 3 ? 12.0 : 4.0, 1e-12) << k;
}

TEST(SheetProfile, ContactForcesBinnedPerFaceGiveTheStresses) {
  // A flat sheet 0..1 m x 0.2 m, 10 columns of 0.1 m; a window of 0.2 m (area 0.04 m2).
  const dem::SheetOutput s = grid(0.0, 1.0, 0.2, 10, 2, 1, [](double, double) { return Vec3d{0, 0, 0}; });
  std::vector<dem::ContactRecord> contacts;
  const auto add = [&](std::int32_t element, bool upper, double fn, double ft) {
    dem::ContactRecord c;
    c.kind = dem::ContactKind::particle_sheet;
    c.body_b = element;
    c.normal = upper ? Vec3d{0, 0, -1} : Vec3d{0, 0, 1};  // from the sphere towards the sheet
    c.force = {ft, 0.0, upper ? -fn : fn};                 // on the sheet
    contacts.push_back(c);
  };
  // Column 5 (x 0.5-0.6): elements 20..23. Upper: 3 contacts of 10 N down and 2 N along
  // +x; lower: 2 contacts of 12 N up and -1.5 N along x. A particle-wall contact is ignored.
  add(20, true, 10, 2);
  add(21, true, 10, 2);
  add(22, true, 10, 2);
  add(23, false, 12, -1.5);
  add(20, false, 12, -1.5);
  dem::ContactRecord wall;
  wall.kind = dem::ContactKind::particle_wall;
  wall.body_b = 20;
  wall.force = {0, 0, 1e6};
  contacts.push_back(wall);
  const SheetProfile p = extract_sheet_profile(s, contacts, {0.0, 0.2, 0.2, {0.0}});
  EXPECT_EQ(p.upper_contacts, 3u);
  EXPECT_EQ(p.lower_contacts, 2u);
  // Row k (centre 0.05 + 0.1 k) sees the elements whose centroids lie within +-0.1 m.
  // Column 5's centroids: 0.5667 m (even elements 20, 22) and 0.5333 m (21, 23); so row 5
  // sees all five contacts, row 4 only those on 21 and 23, row 6 those on 20 and 22.
  const double area = 0.2 * 0.2;
  const double nu[10] = {0, 0, 0, 0, 10, 30, 20, 0, 0, 0}, tu[10] = {0, 0, 0, 0, 2, 6, 4, 0, 0, 0};
  const double nl[10] = {0, 0, 0, 0, 12, 24, 12, 0, 0, 0}, tl[10] = {0, 0, 0, 0, -1.5, -3, -1.5, 0, 0, 0};
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_NEAR(p.normal_upper_Pa[k], nu[k] / area, 1e-9) << k;
    EXPECT_NEAR(p.shear_upper_Pa[k], tu[k] / area, 1e-9) << k;
    EXPECT_NEAR(p.normal_lower_Pa[k], nl[k] / area, 1e-9) << k;
    EXPECT_NEAR(p.shear_lower_Pa[k], tl[k] / area, 1e-9) << k;
  }
}

TEST(SheetProfile, SurfaceSettlementOfTheTopLayerInTheWindow) {
  std::map<std::int64_t, Vec3d> ref, now;
  // Three top particles over the centre settle 0.1, 0.2, 0.3 m; a deep one 1 m (not in the
  // top layer) and one outside the window 5 m: the mean is 0.2 m.
  ref[1] = {0.50, 0, 1.00}; now[1] = {0.50, 0, 0.90};
  ref[2] = {0.52, 0, 0.98}; now[2] = {0.52, 0, 0.78};
  ref[3] = {0.48, 0, 0.99}; now[3] = {0.48, 0, 0.69};
  ref[4] = {0.50, 0, 0.50}; now[4] = {0.50, 0, -0.50};
  ref[5] = {0.90, 0, 1.00}; now[5] = {0.90, 0, -4.00};
  EXPECT_NEAR(surface_settlement(ref, now, 0.5, 0.05, 0.05), 0.2, 1e-12);
  EXPECT_TRUE(std::isnan(surface_settlement(ref, now, 3.0, 0.05, 0.05)));
}

}  // namespace
}  // namespace voidspan::cli
