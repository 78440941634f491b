// What the pair and wall kernels share about their packed chunks: per-contact law
// parameters (filled only when the scene has several materials: one array per
// parameter, so the vectorised law reads them like its other inputs), and the law on
// one slot of a chunk.
#pragma once

#include <cstddef>

#include "dem_fem/model/cundall_strack.h"
#include "dem_fem/model/material_table.h"

namespace voidspan::dem {

template <std::size_t N>
struct PackedParams {
  double kn[N], kt[N], mu[N], inv_kt[N], gn[N], gt[N], zn[N], zt[N];

  void put(std::size_t q, const PairParams& p) {
    kn[q] = p.kn;
    kt[q] = p.kt;
    mu[q] = p.mu;
    inv_kt[q] = p.inv_kt;
    gn[q] = p.gamma_n;
    gt[q] = p.gamma_t;
    zn[q] = p.zeta_n;
    zt[q] = p.zeta_t;
  }
  PairParams get(std::size_t q) const { return PairParams{kn[q], kt[q], mu[q], inv_kt[q], gn[q], gt[q], zn[q], zt[q]}; }
};

/// The law on slot q of a packed chunk (pair and wall kernels; the chunk has `params`,
/// the springs `xix/xiy/xiz` and `slide`): the parameters (set in `pp`) from the chunk
/// when the scene has several materials, the spring updated in place, the contact's
/// next state in `slide` (2 sliding, 1 sticking).
template <bool Viscous, bool Zeta, bool Ledger, bool Single, class Chunk>
inline ContactForce law_on_slot(Chunk& c, std::size_t q, const PairParams& single, const ContactKinematics& kin,
                                double dt, PairParams& pp, ContactDissipation& diss) {
  pp = single;
  if constexpr (!Single) pp = c.params.get(q);
  double xix = c.xix[q], xiy = c.xiy[q], xiz = c.xiz[q];
  const ContactForce f = cundall_strack<Viscous, Zeta, Ledger>(pp, kin, dt, xix, xiy, xiz, diss);
  c.xix[q] = xix;
  c.xiy[q] = xiy;
  c.xiz[q] = xiz;
  c.slide[q] = f.sliding ? 2.0 : 1.0;
  return f;
}

}  // namespace voidspan::dem
