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
  const std::size_t nblocks = (n + kReduceBlock - 1) / kReduceBlock;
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
  const double* __restrict im = p.inv_mass.data();
  const std::int32_t* __restrict mat = p.material.data();
  const std::uint32_t* __restrict pj = ps.j.data();
  const std::uint32_t* __restrict ib = ps.i_begin.data();
  double* __restrict xix = ps.xix.data();
  double* __restrict xiy = ps.xiy.data();
  double* __restrict xiz = ps.xiz.data();
  double* __restrict fjx = ps.fjx.data();
  double* __restrict fjy = ps.fjy.data();
  double* __restrict fjz = ps.fjz.data();
  double* __restrict tjx = ps.tjx.data();
  double* __restrict tjy = ps.tjy.data();
  double* __restrict tjz = ps.tjz.data();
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
    const std::size_t i0 = static_cast<std::size_t>(b) * kReduceBlock;
    const std::size_t i1 = std::min(n, i0 + kReduceBlock);
    for (std::size_t i = i0; i < i1; ++i) {
      double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
      const double xi_ = x[i], yi_ = y[i], zi_ = z[i], ri = rad[i];
      for (std::uint32_t k = ib[i]; k < ib[i + 1]; ++k) {
        const std::uint32_t j = pj[k];
        const double dx = x[j] - xi_, dy = y[j] - yi_, dz = z[j] - zi_;
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double rs = ri + rad[j];
        if (r2 >= rs * rs) {
          if (st[k] != 0) {  // contact just opened: the spring is released
            st[k] = 0;
            xix[k] = xiy[k] = xiz[k] = 0.0;
          }
          continue;
        }
        const double r = std::sqrt(r2);
        const double inv_r = 1.0 / r;
        ContactKinematics kin;
        kin.nx = dx * inv_r;
        kin.ny = dy * inv_r;
        kin.nz = dz * inv_r;
        kin.delta = rs - r;
        // Lever arms to the contact point x_c = x_i + (R_i - delta/2) n (fem-dem §3.1).
        const double ai = ri - 0.5 * kin.delta, aj = rad[j] - 0.5 * kin.delta;
        const double sx = ai * wx[i] + aj * wx[j], sy = ai * wy[i] + aj * wy[j], sz = ai * wz[i] + aj * wz[j];
        // v_rel = v_j + w_j x (-a_j n) - v_i - w_i x (a_i n) = v_j - v_i - (a_i w_i + a_j w_j) x n
        kin.vx = vx[j] - vx[i] - (sy * kin.nz - sz * kin.ny);
        kin.vy = vy[j] - vy[i] - (sz * kin.nx - sx * kin.nz);
        kin.vz = vz[j] - vz[i] - (sx * kin.ny - sy * kin.nx);
        kin.m_eff = Viscous ? 1.0 / (im[i] + im[j]) : 0.0;
        const PairParams& pp = Single ? single : mt.get(static_cast<std::size_t>(mat[i]), static_cast<std::size_t>(mat[j]));
        const ContactForce f = cundall_strack<Viscous, Zeta, Ledger>(pp, kin, dt, xix[k], xiy[k], xiz[k], diss);
        st[k] = f.sliding ? 2 : 1;
        // Torques -a (n x F_t) on both sides (x_c - x_j = -a_j n, force -F on i).
        const double cx = kin.ny * f.ftz - kin.nz * f.fty;
        const double cy = kin.nz * f.ftx - kin.nx * f.ftz;
        const double cz = kin.nx * f.fty - kin.ny * f.ftx;
        fjx[k] = f.fx;
        fjy[k] = f.fy;
        fjz[k] = f.fz;
        tjx[k] = -aj * cx;
        tjy[k] = -aj * cy;
        tjz[k] = -aj * cz;
        Fx -= f.fx;
        Fy -= f.fy;
        Fz -= f.fz;
        Tx -= ai * cx;
        Ty -= ai * cy;
        Tz -= ai * cz;
      }
      fx[i] = Fx;
      fy[i] = Fy;
      fz[i] = Fz;
      tx[i] = Tx;
      ty[i] = Ty;
      tz[i] = Tz;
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
  const std::uint8_t* __restrict st = ps.state.data();
#pragma omp parallel for schedule(static) num_threads(s.threads) if (static_cast<std::size_t>(n) >= s.parallel_min)
  for (long il = 0; il < n; ++il) {
    const auto i = static_cast<std::size_t>(il);
    double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
    for (std::uint32_t q = jb[i]; q < jb[i + 1]; ++q) {
      const std::uint32_t k = jp[q];
      if (st[k] == 0) continue;
      Fx += ps.fjx[k];
      Fy += ps.fjy[k];
      Fz += ps.fjz[k];
      Tx += ps.tjx[k];
      Ty += ps.tjy[k];
      Tz += ps.tjz[k];
    }
    p.fx[i] += Fx;
    p.fy[i] += Fy;
    p.fz[i] += Fz;
    p.tx[i] += Tx;
    p.ty[i] += Ty;
    p.tz[i] += Tz;
  }
}

}  // namespace voidspan::dem
