#include "dem_fem/contacts/pair_forces.h"

#include <algorithm>
#include <cmath>

#include "dem_fem/contacts/cundall_strack.h"
#include "dem_fem/scene/simulation_state.h"

namespace voidspan::dem {

namespace {

template <bool Viscous, bool Zeta, bool Ledger, bool Single>
void pair_forces_stage(SimulationState& s) {
  ParticleStore& p = s.p;
  PairStore& ps = s.pairs;
  const std::size_t n = p.size();
  const std::size_t nblocks = (n + kScatterBlock - 1) / kScatterBlock;
  s.block_scratch.assign(2 * nblocks, 0.0);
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
  const std::uint32_t* __restrict ib = ps.i_begin.data();
  double* __restrict xix = ps.xix.data();
  double* __restrict xiy = ps.xiy.data();
  double* __restrict xiz = ps.xiz.data();
  const std::uint8_t* __restrict cross = ps.cross.data();
  const double* __restrict meff = ps.m_eff.data();
  JSide* __restrict js = ps.jside.data();
  std::uint8_t* __restrict st = ps.state.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  double* __restrict tx = p.tx.data();
  double* __restrict ty = p.ty.data();
  double* __restrict tz = p.tz.data();
  double* blk = s.block_scratch.data();
  const long nb = static_cast<long>(nblocks);

#pragma omp parallel for schedule(static) num_threads(s.threads) if (static_cast<std::size_t>(n) >= s.parallel_min)
  for (long b = 0; b < nb; ++b) {
    ContactDissipation diss;
    const std::size_t i0 = static_cast<std::size_t>(b) * kScatterBlock;
    const std::size_t i1 = std::min(n, i0 + kScatterBlock);
    std::fill(fx + i0, fx + i1, 0.0);
    std::fill(fy + i0, fy + i1, 0.0);
    std::fill(fz + i0, fz + i1, 0.0);
    std::fill(tx + i0, tx + i1, 0.0);
    std::fill(ty + i0, ty + i1, 0.0);
    std::fill(tz + i0, tz + i1, 0.0);
    // Pairs of the block in chunks: a branch-free overlap test lists the touching pairs
    // (no mispredicted branch per pair), then the law runs on those in pair order.
    constexpr std::uint32_t kChunk = 64;
    alignas(64) std::uint32_t touching[kChunk];
    alignas(64) double gx[kChunk], gy[kChunk], gz[kChunk], g2[kChunk];  // geometry of pass 1
    const std::uint32_t kb = ib[i0], ke = ib[i1];
    for (std::uint32_t k0 = kb; k0 < ke; k0 += kChunk) {
      const std::uint32_t k1 = std::min(ke, k0 + kChunk);
      std::uint32_t nt = 0;
      for (std::uint32_t k = k0; k < k1; ++k) {
        const std::uint32_t i = pi[k], j = pj[k];
        const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
        const double rs = rad[i] + rad[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        const bool t = r2 < rs * rs;
        touching[nt] = k;
        gx[nt] = dx;
        gy[nt] = dy;
        gz[nt] = dz;
        g2[nt] = r2;
        nt += t ? 1u : 0u;
        if (!t && st[k] != 0) {  // contact just opened: the spring is released
          st[k] = 0;
          xix[k] = xiy[k] = xiz[k] = 0.0;
          js[k] = JSide{};
        }
      }
      for (std::uint32_t q = 0; q < nt; ++q) {
        const std::uint32_t k = touching[q], i = pi[k], j = pj[k];
        const double dx = gx[q], dy = gy[q], dz = gz[q];
        const double r = std::sqrt(g2[q]);
        const double inv_r = 1.0 / r;
        ContactKinematics kin;
        kin.nx = dx * inv_r;
        kin.ny = dy * inv_r;
        kin.nz = dz * inv_r;
        kin.delta = rad[i] + rad[j] - r;
        // Lever arms to the contact point x_c = x_i + (R_i - delta/2) n (fem-dem §3.1).
        const double ai = rad[i] - 0.5 * kin.delta, aj = rad[j] - 0.5 * kin.delta;
        const double sx = ai * wx[i] + aj * wx[j], sy = ai * wy[i] + aj * wy[j], sz = ai * wz[i] + aj * wz[j];
        // v_rel = v_j + w_j x (-a_j n) - v_i - w_i x (a_i n) = v_j - v_i - (a_i w_i + a_j w_j) x n
        kin.vx = vx[j] - vx[i] - (sy * kin.nz - sz * kin.ny);
        kin.vy = vy[j] - vy[i] - (sz * kin.nx - sx * kin.nz);
        kin.vz = vz[j] - vz[i] - (sx * kin.ny - sy * kin.nx);
        kin.m_eff = Viscous ? meff[k] : 0.0;
        const PairParams& pp = Single ? single : mt.get(static_cast<std::size_t>(mat[i]), static_cast<std::size_t>(mat[j]));
        const ContactForce f = cundall_strack<Viscous, Zeta, Ledger>(pp, kin, dt, xix[k], xiy[k], xiz[k], diss);
        st[k] = f.sliding ? 2 : 1;
        // Torques -a (n x F_t) on both sides (x_c - x_j = -a_j n, force -F on i).
        const double cx = kin.ny * f.ftz - kin.nz * f.fty;
        const double cy = kin.nz * f.ftx - kin.nx * f.ftz;
        const double cz = kin.nx * f.fty - kin.ny * f.ftx;
        // Sphere i receives, in this order: the in-block j-side terms of pairs (i' < i, i)
        // (all earlier in the sorted list), then its own pairs; cross-block terms are added
        // by the gather. The same order for any thread count.
        JSide& o = js[k];
        o.fx = f.fx;
        o.fy = f.fy;
        o.fz = f.fz;
        o.tx = -aj * cx;
        o.ty = -aj * cy;
        o.tz = -aj * cz;
        fx[i] -= f.fx;
        fy[i] -= f.fy;
        fz[i] -= f.fz;
        tx[i] -= ai * cx;
        ty[i] -= ai * cy;
        tz[i] -= ai * cz;
        if (!cross[k]) {  // j in this block: owned by this thread
          fx[j] += o.fx;
          fy[j] += o.fy;
          fz[j] += o.fz;
          tx[j] += o.tx;
          ty[j] += o.ty;
          tz[j] += o.tz;
        }
      }
    }
    if constexpr (Ledger) {
      blk[2 * b] = diss.friction;
      blk[2 * b + 1] = diss.viscous;
    }
  }
  if constexpr (Ledger) {
    for (std::size_t b = 0; b < nblocks; ++b) {
      s.energy.friction += blk[2 * b];
      s.energy.viscous += blk[2 * b + 1];
    }
  }
}

template <bool Viscous, bool Zeta, bool Ledger>
StageFn pick_single(bool single) {
  return single ? &pair_forces_stage<Viscous, Zeta, Ledger, true> : &pair_forces_stage<Viscous, Zeta, Ledger, false>;
}

template <bool Ledger>
StageFn pick_damping(const MaterialTable& m) {
  const bool single = m.count == 1;
  if (!m.any_viscous) return pick_single<false, false, Ledger>(single);
  return m.any_zeta ? pick_single<true, true, Ledger>(single) : pick_single<true, false, Ledger>(single);
}

}  // namespace

StageFn select_pair_forces_stage(const MaterialTable& m, bool ledger) {
  return ledger ? pick_damping<true>(m) : pick_damping<false>(m);
}

void pair_gather_stage(SimulationState& s) {
  ParticleStore& p = s.p;
  const PairStore& ps = s.pairs;
  const long n = static_cast<long>(p.size());
  const std::uint32_t* __restrict jb = ps.j_begin.data();
  const std::uint32_t* __restrict jp = ps.j_pairs.data();
  const JSide* __restrict js = ps.jside.data();
  bool bad = false;
  // The finite check of the step is fused here: every sphere's force passes through.
#pragma omp parallel for schedule(static) num_threads(s.threads) reduction(|| : bad) if (static_cast<std::size_t>(n) >= s.parallel_min_light)
  for (long il = 0; il < n; ++il) {
    const auto i = static_cast<std::size_t>(il);
    double Fx = p.fx[i], Fy = p.fy[i], Fz = p.fz[i], Tx = p.tx[i], Ty = p.ty[i], Tz = p.tz[i];
    for (std::uint32_t q = jb[i]; q < jb[i + 1]; ++q) {
      const JSide& o = js[jp[q]];
      Fx += o.fx;
      Fy += o.fy;
      Fz += o.fz;
      Tx += o.tx;
      Ty += o.ty;
      Tz += o.tz;
    }
    p.fx[i] = Fx;
    p.fy[i] = Fy;
    p.fz[i] = Fz;
    p.tx[i] = Tx;
    p.ty[i] = Ty;
    p.tz[i] = Tz;
    bad = bad || !std::isfinite(Fx + Fy + Fz + Tx + Ty + Tz);
  }
  s.nonfinite = s.nonfinite || bad;
}

}  // namespace voidspan::dem
