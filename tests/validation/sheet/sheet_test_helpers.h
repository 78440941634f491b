// Small builders shared by the sheet tests: a sheet made from a mesh and fibre groups,
// affine deformations, edge resultants and a damped relaxation loop. bench/ includes it
// too: no GoogleTest here.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "dem_fem/sheet/sheet_build.h"
#include "dem_fem/sheet/sheet_energy.h"
#include "dem_fem/sheet/sheet_forces.h"
#include "dem_fem/sheet/sheet_gather.h"
#include "dem_fem/sheet/sheet_integrate.h"
#include "dem_fem/sheet/sheet_mesh_generate.h"
#include "dem_fem/sheet/sheet_supports.h"
#include "dem_fem/sheet/sheet_time_step.h"

namespace voidspan::dem::test {

struct TestSheet {
  SheetStore store;
  SheetGather gather;
};

inline FibreGroupDef group(int count, double stiffness, StiffnessMeaning meaning = StiffnessMeaning::plane_strain,
                           double start_deg = 0.0) {
  FibreGroupDef g;
  g.count = count;
  g.stiffness_N_per_m = stiffness;
  g.meaning = meaning;
  g.start_deg = start_deg;
  return g;
}

inline SheetDef sheet_def(std::vector<FibreGroupDef> groups, double areal_mass = 0.5) {
  SheetDef d;
  d.name = "test";
  d.fibres = std::move(groups);
  d.areal_mass_kg_per_m2 = areal_mass;
  return d;
}

inline TestSheet make_sheet(const SheetMesh& mesh, const SheetDef& def, int threads = 1) {
  TestSheet t;
  add_sheet(t.store, mesh, def);
  t.gather = build_sheet_gather(t.store, threads);
  return t;
}

/// A length_u x length_v rectangle from the origin along x and y, cells_u x cells_v cells.
inline SheetMesh rectangle(double length_u, double length_v, int cells_u, int cells_v,
                           DiagonalPattern pattern = DiagonalPattern::alternating) {
  RectangularMeshDef d;
  d.length_u_m = length_u;
  d.length_v_m = length_v;
  d.cells_u = cells_u;
  d.cells_v = cells_v;
  d.pattern = pattern;
  return rectangular_sheet_mesh(d);
}

/// The unit square split along (0,0)-(1,1): the 2-triangle patch of fem-dem §4.1.
inline SheetMesh unit_square() {
  SheetMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

/// x = A X + t on every node (A row-major 3x3), velocities untouched.
inline void affine(SheetStore& s, const std::array<double, 9>& A, SheetVec3 t = {0, 0, 0}) {
  for (std::size_t i = 0; i < s.node_count(); ++i) {
    const double X = s.x_ref[i], Y = s.y_ref[i], Z = s.z_ref[i];
    s.x[i] = A[0] * X + A[1] * Y + A[2] * Z + t[0];
    s.y[i] = A[3] * X + A[4] * Y + A[5] * Z + t[1];
    s.z[i] = A[6] * X + A[7] * Y + A[8] * Z + t[2];
  }
}

inline std::array<double, 9> diag(double a, double b, double c = 1.0) { return {a, 0, 0, 0, b, 0, 0, 0, c}; }

inline std::array<double, 9> matmul(const std::array<double, 9>& A, const std::array<double, 9>& B) {
  std::array<double, 9> C{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) C[3 * r + c] += A[3 * r + k] * B[3 * k + c];
  return C;
}

/// Rotation by angle [rad] about a unit axis (Rodrigues).
inline std::array<double, 9> rotation(SheetVec3 axis, double angle) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n, c = std::cos(angle), s = std::sin(angle), C = 1 - c;
  return {c + x * x * C,     x * y * C - z * s, x * z * C + y * s, y * x * C + z * s, c + y * y * C,
          y * z * C - x * s, z * x * C - y * s, z * y * C + x * s, c + z * z * C};
}

/// A measured value for RecordProperty, 4 significant digits.
inline std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

inline void internal_forces(TestSheet& t) {
  clear_sheet_forces(t.store);
  compute_sheet_forces(t.store, t.gather, {});
}

/// Sum of f_int component `axis` over the nodes whose reference coordinate `along` is
/// within 1e-12 of `value` (an edge's resultant = its traction times its length).
inline double edge_force(const SheetStore& s, int along, double value, int axis) {
  const std::vector<double>* ref[3] = {&s.x_ref, &s.y_ref, &s.z_ref};
  const std::vector<double>* f[3] = {&s.fint_x, &s.fint_y, &s.fint_z};
  double sum = 0.0;
  for (std::size_t i = 0; i < s.node_count(); ++i)
    if (std::fabs((*ref[along])[i] - value) < 1e-12) sum += (*f[axis])[i];
  return sum;
}

inline SupportDef support(NodeSelectorDef::Kind kind, std::array<bool, 3> dofs = {true, true, true},
                          Motion motion = Motion::fixed, NodeSelectorDef::Edge edge = NodeSelectorDef::Edge::xmin) {
  SupportDef d;
  d.nodes.kind = kind;
  d.nodes.edge = edge;
  d.dofs = dofs;
  d.motion = motion;
  return d;
}

inline SupportDef edge_support(NodeSelectorDef::Edge edge, std::array<bool, 3> dofs = {true, true, true}) {
  return support(NodeSelectorDef::Kind::edge, dofs, Motion::fixed, edge);
}

struct RelaxResult {
  std::int64_t steps = 0;
  double ratio = INFINITY;  ///< sheet_unbalanced_force ratio at the end
  bool converged = false;
};

/// Damped explicit steps (Cundall alpha) until the unbalanced-force ratio is below
/// `target` (checked every `check_every` steps) or max_steps.
inline RelaxResult relax(TestSheet& t, double dt, double alpha, double target, std::int64_t max_steps,
                         std::int64_t check_every = 200) {
  RelaxResult r;
  SheetIntegrateDef def{dt, alpha, false};
  for (r.steps = 0; r.steps < max_steps;) {
    sheet_step(t.store, t.gather, {r.steps, r.steps * dt, {0, 0, 0}}, def);
    ++r.steps;
    if (r.steps % check_every == 0) {
      // The residual of the positions just reached: forces at x^{n+1}.
      clear_sheet_forces(t.store);
      compute_sheet_forces(t.store, t.gather, {});
      r.ratio = sheet_unbalanced_force(t.store, t.gather).ratio;
      if (r.ratio < target) {
        r.converged = true;
        break;
      }
    }
  }
  return r;
}

}  // namespace voidspan::dem::test
