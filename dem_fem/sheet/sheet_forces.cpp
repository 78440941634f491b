#include "dem_fem/sheet/sheet_forces.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "dem_fem/model/simd_clones.h"

namespace voidspan::dem {

namespace {

constexpr std::uint8_t kIntact = 0, kBroken = 1, kBrokenNow = 2;

/// What the element and node passes of one sheet read and write. Passed by value into
/// the range functions, whose loops then use local restrict pointers: a lambda capturing
/// the pointers by reference reloaded each one from the closure at every use.
struct SheetArrays {
  const FibreFamily* fam;
  const double *x, *y, *z, *area0, *c0, *c1, *c2, *area;
  const std::int32_t *n0, *n1, *n2, *node_first, *node_slot;
  double *stretch, *tension, *sx, *sy, *sz, *px, *py, *pz, *fx, *fy, *fz, *gx, *gy, *gz;
  std::uint8_t* broken;
  std::size_t e_first, ne, ef_first, K, n_first;
  double p6;          // follower pressure / 6
  double qx, qy, qz;  // dead load + weight per unit reference area
};

SheetArrays arrays(SheetStore& s, SheetGather& g, const SheetInfo& info, const SheetVec3& gravity) {
  SheetArrays a;
  a.fam = s.families.data() + info.family_first;
  a.x = s.x.data(), a.y = s.y.data(), a.z = s.z.data();
  a.area0 = s.area0.data(), a.c0 = s.c0.data(), a.c1 = s.c1.data(), a.c2 = s.c2.data(), a.area = s.area.data();
  a.n0 = s.n0.data(), a.n1 = s.n1.data(), a.n2 = s.n2.data();
  a.node_first = g.node_first.data(), a.node_slot = g.node_slot.data();
  a.stretch = s.stretch.data(), a.tension = s.tension.data(), a.broken = s.broken.data();
  a.sx = g.sx.data(), a.sy = g.sy.data(), a.sz = g.sz.data(), a.px = g.px.data(), a.py = g.py.data(),
  a.pz = g.pz.data();
  a.fx = s.fx.data(), a.fy = s.fy.data(), a.fz = s.fz.data();
  a.gx = s.fint_x.data(), a.gy = s.fint_y.data(), a.gz = s.fint_z.data();
  a.e_first = static_cast<std::size_t>(info.element_first);
  a.ne = static_cast<std::size_t>(info.element_count);
  a.ef_first = info.ef_first;
  a.K = static_cast<std::size_t>(info.family_count);
  a.n_first = static_cast<std::size_t>(info.node_first);
  // Exact split of p A n over the 3 nodes of a linear triangle: (p/6)(x1-x0)x(x2-x0).
  a.p6 = info.loads.follower_pressure_Pa / 6.0;
  // Dead load and weight; the weight with the physical rho_s, not the (scaled) inertia.
  a.qx = info.loads.dead_load_Pa[0] + info.areal_mass_kg_per_m2 * gravity[0];
  a.qy = info.loads.dead_load_Pa[1] + info.areal_mass_kg_per_m2 * gravity[1];
  a.qz = info.loads.dead_load_Pa[2] + info.areal_mass_kg_per_m2 * gravity[2];
  return a;
}

/// Elements per block of the element pass: their node coordinates and nodal forces live
/// in small local arrays, so each family runs as one branch-free loop over the block's
/// contiguous elements (SIMD) instead of a chain of dependent sqrt and divisions.
constexpr std::size_t kElementBlock = 64;
constexpr double kTinyStretch = 1e-300;

/// Elements [q_first, q_last) of the sheet (local indices): internal forces into the
/// element's slots, the follower-pressure share into its pressure slot. Returns the
/// number of new breaks (marked kBrokenNow, logged by the caller in a fixed order). Each
/// element's result depends on nothing but its own data, in a fixed order of families,
/// so it is the same bits whatever the block or thread that computes it.
template <bool Pressure>
VOIDSPAN_SIMD_CLONES std::size_t element_range(const SheetArrays A, std::size_t q_first, std::size_t q_last) {
  const std::int32_t* __restrict n0 = A.n0;
  const std::int32_t* __restrict n1 = A.n1;
  const std::int32_t* __restrict n2 = A.n2;
  const std::size_t ne = A.ne;
  alignas(64) double X[9][kElementBlock];  // x0 y0 z0 x1 y1 z1 x2 y2 z2
  alignas(64) double F[9][kElementBlock];  // nodal forces, same order
  alignas(64) double area0[kElementBlock];
  std::size_t new_breaks = 0;
  for (std::size_t qb = q_first; qb < q_last; qb += kElementBlock) {
    const std::size_t nb = std::min(kElementBlock, q_last - qb);
    for (std::size_t j = 0; j < nb; ++j) {
      const std::size_t e = A.e_first + qb + j;
      const std::int32_t i[3] = {n0[e], n1[e], n2[e]};
      for (int c = 0; c < 3; ++c) {
        X[3 * c][j] = A.x[i[c]];
        X[3 * c + 1][j] = A.y[i[c]];
        X[3 * c + 2][j] = A.z[i[c]];
      }
      area0[j] = A.area0[e];
      for (int r = 0; r < 9; ++r) F[r][j] = 0.0;
    }
    for (std::size_t k = 0; k < A.K; ++k) {
      const std::size_t ef = A.ef_first + k * ne + qb;
      const double* __restrict c0 = A.c0 + ef;
      const double* __restrict c1 = A.c1 + ef;
      const double* __restrict c2 = A.c2 + ef;
      double* __restrict stretch = A.stretch + ef;
      double* __restrict tension = A.tension + ef;
      std::uint8_t* __restrict broken = A.broken + ef;
      const FibreFamily f = A.fam[k];
      // The break state as doubles for the main loop: mixing a byte array into it makes
      // the vectoriser pick byte-sized vector modes and give up.
      alignas(64) double intact[kElementBlock], now[kElementBlock];
      for (std::size_t j = 0; j < nb; ++j) intact[j] = broken[j] == kIntact ? 1.0 : 0.0;
      for (std::size_t j = 0; j < nb; ++j) {
        const double a = c0[j], b = c1[j], c = c2[j];
        // b_k = F a0_k = sum_i c_ik x_i: the current image of the unit reference fibre.
        const double bx = a * X[0][j] + b * X[3][j] + c * X[6][j];
        const double by = a * X[1][j] + b * X[4][j] + c * X[7][j];
        const double bz = a * X[2][j] + b * X[5][j] + c * X[8][j];
        const double lam = std::sqrt(bx * bx + by * by + bz * bz);
        const double eps = lam - 1.0;
        const double t_law = (eps > 0.0 ? f.stiffness_N_per_m : f.compression_stiffness_N_per_m) * eps;
        // Breaks now if intact and past its strain or strength; from then on carries nothing.
        const double past = std::max(eps > f.strain_at_break ? 1.0 : 0.0, t_law > f.strength_N_per_m ? 1.0 : 0.0);
        now[j] = intact[j] * past;
        const double t = t_law * (intact[j] - now[j]);
        stretch[j] = lam;
        tension[j] = t;
        // d lambda / d x_i = c_ik a_k, so f_int,i = A0 T c_ik b / lambda. A collapsed fibre,
        // lambda = 0, has b = 0 and so no force; the floor only keeps the quotient finite.
        const double sc = area0[j] * t / std::max(lam, kTinyStretch);
        const double sbx = sc * bx, sby = sc * by, sbz = sc * bz;
        F[0][j] += a * sbx, F[1][j] += a * sby, F[2][j] += a * sbz;
        F[3][j] += b * sbx, F[4][j] += b * sby, F[5][j] += b * sbz;
        F[6][j] += c * sbx, F[7][j] += c * sby, F[8][j] += c * sbz;
      }
      for (std::size_t j = 0; j < nb; ++j)
        if (now[j] != 0.0) {
          broken[j] = kBrokenNow;
          ++new_breaks;
        }
    }
    for (std::size_t j = 0; j < nb; ++j) {
      const std::size_t e = A.e_first + qb + j, sl = 3 * e;
      for (int c = 0; c < 3; ++c) {
        A.sx[sl + c] = F[3 * c][j];
        A.sy[sl + c] = F[3 * c + 1][j];
        A.sz[sl + c] = F[3 * c + 2][j];
      }
      if constexpr (Pressure) {
        const double ux = X[3][j] - X[0][j], uy = X[4][j] - X[1][j], uz = X[5][j] - X[2][j];
        const double vx = X[6][j] - X[0][j], vy = X[7][j] - X[1][j], vz = X[8][j] - X[2][j];
        A.px[e] = A.p6 * (uy * vz - uz * vy);
        A.py[e] = A.p6 * (uz * vx - ux * vz);
        A.pz[e] = A.p6 * (ux * vy - uy * vx);
      }
    }
  }
  return new_breaks;
}

/// Nodes [q_first, q_last) of the sheet (local indices): f_int = the sum of the node's
/// slots in CSR order; f += distributed loads.
template <bool Pressure>
void node_range(const SheetArrays A, std::size_t q_first, std::size_t q_last) {
  // Gathers through slot indices cannot vectorise: the arrays are read through A as is.
  for (std::size_t q = q_first; q < q_last; ++q) {
    const std::size_t i = A.n_first + q;
    double ix = 0, iy = 0, iz = 0, ex = 0, ey = 0, ez = 0;
    for (std::int32_t j = A.node_first[i]; j < A.node_first[i + 1]; ++j) {
      const std::int32_t sl = A.node_slot[j];
      ix += A.sx[sl], iy += A.sy[sl], iz += A.sz[sl];
      if constexpr (Pressure) ex += A.px[sl / 3], ey += A.py[sl / 3], ez += A.pz[sl / 3];
    }
    A.gx[i] = ix, A.gy[i] = iy, A.gz[i] = iz;
    A.fx[i] += A.qx * A.area[i] + ex;
    A.fy[i] += A.qy * A.area[i] + ey;
    A.fz[i] += A.qz * A.area[i] + ez;
  }
}

/// Both passes of one sheet; returns the number of new breaks.
template <bool Pressure>
std::size_t sheet_passes(SheetStore& s, SheetGather& g, const SheetInfo& info, const SheetVec3& gravity) {
  const SheetArrays A = arrays(s, g, info, gravity);
  const auto ne = static_cast<std::size_t>(info.element_count), nn = static_cast<std::size_t>(info.node_count);
  std::atomic<std::size_t> new_breaks{0};  // one add per range: an integer sum, order-free
  sheet_parallel_ranges(g, ne, ne, [&](std::size_t q0, std::size_t q1) {
    if (const std::size_t b = element_range<Pressure>(A, q0, q1); b > 0) new_breaks += b;
  });
  sheet_parallel_ranges(g, nn, nn, [&](std::size_t q0, std::size_t q1) { node_range<Pressure>(A, q0, q1); });
  return new_breaks.load();
}

/// Records the breaks of this evaluation in element, family order and books their energy.
void record_breaks(SheetStore& s, const SheetInfo& info, int sheet, const SheetForceStep& st) {
  const auto K = static_cast<std::size_t>(info.family_count);
  for (std::int32_t q = 0; q < info.element_count; ++q) {
    const std::size_t e = static_cast<std::size_t>(info.element_first + q);
    for (std::size_t k = 0; k < K; ++k) {
      const std::size_t ef = element_family_index(info, e, k);
      if (s.broken[ef] != kBrokenNow) continue;
      s.broken[ef] = kBroken;
      const FibreFamily& f = s.families[info.family_first + k];
      SheetBreakEvent ev;
      ev.sheet = sheet;
      ev.element = static_cast<std::int32_t>(e);
      ev.family = static_cast<std::int32_t>(k);
      ev.step = st.step;
      ev.time_s = st.time_s;
      ev.stretch = s.stretch[ef];
      ev.tension_N_per_m = fibre_tension(f, ev.stretch);
      // The family's stretch at x^{n-1/2}: b = sum_i c_i x_i, taken back by (dt/2) sum_i c_i v_i.
      const std::size_t nd[3] = {static_cast<std::size_t>(s.n0[e]), static_cast<std::size_t>(s.n1[e]),
                                 static_cast<std::size_t>(s.n2[e])};
      const double c[3] = {s.c0[ef], s.c1[ef], s.c2[ef]};
      const double h = 0.5 * st.dt_s;
      double b[3] = {0.0, 0.0, 0.0};
      for (int i = 0; i < 3; ++i) {
        b[0] += c[i] * (s.x[nd[i]] - h * s.vx[nd[i]]);
        b[1] += c[i] * (s.y[nd[i]] - h * s.vy[nd[i]]);
        b[2] += c[i] * (s.z[nd[i]] - h * s.vz[nd[i]]);
      }
      const double lambda_half = h > 0.0 ? std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) : ev.stretch;
      ev.energy_J = s.area0[e] * fibre_energy_density(f, lambda_half);
      s.ledger.broken_J += ev.energy_J;
      s.breaks.push_back(ev);
    }
  }
}

}  // namespace

std::size_t compute_sheet_forces(SheetStore& s, SheetGather& g, const SheetForceStep& st) {
  s.ledger.elastic_lag_J = 0.0;  // the elastic energy is now that of these positions
  std::size_t total = 0;
  for (std::size_t k = 0; k < s.sheets.size(); ++k) {
    const SheetInfo& info = s.sheets[k];
    const std::size_t nb = info.loads.follower_pressure_Pa != 0.0
                               ? sheet_passes<true>(s, g, info, st.gravity_m_per_s2)
                               : sheet_passes<false>(s, g, info, st.gravity_m_per_s2);
    if (nb > 0) record_breaks(s, info, static_cast<int>(k), st);
    total += nb;
  }
  return total;
}

double sheet_elastic_energy(const SheetStore& s, SheetGather& g) {
  double total = 0.0;
  for (const SheetInfo& info : s.sheets) {
    const std::size_t K = static_cast<std::size_t>(info.family_count);
    const std::size_t ne = static_cast<std::size_t>(info.element_count);
    const FibreFamily* fam = s.families.data() + info.family_first;
    for_each_sheet_block(g, ne, [&](std::size_t b, std::size_t q0, std::size_t q1) {
      double sum = 0.0;
      for (std::size_t q = q0; q < q1; ++q) {
        double w = 0.0;
        for (std::size_t k = 0; k < K; ++k) {
          const std::size_t ef = element_family_index(info, info.element_first + q, k);
          if (s.broken[ef] == kIntact) w += fibre_energy_density(fam[k], s.stretch[ef]);
        }
        sum += s.area0[info.element_first + q] * w;
      }
      g.block_sums[b * kSheetBlockTerms] = sum;
    });
    total += sum_sheet_blocks(g, sheet_block_count(ne), 0);
  }
  return total;
}

SheetVec3 reference_fibre_direction(const SheetStore& s, std::size_t e, int k) {
  const SheetInfo& info = s.sheets[static_cast<std::size_t>(s.element_sheet[e])];
  const std::size_t ef = element_family_index(info, e, static_cast<std::size_t>(k));
  const std::int32_t n[3] = {s.n0[e], s.n1[e], s.n2[e]};
  const double c[3] = {s.c0[ef], s.c1[ef], s.c2[ef]};
  SheetVec3 a{0.0, 0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    a[0] += c[i] * s.x_ref[n[i]];
    a[1] += c[i] * s.y_ref[n[i]];
    a[2] += c[i] * s.z_ref[n[i]];
  }
  return a;
}

std::array<double, 9> element_membrane_force(const SheetStore& s, std::size_t e) {
  const SheetInfo& info = s.sheets[static_cast<std::size_t>(s.element_sheet[e])];
  std::array<double, 9> n{};
  for (int k = 0; k < info.family_count; ++k) {
    const double t = s.tension[element_family_index(info, e, static_cast<std::size_t>(k))];
    const SheetVec3 a = reference_fibre_direction(s, e, k);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) n[3 * r + c] += t * a[r] * a[c];
  }
  return n;
}

}  // namespace voidspan::dem
