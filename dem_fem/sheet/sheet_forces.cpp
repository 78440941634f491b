#include "dem_fem/sheet/sheet_forces.h"

#include <atomic>
#include <cmath>

namespace voidspan::dem {

namespace {

constexpr std::uint8_t kIntact = 0, kBroken = 1, kBrokenNow = 2;

/// Element pass of one sheet: internal forces into the element's slots (and the
/// follower-pressure share into its pressure slot). Returns the number of new breaks
/// (marked kBrokenNow, recorded by the caller in a fixed order).
template <bool Pressure>
std::size_t element_pass(SheetStore& s, SheetGather& g, const SheetInfo& info) {
  const std::size_t e_first = static_cast<std::size_t>(info.element_first);
  const std::size_t ne = static_cast<std::size_t>(info.element_count);
  const std::size_t K = static_cast<std::size_t>(info.family_count);
  const FibreFamily* __restrict fam = s.families.data() + info.family_first;
  const double* __restrict x = s.x.data();
  const double* __restrict y = s.y.data();
  const double* __restrict z = s.z.data();
  const std::int32_t* __restrict n0 = s.n0.data();
  const std::int32_t* __restrict n1 = s.n1.data();
  const std::int32_t* __restrict n2 = s.n2.data();
  const double* __restrict area0 = s.area0.data();
  const double* __restrict c0 = s.c0.data();
  const double* __restrict c1 = s.c1.data();
  const double* __restrict c2 = s.c2.data();
  double* __restrict stretch = s.stretch.data();
  double* __restrict tension = s.tension.data();
  std::uint8_t* __restrict broken = s.broken.data();
  double* __restrict sx = g.sx.data();
  double* __restrict sy = g.sy.data();
  double* __restrict sz = g.sz.data();
  double* __restrict px = g.px.data();
  double* __restrict py = g.py.data();
  double* __restrict pz = g.pz.data();
  // Exact split of p A n over the 3 nodes of a linear triangle: (p/6)(x1-x0)x(x2-x0).
  const double p6 = info.loads.follower_pressure_Pa / 6.0;
  std::atomic<std::size_t> new_breaks{0};  // one add per range: an integer sum, order-free
  sheet_parallel_ranges(g, ne, ne, [&](std::size_t q_first, std::size_t q_last) {
  std::size_t range_breaks = 0;
  for (std::size_t q = q_first; q < q_last; ++q) {
    const std::size_t e = e_first + q;
    const std::int32_t i0 = n0[e], i1 = n1[e], i2 = n2[e];
    const double x0 = x[i0], y0 = y[i0], z0 = z[i0];
    const double x1 = x[i1], y1 = y[i1], z1 = z[i1];
    const double x2 = x[i2], y2 = y[i2], z2 = z[i2];
    const double a0 = area0[e];
    double f0x = 0, f0y = 0, f0z = 0, f1x = 0, f1y = 0, f1z = 0, f2x = 0, f2y = 0, f2z = 0;
    const std::size_t ef0 = info.ef_first + q * K;
    for (std::size_t k = 0; k < K; ++k) {
      const std::size_t ef = ef0 + k;
      const double a = c0[ef], b = c1[ef], c = c2[ef];
      // b_k = F a0_k = sum_i c_ik x_i: the current image of the unit reference fibre.
      const double bx = a * x0 + b * x1 + c * x2;
      const double by = a * y0 + b * y1 + c * y2;
      const double bz = a * z0 + b * z1 + c * z2;
      const double lam = std::sqrt(bx * bx + by * by + bz * bz);
      const FibreFamily& f = fam[k];
      const double eps = lam - 1.0;
      double t = (eps > 0.0 ? f.stiffness_N_per_m : f.compression_stiffness_N_per_m) * eps;
      if (broken[ef] == kIntact && (eps > f.strain_at_break || t > f.strength_N_per_m)) {
        broken[ef] = kBrokenNow;
        ++range_breaks;
      }
      if (broken[ef] != kIntact) t = 0.0;
      stretch[ef] = lam;
      tension[ef] = t;
      // d lambda / d x_i = c_ik a_k, so f_int,i = A0 T c_ik b / lambda (a collapsed fibre,
      // lambda = 0, has no direction and carries nothing).
      const double sc = lam > 0.0 ? a0 * t / lam : 0.0;
      const double sbx = sc * bx, sby = sc * by, sbz = sc * bz;
      f0x += a * sbx, f0y += a * sby, f0z += a * sbz;
      f1x += b * sbx, f1y += b * sby, f1z += b * sbz;
      f2x += c * sbx, f2y += c * sby, f2z += c * sbz;
    }
    const std::size_t sl = 3 * e;
    sx[sl] = f0x, sy[sl] = f0y, sz[sl] = f0z;
    sx[sl + 1] = f1x, sy[sl + 1] = f1y, sz[sl + 1] = f1z;
    sx[sl + 2] = f2x, sy[sl + 2] = f2y, sz[sl + 2] = f2z;
    if constexpr (Pressure) {
      const double ux = x1 - x0, uy = y1 - y0, uz = z1 - z0;
      const double vx = x2 - x0, vy = y2 - y0, vz = z2 - z0;
      px[e] = p6 * (uy * vz - uz * vy);
      py[e] = p6 * (uz * vx - ux * vz);
      pz[e] = p6 * (ux * vy - uy * vx);
    }
  }
  if (range_breaks > 0) new_breaks += range_breaks;
  });
  return new_breaks.load();
}

/// Node pass of one sheet: f_int = sum of the node's slots; f += distributed loads.
template <bool Pressure>
void node_pass(SheetStore& s, SheetGather& g, const SheetInfo& info, const SheetVec3& gravity) {
  const std::size_t first = static_cast<std::size_t>(info.node_first);
  const std::size_t nn = static_cast<std::size_t>(info.node_count);
  // Dead load and weight per unit reference area; weight with the physical rho_s, not the
  // (possibly scaled) inertial mass.
  const double qx = info.loads.dead_load_Pa[0] + info.areal_mass_kg_per_m2 * gravity[0];
  const double qy = info.loads.dead_load_Pa[1] + info.areal_mass_kg_per_m2 * gravity[1];
  const double qz = info.loads.dead_load_Pa[2] + info.areal_mass_kg_per_m2 * gravity[2];
  const std::int32_t* __restrict nf = g.node_first.data();
  const std::int32_t* __restrict slot = g.node_slot.data();
  const double* __restrict sx = g.sx.data();
  const double* __restrict sy = g.sy.data();
  const double* __restrict sz = g.sz.data();
  const double* __restrict px = g.px.data();
  const double* __restrict py = g.py.data();
  const double* __restrict pz = g.pz.data();
  const double* __restrict area = s.area.data();
  double* __restrict fx = s.fx.data();
  double* __restrict fy = s.fy.data();
  double* __restrict fz = s.fz.data();
  double* __restrict gx = s.fint_x.data();
  double* __restrict gy = s.fint_y.data();
  double* __restrict gz = s.fint_z.data();
  sheet_parallel_ranges(g, nn, nn, [&](std::size_t q_first, std::size_t q_last) {
  for (std::size_t q = q_first; q < q_last; ++q) {
    const std::size_t i = first + q;
    double ix = 0, iy = 0, iz = 0, ex = 0, ey = 0, ez = 0;
    for (std::int32_t j = nf[i]; j < nf[i + 1]; ++j) {
      const std::int32_t sl = slot[j];
      ix += sx[sl], iy += sy[sl], iz += sz[sl];
      if constexpr (Pressure) ex += px[sl / 3], ey += py[sl / 3], ez += pz[sl / 3];
    }
    gx[i] = ix, gy[i] = iy, gz[i] = iz;
    fx[i] += qx * area[i] + ex;
    fy[i] += qy * area[i] + ey;
    fz[i] += qz * area[i] + ez;
  }
  });
}

/// Records the breaks of this evaluation in element, family order and books their energy.
void record_breaks(SheetStore& s, const SheetInfo& info, int sheet, const SheetForceStep& st) {
  const std::size_t K = static_cast<std::size_t>(info.family_count);
  const std::size_t n = static_cast<std::size_t>(info.element_count) * K;
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t ef = info.ef_first + q;
    if (s.broken[ef] != kBrokenNow) continue;
    s.broken[ef] = kBroken;
    const std::size_t e = info.element_first + q / K;
    const FibreFamily& f = s.families[info.family_first + q % K];
    SheetBreakEvent ev;
    ev.sheet = sheet;
    ev.element = static_cast<std::int32_t>(e);
    ev.family = static_cast<std::int32_t>(q % K);
    ev.step = st.step;
    ev.time_s = st.time_s;
    ev.stretch = s.stretch[ef];
    ev.tension_N_per_m = fibre_tension(f, ev.stretch);
    ev.energy_J = s.area0[e] * fibre_energy_density(f, ev.stretch);
    s.ledger.broken_J += ev.energy_J;
    s.breaks.push_back(ev);
  }
}

}  // namespace

std::size_t compute_sheet_forces(SheetStore& s, SheetGather& g, const SheetForceStep& st) {
  s.ledger.elastic_lag_J = 0.0;  // the elastic energy is now that of these positions
  std::size_t total = 0;
  for (std::size_t k = 0; k < s.sheets.size(); ++k) {
    const SheetInfo& info = s.sheets[k];
    const bool pressure = info.loads.follower_pressure_Pa != 0.0;
    const std::size_t nb = pressure ? element_pass<true>(s, g, info) : element_pass<false>(s, g, info);
    if (pressure)
      node_pass<true>(s, g, info, st.gravity_m_per_s2);
    else
      node_pass<false>(s, g, info, st.gravity_m_per_s2);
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
          const std::size_t ef = info.ef_first + q * K + k;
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
  const std::size_t ef = info.ef_first + (e - info.element_first) * info.family_count + k;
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
    const double t = s.tension[info.ef_first + (e - info.element_first) * info.family_count + k];
    const SheetVec3 a = reference_fibre_direction(s, e, k);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) n[3 * r + c] += t * a[r] * a[c];
  }
  return n;
}

}  // namespace voidspan::dem
