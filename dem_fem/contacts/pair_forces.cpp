#include "dem_fem/contacts/pair_forces.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dem_fem/model/cundall_strack.h"
#include "dem_fem/model/law_variant.h"
#include "dem_fem/model/packed_params.h"
#include "dem_fem/model/simd_clones.h"
#include "dem_fem/contacts/spring_lag.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

/// Pairs are tested kChunk at a time; the touching ones go through the law together.
constexpr std::uint32_t kChunk = 64;

/// Packed inputs and outputs of the touching pairs of one chunk. The law runs over these
/// contiguous arrays, so it vectorises; the indexed loads and stores stay in two scalar
/// loops around it (gather, scatter).
struct alignas(64) Chunk {
  std::uint32_t k[kChunk], i[kChunk], j[kChunk];     // pair index, its spheres
  double dx[kChunk], dy[kChunk], dz[kChunk], r2[kChunk];  // x_j - x_i, |x_j - x_i|^2
  double ri[kChunk], rj[kChunk];
  double dvx[kChunk], dvy[kChunk], dvz[kChunk];      // v_j - v_i
  double wix[kChunk], wiy[kChunk], wiz[kChunk], wjx[kChunk], wjy[kChunk], wjz[kChunk];
  double imi[kChunk], imj[kChunk];                   // inverse masses
  double xix[kChunk], xiy[kChunk], xiz[kChunk];      // spring: stored in, updated out
  PackedParams<kChunk> params;  // several materials only
  // Results: force on j (i gets the opposite), torques on i (subtracted) and j (added).
  double fx[kChunk], fy[kChunk], fz[kChunk];
  double tix[kChunk], tiy[kChunk], tiz[kChunk], tjx[kChunk], tjy[kChunk], tjz[kChunk];
  double slide[kChunk];                              // state: 2 sliding, 1 sticking
  double onset[kChunk];                              // 1 if apart at the last step (ledger)
  double heat[kChunk], visc[kChunk], cent[kChunk];   // ledger terms of this step
};

/// The contact law on nt packed contacts: geometry, kinematics at the contact point,
/// Cundall-Strack, torques. No indexed access, no branch: one vector lane per contact.
template <bool Viscous, bool Zeta, bool Ledger, bool Single>
VOIDSPAN_SIMD_CLONES void law_chunk(Chunk& c, std::uint32_t nt, const PairParams single, double dt) {
  for (std::uint32_t q = 0; q < nt; ++q) {
    const double r = std::sqrt(c.r2[q]);
    const double inv_r = 1.0 / r;
    ContactKinematics kin;
    kin.nx = c.dx[q] * inv_r;
    kin.ny = c.dy[q] * inv_r;
    kin.nz = c.dz[q] * inv_r;
    kin.delta = c.ri[q] + c.rj[q] - r;
    // Lever arms to the contact point x_c = x_i + (R_i - delta/2) n (fem-dem §3.1).
    const double ai = c.ri[q] - 0.5 * kin.delta, aj = c.rj[q] - 0.5 * kin.delta;
    const double sx = ai * c.wix[q] + aj * c.wjx[q], sy = ai * c.wiy[q] + aj * c.wjy[q],
                 sz = ai * c.wiz[q] + aj * c.wjz[q];
    // v_rel = v_j + w_j x (-a_j n) - v_i - w_i x (a_i n) = v_j - v_i - (a_i w_i + a_j w_j) x n
    kin.vx = c.dvx[q] - (sy * kin.nz - sz * kin.ny);
    kin.vy = c.dvy[q] - (sz * kin.nx - sx * kin.nz);
    kin.vz = c.dvz[q] - (sx * kin.ny - sy * kin.nx);
    kin.m_eff = Viscous ? 1.0 / (c.imi[q] + c.imj[q]) : 0.0;  // m_i m_j / (m_i + m_j)
    PairParams pp;
    ContactDissipation diss;
    const ContactForce f = law_on_slot<Viscous, Zeta, Ledger, Single>(c, q, single, kin, dt, pp, diss);
    // Torques -a (n x F_t) on both sides (x_c - x_j = -a_j n, force -F on i).
    const double cx = kin.ny * f.ftz - kin.nz * f.fty;
    const double cy = kin.nz * f.ftx - kin.nx * f.ftz;
    const double cz = kin.nx * f.fty - kin.ny * f.ftx;
    c.fx[q] = f.fx;
    c.fy[q] = f.fy;
    c.fz[q] = f.fz;
    c.tix[q] = ai * cx;
    c.tiy[q] = ai * cy;
    c.tiz[q] = ai * cz;
    c.tjx[q] = -aj * cx;
    c.tjy[q] = -aj * cy;
    c.tjz[q] = -aj * cz;
    if constexpr (Ledger) {
      c.heat[q] = diss.friction;
      c.visc[q] = diss.viscous;
      // The normal spring's share of the centring (cundall_strack.h), with the centre
      // velocities u = v_j - v_i.
      const double un = c.dvx[q] * kin.nx + c.dvy[q] * kin.ny + c.dvz[q] * kin.nz;
      const double u2 = c.dvx[q] * c.dvx[q] + c.dvy[q] * c.dvy[q] + c.dvz[q] * c.dvz[q];
      const double previous = c.onset[q] != 0.0 ? 0.0 : spring_pair_previous(c.ri[q] + c.rj[q], r, un, u2, dt);
      c.cent[q] = diss.centring + spring_centring_term(pp.kn, dt, previous, kin.delta, un);
    }
  }
}

template <bool Viscous, bool Zeta, bool Ledger, bool Single>
void pair_block(SimulationState& s, std::size_t b, std::uint32_t j_remote) {
  ParticleStore& p = s.p;
  PairStore& ps = s.pairs;
  const std::size_t n = p.size();
  const double dt = s.dt;
  const MaterialTable& mt = s.materials;
  const PairParams single = mt.pairs.empty() ? PairParams{} : mt.pairs[0];
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  const double* __restrict wx = p.wx.data();
  const double* __restrict wy = p.wy.data();
  const double* __restrict wz = p.wz.data();
  const double* __restrict rad = p.radius.data();
  const std::int32_t* __restrict mat = p.material.data();
  const std::uint32_t* __restrict pi = ps.i.data();
  const std::uint32_t* __restrict pj = ps.j.data();
  const std::uint32_t* __restrict act = ps.active.data();
  const std::uint32_t* __restrict slot = ps.slot.data();
  double* __restrict xix = ps.xix.data();
  double* __restrict xiy = ps.xiy.data();
  double* __restrict xiz = ps.xiz.data();
  const double* __restrict im = p.inv_mass.data();
  PairForce* __restrict pf = ps.force.data();
  const bool record = s.record_contact_forces;
  JSide* __restrict cjs = ps.cross_js.data();
  std::uint8_t* __restrict st = ps.state.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  double* __restrict tx = p.tx.data();
  double* __restrict ty = p.ty.data();
  double* __restrict tz = p.tz.data();
  double* blk = s.block_scratch.data();

  // Spheres from j_remote on belong to the next thread: their lines sit in the other
  // core's cache (a 2-core VM here moves a line between cores in ~220 ns).
  const bool has_remote = j_remote < n;
  Chunk c;
  // Ledger sums, each in pair order: of the touching pairs, and of the pairs that
  // opened (kept apart, so no sum depends on where the chunks start: the active list
  // changes the chunks, not the pairs that touch or open).
  double heat = 0.0, visc = 0.0, cent = 0.0, heat_opened = 0.0, cent_opened = 0.0;
  // The block's pairs that can touch (neighbors/active_pairs.h), in list order.
  const std::uint32_t mb = ps.active_begin[b], me = ps.active_begin[b + 1];
  for (std::uint32_t m0 = mb; m0 < me; m0 += kChunk) {
    const std::uint32_t m1 = std::min(me, m0 + kChunk);
    if (has_remote) {
      // Prefetch the next chunk's remote j spheres: an indexed load the hardware
      // cannot predict, and a cross-core miss the out-of-order window cannot hide.
      const std::uint32_t m2 = std::min(me, m1 + kChunk);
      for (std::uint32_t m = m1; m < m2; ++m) {
        const std::uint32_t j = pj[act[m]];
        if (j < j_remote) continue;
        for (const double* a : {x, y, z, rad, vx, vy, vz, wx, wy, wz, im}) __builtin_prefetch(a + j, 0, 3);
      }
    }
    // 1. Overlap test, branch-free: touching pairs and just-opened pairs are listed by
    //    writing every pair's slot and advancing the count by the test's 0/1 (a branch
    //    per pair would be mispredicted about half the time in a dense bed).
    std::uint32_t nt = 0, no = 0;
    std::uint32_t opened[kChunk];
    for (std::uint32_t m = m0; m < m1; ++m) {
      const std::uint32_t k = act[m], i = pi[k], j = pj[k];
      const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
      const double rs = rad[i] + rad[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const std::uint32_t t = r2 < rs * rs ? 1u : 0u;
      c.k[nt] = k;
      c.i[nt] = i;
      c.j[nt] = j;
      c.dx[nt] = dx;
      c.dy[nt] = dy;
      c.dz[nt] = dz;
      c.r2[nt] = r2;
      c.ri[nt] = rad[i];
      c.rj[nt] = rad[j];
      nt += t;
      opened[no] = k;
      no += (st[k] != 0 ? 1u : 0u) & (t ^ 1u);
    }
    for (std::uint32_t q = 0; q < no; ++q) {  // contact just opened: the spring is released
      const std::uint32_t k = opened[q];
      if constexpr (Ledger) {
        const std::uint32_t i = pi[k], j = pj[k];
        const PairParams& pp = Single ? single : mt.get(static_cast<std::size_t>(mat[i]), static_cast<std::size_t>(mat[j]));
        // Released tangential spring: friction heat (energy.h); the normal spring's lag.
        heat_opened += 0.5 * pp.kt * (xix[k] * xix[k] + xiy[k] * xiy[k] + xiz[k] * xiz[k]);
        cent_opened += pair_spring_lag(s, k, pp.kn);
      }
      st[k] = 0;
      xix[k] = xiy[k] = xiz[k] = 0.0;
      pf[k] = PairForce{};
      if (slot[k] != kInBlock) cjs[slot[k]] = JSide{};
    }
    // 2. Gather the touching pairs' state into the chunk.
    for (std::uint32_t q = 0; q < nt; ++q) {
      const std::uint32_t k = c.k[q], i = c.i[q], j = c.j[q];
      c.dvx[q] = vx[j] - vx[i];
      c.dvy[q] = vy[j] - vy[i];
      c.dvz[q] = vz[j] - vz[i];
      c.wix[q] = wx[i];
      c.wiy[q] = wy[i];
      c.wiz[q] = wz[i];
      c.wjx[q] = wx[j];
      c.wjy[q] = wy[j];
      c.wjz[q] = wz[j];
      if constexpr (Viscous) {
        c.imi[q] = im[i];
        c.imj[q] = im[j];
      }
      c.xix[q] = xix[k];
      c.xiy[q] = xiy[k];
      c.xiz[q] = xiz[k];
      if constexpr (Ledger) c.onset[q] = st[k] == 0 ? 1.0 : 0.0;
      if constexpr (!Single)
        c.params.put(q, mt.get(static_cast<std::size_t>(mat[i]), static_cast<std::size_t>(mat[j])));
    }
    // 3. The law, vectorised over the chunk.
    law_chunk<Viscous, Zeta, Ledger, Single>(c, nt, single, dt);
    // 4. Scatter in pair order. Sphere i receives, in this order: the in-block j-side
    //    terms of pairs (i' < i, i) (all earlier in the sorted list), then its own
    //    pairs; cross-block terms are added by the gather. The same order for any
    //    thread count.
    for (std::uint32_t q = 0; q < nt; ++q) {
      const std::uint32_t k = c.k[q], i = c.i[q], j = c.j[q];
      xix[k] = c.xix[q];
      xiy[k] = c.xiy[q];
      xiz[k] = c.xiz[q];
      st[k] = static_cast<std::uint8_t>(c.slide[q]);
      if (record) pf[k] = PairForce{c.fx[q], c.fy[q], c.fz[q]};
      fx[i] -= c.fx[q];
      fy[i] -= c.fy[q];
      fz[i] -= c.fz[q];
      tx[i] -= c.tix[q];
      ty[i] -= c.tiy[q];
      tz[i] -= c.tiz[q];
      const std::uint32_t sl = slot[k];
      if (sl == kInBlock) {  // j in this block: owned by this thread
        fx[j] += c.fx[q];
        fy[j] += c.fy[q];
        fz[j] += c.fz[q];
        tx[j] += c.tjx[q];
        ty[j] += c.tjy[q];
        tz[j] += c.tjz[q];
      } else {
        cjs[sl] = JSide{c.fx[q], c.fy[q], c.fz[q], c.tjx[q], c.tjy[q], c.tjz[q]};
      }
      if constexpr (Ledger) {
        heat += c.heat[q];
        visc += c.visc[q];
        cent += c.cent[q];
      }
    }
  }
  if constexpr (Ledger) {
    blk[3 * b] = heat + heat_opened;
    blk[3 * b + 1] = visc;
    blk[3 * b + 2] = cent + cent_opened;
  }
}

void pair_prepare(SimulationState& s) { s.block_scratch.assign(3 * ((s.p.size() + kScatterBlock - 1) / kScatterBlock), 0.0); }

/// The ledger's friction, dashpot and centring terms of the blocks, in block order.
void pair_finish_ledger(SimulationState& s) {
  const double* blk = s.block_scratch.data();
  for (std::size_t b = 0; 3 * b < s.block_scratch.size(); ++b) {
    s.energy.friction += blk[3 * b];
    s.energy.viscous += blk[3 * b + 1];
    s.energy.centring += blk[3 * b + 2];
  }
}

}  // namespace

BlockPhase select_pair_phase(const MaterialTable& m, bool ledger) {
  return pick_law_variant(m, ledger, []<bool Viscous, bool Zeta, bool Ledger, bool Single>() {
    return BlockPhase{&pair_prepare, &pair_block<Viscous, Zeta, Ledger, Single>, Ledger ? &pair_finish_ledger : nullptr};
  });
}

namespace {

/// Block b's spheres: their cross slots in ascending pair order, after the in-block
/// terms; the finite check of the step is fused here (every sphere's force passes).
void gather_block(SimulationState& s, std::size_t b, std::uint32_t) {
  ParticleStore& p = s.p;
  const PairStore& ps = s.pairs;
  const std::uint32_t* __restrict jb = ps.j_begin.data();
  const std::uint32_t* __restrict jsl = ps.j_slots.data();
  const JSide* __restrict cjs = ps.cross_js.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  double* __restrict tx = p.tx.data();
  double* __restrict ty = p.ty.data();
  double* __restrict tz = p.tz.data();
  const std::size_t first = b * kScatterBlock, last = std::min(p.size(), first + kScatterBlock);
  // The slots are indexed loads, and on 2 threads some were just written by the other
  // core: fetch those of a sphere kAhead spheres on while this one is summed.
  constexpr std::size_t kAhead = 16;
  for (std::size_t i = first; i < last; ++i) {
    if (i + kAhead < last)
      for (std::uint32_t q = jb[i + kAhead]; q < jb[i + kAhead + 1]; ++q) __builtin_prefetch(&cjs[jsl[q]], 0, 3);
    double Fx = fx[i], Fy = fy[i], Fz = fz[i], Tx = tx[i], Ty = ty[i], Tz = tz[i];
    for (std::uint32_t q = jb[i]; q < jb[i + 1]; ++q) {
      const JSide& o = cjs[jsl[q]];
      Fx += o.fx;
      Fy += o.fy;
      Fz += o.fz;
      Tx += o.tx;
      Ty += o.ty;
      Tz += o.tz;
    }
    fx[i] = Fx;
    fy[i] = Fy;
    fz[i] = Fz;
    tx[i] = Tx;
    ty[i] = Ty;
    tz[i] = Tz;
  }
}

}  // namespace

BlockPhase pair_gather_phase() { return BlockPhase{nullptr, &gather_block, nullptr}; }

}  // namespace voidspan::dem
