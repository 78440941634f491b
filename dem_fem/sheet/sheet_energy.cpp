#include "dem_fem/sheet/sheet_energy.h"

#include <cmath>

#include "dem_fem/sheet/sheet_forces.h"

namespace voidspan::dem {

double sheet_kinetic_energy(const SheetStore& s, SheetGather& g) {
  const std::size_t n = s.node_count();
  for_each_sheet_block(g, n, [&](std::size_t b, std::size_t i0, std::size_t i1) {
    double k = 0.0;
    for (std::size_t i = i0; i < i1; ++i) k += s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
    g.block_sums[b * kSheetBlockTerms] = 0.5 * k;
  });
  return sum_sheet_blocks(g, sheet_block_count(n), 0);
}

SheetEnergy sheet_energy(const SheetStore& s, SheetGather& g) {
  SheetEnergy e;
  e.kinetic_J = sheet_kinetic_energy(s, g);
  e.elastic_J = sheet_elastic_energy(s, g) + s.ledger.elastic_lag_J;
  e.ledger = s.ledger;
  return e;
}

SheetResidual sheet_unbalanced_force(const SheetStore& s, SheetGather& g) {
  const std::size_t n = s.node_count();
  constexpr auto kFree = static_cast<std::uint8_t>(Motion::free);
  for_each_sheet_block(g, n, [&](std::size_t b, std::size_t i0, std::size_t i1) {
    double mx = 0.0, net = 0.0, internal = 0.0;
    for (std::size_t i = i0; i < i1; ++i) {
      const double F[3] = {s.fx[i] - s.fint_x[i], s.fy[i] - s.fint_y[i], s.fz[i] - s.fint_z[i]};
      const double I[3] = {s.fint_x[i], s.fint_y[i], s.fint_z[i]};
      const std::uint8_t m[3] = {s.motion_x[i], s.motion_y[i], s.motion_z[i]};
      for (int k = 0; k < 3; ++k) {
        if (m[k] != kFree) continue;
        mx = std::max(mx, std::fabs(F[k]));
        net += std::fabs(F[k]);
        internal += std::fabs(I[k]);
      }
    }
    double* out = &g.block_sums[b * kSheetBlockTerms];
    out[0] = mx, out[1] = net, out[2] = internal;
  });
  SheetResidual r;
  const std::size_t nb = sheet_block_count(n);
  for (std::size_t b = 0; b < nb; ++b) r.max_abs_N = std::max(r.max_abs_N, g.block_sums[b * kSheetBlockTerms]);
  const double internal = sum_sheet_blocks(g, nb, 2);
  r.ratio = internal > 0.0 ? sum_sheet_blocks(g, nb, 1) / internal : 0.0;
  return r;
}

}  // namespace voidspan::dem
