// Small scenes for the particle-sheet contact tests: structured sheets, sphere sets and
// a harness that runs broad phase + step like the engine will.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "dem_fem/sheet/sheet_contact_broad_phase.h"
#include "dem_fem/sheet/sheet_contact_step.h"
#include "dem_fem/sheet/sheet_topology.h"

namespace voidspan::dem::test {

inline constexpr double kPi = 3.14159265358979323846;

/// Interface modulus giving stiffness k for a sphere of radius R (k = E pi R^2).
inline double modulus_for(double k, double R) { return k / (kPi * R * R); }

/// A sheet of `thickness` whose contact with a sphere of radius R has stiffnesses kn and
/// kt, and friction angle `delta` [rad] on both faces (the defaults when not given).
inline SheetProps sphere_props(double thickness, double kn, double kt, double R, std::optional<double> delta = {}) {
  SheetProps p{.thickness = thickness, .e_ni = modulus_for(kn, R), .e_ti = modulus_for(kt, R)};
  if (delta) p.delta_upper = p.delta_lower = *delta;
  return p;
}

struct TestSheet {
  std::vector<double> x, y, z, vx, vy, vz;
  std::vector<std::array<std::uint32_t, 3>> tri;
  std::vector<std::uint32_t> tri_sheet;
  std::vector<SheetProps> props;

  std::uint32_t n_nodes() const { return static_cast<std::uint32_t>(x.size()); }
  SheetNodesView view() const { return {x, y, z, vx, vy, vz}; }
  std::uint32_t add_node(double px, double py, double pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    vx.push_back(0.0);
    vy.push_back(0.0);
    vz.push_back(0.0);
    return n_nodes() - 1;
  }
};

/// kSame: every cell split along (i,j)-(i+1,j+1): interior valence 6.
/// kUnionJack: diagonals alternate with the parity of i + j: valences 8 and 4.
enum class Diagonals { kSame, kUnionJack };

/// nx x ny cells of size h, node (i, j) at ((i0 + i) h, (j0 + j) h, height(x, y)) (an
/// integer times h, so node coordinates are exact multiples a test can hit); triangles
/// counter-clockwise seen from +z (reference normal up), all of sheet `sheet`.
template <class Height>
void add_grid_sheet(TestSheet& s, int nx, int ny, double h, int i0, int j0, Diagonals pattern, Height&& height,
                    std::uint32_t sheet = 0) {
  const std::uint32_t base = s.n_nodes();
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double px = (i0 + i) * h, py = (j0 + j) * h;
      s.add_node(px, py, height(px, py));
    }
  auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t p00 = id(i, j), p10 = id(i + 1, j), p01 = id(i, j + 1), p11 = id(i + 1, j + 1);
      if (pattern == Diagonals::kSame || (i + j) % 2 == 0) {
        s.tri.push_back({p00, p10, p11});
        s.tri.push_back({p00, p11, p01});
      } else {
        s.tri.push_back({p00, p10, p01});
        s.tri.push_back({p10, p11, p01});
      }
      s.tri_sheet.push_back(sheet);
      s.tri_sheet.push_back(sheet);
    }
}

inline TestSheet flat_sheet(int nx, int ny, double h, int i0, int j0, Diagonals pattern, const SheetProps& p) {
  TestSheet s;
  s.props = {p};
  add_grid_sheet(s, nx, ny, h, i0, j0, pattern, [](double, double) { return 0.0; });
  return s;
}

struct TestSpheres {
  std::vector<double> x, y, z, r, vx, vy, vz, wx, wy, wz;

  std::size_t size() const { return x.size(); }
  SheetSpheresView view() const { return {x, y, z, r, vx, vy, vz, wx, wy, wz}; }
  std::size_t add(double px, double py, double pz, double radius) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    r.push_back(radius);
    for (auto* a : {&vx, &vy, &vz, &wx, &wy, &wz}) a->push_back(0.0);
    return size() - 1;
  }
};

/// Broad phase + step, as the engine's contact stage will call them.
struct Harness {
  TestSheet sheet;
  SheetTopology topo;
  SheetBroadPhase bp;
  SheetContactStore slots;
  SheetContactWork work;
  SheetContactResult res;
  SheetContactParams params;
  double skin = 1e-3;

  explicit Harness(TestSheet s) : sheet(std::move(s)) {
    topo = build_sheet_topology(sheet.tri, sheet.tri_sheet, sheet.n_nodes());
  }
  const SheetContactResult& step(const TestSpheres& sp, double dt) {
    refresh_sheet_broad_phase(bp, topo, sheet.view(), sheet.props, sp.view(), skin);
    sheet_contact_step(topo, sheet.view(), sheet.props, sp.view(), bp, dt, params, slots, work, res);
    return res;
  }
  /// Index of sphere s in the result list, or -1.
  long find(std::uint32_t s) const {
    for (std::size_t q = 0; q < res.sphere.size(); ++q)
      if (res.sphere[q] == s) return static_cast<long>(q);
    return -1;
  }
};

}  // namespace voidspan::dem::test
