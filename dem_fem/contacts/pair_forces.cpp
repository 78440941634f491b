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
    for (std::size_t i = i0; i < i1; ++i) {
      double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
      const double xi_ = x[i], yi_ = y[i], zi_ = z[i], ri = rad[i];
      // Two passes per chunk of partners: a branch-free overlap test that lists the
      // touching pairs, then the law on those only (no mispredicted branch per pair).
      constexpr std::uint32_t kChunk = 32;
      std::uint32_t touching[kChunk];
      for (std::uint32_t k0 = ib[i]; k0 < ib[i + 1]; k0 += kChunk) {
        const std::uint32_t k1 = std::min(ib[i + 1], k0 + kChunk);
        std::uint32_t nt = 0;
        for (std::uint32_t k = k0; k < k1; ++k) {
          const std::uint32_t j = pj[k];
          const double dx = x[j] - xi_, dy = y[j] - yi_, dz = z[j] - zi_;
          const double rs = ri + rad[j];
          const bool t = dx * dx + dy * dy + dz * dz < rs * rs;
          touching[nt] = k;
          nt += t ? 1u : 0u;
          if (!t && st[k] != 0) {  // contact just opened: the spring is released
            st[k] = 0;
            xix[k] = xiy[k] = xiz[k] = 0.0;
            js[k] = JSide{};
          }
        }
        // Pack the touching pairs' inputs into lanes, apply the law in a vectorisable
        // loop (same IEEE operations as scalar code, so the same bits), then unpack in
        // pair order (the i-side sums keep their order).
        alignas(64) double dxl[kChunk], dyl[kChunk], dzl[kChunk], rjl[kChunk], dvx[kChunk], dvy[kChunk], dvz[kChunk];
        alignas(64) double wjx[kChunk], wjy[kChunk], wjz[kChunk], hx[kChunk], hy[kChunk], hz[kChunk], mel[kChunk];
        alignas(64) double ofx[kChunk], ofy[kChunk], ofz[kChunk], ocx[kChunk], ocy[kChunk], ocz[kChunk];
        alignas(64) double oai[kChunk], oaj[kChunk];
        alignas(64) double osl[kChunk];
        const PairParams* ppl[kChunk];
        for (std::uint32_t q = 0; q < nt; ++q) {
          const std::uint32_t k = touching[q], j = pj[k];
          dxl[q] = x[j] - xi_;
          dyl[q] = y[j] - yi_;
          dzl[q] = z[j] - zi_;
          rjl[q] = rad[j];
          dvx[q] = vx[j] - vx[i];
          dvy[q] = vy[j] - vy[i];
          dvz[q] = vz[j] - vz[i];
          wjx[q] = wx[j];
          wjy[q] = wy[j];
          wjz[q] = wz[j];
          hx[q] = xix[k];
          hy[q] = xiy[k];
          hz[q] = xiz[k];
          mel[q] = Viscous ? meff[k] : 0.0;
          if constexpr (!Single) ppl[q] = &mt.get(static_cast<std::size_t>(mat[i]), static_cast<std::size_t>(mat[j]));
        }
        const double wix = wx[i], wiy = wy[i], wiz = wz[i];
        double fric = 0.0, visc = 0.0;
#pragma omp simd reduction(+ : fric, visc)
        for (std::uint32_t q = 0; q < nt; ++q) {
          const double r = std::sqrt(dxl[q] * dxl[q] + dyl[q] * dyl[q] + dzl[q] * dzl[q]);
          const double inv_r = 1.0 / r;
          ContactKinematics kin;
          kin.nx = dxl[q] * inv_r;
          kin.ny = dyl[q] * inv_r;
          kin.nz = dzl[q] * inv_r;
          kin.delta = ri + rjl[q] - r;
          // Lever arms to the contact point x_c = x_i + (R_i - delta/2) n (fem-dem §3.1).
          const double ai = ri - 0.5 * kin.delta, aj = rjl[q] - 0.5 * kin.delta;
          const double sx = ai * wix + aj * wjx[q], sy = ai * wiy + aj * wjy[q], sz = ai * wiz + aj * wjz[q];
          // v_rel = v_j + w_j x (-a_j n) - v_i - w_i x (a_i n) = v_j - v_i - (a_i w_i + a_j w_j) x n
          kin.vx = dvx[q] - (sy * kin.nz - sz * kin.ny);
          kin.vy = dvy[q] - (sz * kin.nx - sx * kin.nz);
          kin.vz = dvz[q] - (sx * kin.ny - sy * kin.nx);
          kin.m_eff = mel[q];
          const PairParams& pp = Single ? single : *ppl[q];
          ContactDissipation d;
          const ContactForce f = cundall_strack<Viscous, Zeta, Ledger>(pp, kin, dt, hx[q], hy[q], hz[q], d);
          fric += d.friction;
          visc += d.viscous;
          osl[q] = f.sliding ? 2.0 : 1.0;
          // Torques -a (n x F_t) on both sides (x_c - x_j = -a_j n, force -F on i).
          ocx[q] = kin.ny * f.ftz - kin.nz * f.fty;
          ocy[q] = kin.nz * f.ftx - kin.nx * f.ftz;
          ocz[q] = kin.nx * f.fty - kin.ny * f.ftx;
          ofx[q] = f.fx;
          ofy[q] = f.fy;
          ofz[q] = f.fz;
          oai[q] = ai;
          oaj[q] = aj;
        }
        diss.friction += fric;
        diss.viscous += visc;
        for (std::uint32_t q = 0; q < nt; ++q) {
          const std::uint32_t k = touching[q];
          xix[k] = hx[q];
          xiy[k] = hy[q];
          xiz[k] = hz[q];
          st[k] = osl[q] > 1.5 ? 2 : 1;
          JSide& o = js[k];
          o.fx = ofx[q];
          o.fy = ofy[q];
          o.fz = ofz[q];
          o.tx = -oaj[q] * ocx[q];
          o.ty = -oaj[q] * ocy[q];
          o.tz = -oaj[q] * ocz[q];
          if (!cross[k]) {  // j in this block: owned by this thread, add in pair order
            const std::uint32_t j = pj[k];
            fx[j] += o.fx;
            fy[j] += o.fy;
            fz[j] += o.fz;
            tx[j] += o.tx;
            ty[j] += o.ty;
            tz[j] += o.tz;
          }
          Fx -= ofx[q];
          Fy -= ofy[q];
          Fz -= ofz[q];
          Tx -= oai[q] * ocx[q];
          Ty -= oai[q] * ocy[q];
          Tz -= oai[q] * ocz[q];
        }
      }
      fx[i] += Fx;  // in-block j-side sum so far (all from i' < i) + own i-side sum
      fy[i] += Fy;
      fz[i] += Fz;
      tx[i] += Tx;
      ty[i] += Ty;
      tz[i] += Tz;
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
#pragma omp parallel for schedule(static) num_threads(s.threads) reduction(|| : bad) if (static_cast<std::size_t>(n) >= s.parallel_min)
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
