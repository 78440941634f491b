#include "dem_fem/walls/wall_forces.h"

#include <algorithm>
#include <cmath>

#include "dem_fem/model/cundall_strack.h"
#include "dem_fem/model/law_variant.h"
#include "dem_fem/model/packed_params.h"
#include "dem_fem/model/simd_clones.h"
#include "dem_fem/contacts/spring_lag.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

/// Layout of one scatter block's row in SimulationState::wall_block_sums: per wall the
/// force on it and its contact count, then the block's ledger terms and finite flag.
struct WallRow {
  std::size_t walls;
  std::size_t size() const { return 4 * walls + kScalars; }
  static constexpr std::size_t kScalars = 4;
  std::size_t force(std::size_t w) const { return 4 * w; }
  std::size_t count(std::size_t w) const { return 4 * w + 3; }
  std::size_t friction() const { return 4 * walls; }
  std::size_t viscous() const { return 4 * walls + 1; }
  std::size_t centring() const { return 4 * walls + 2; }
  std::size_t work() const { return 4 * walls + 3; }
};

/// Candidates are tested kChunk at a time; the touching ones go through the law together
/// (as the pair kernel: the law vectorises over packed arrays, the indexed loads and
/// stores stay in scalar loops around it, and no branch is taken per contact).
constexpr std::size_t kChunk = 64;

/// Packed inputs and outputs of the touching wall contacts of one chunk.
struct alignas(64) WallChunk {
  std::uint32_t k[kChunk];                            // candidate index
  double nx[kChunk], ny[kChunk], nz[kChunk], delta[kChunk];
  double vx[kChunk], vy[kChunk], vz[kChunk], wx[kChunk], wy[kChunk], wz[kChunk];
  double ri[kChunk], im[kChunk], Vx[kChunk], Vy[kChunk], Vz[kChunk];
  double xix[kChunk], xiy[kChunk], xiz[kChunk];       // spring: stored in, updated out
  PackedParams<kChunk> params;                        // several materials only
  // Results: force and torque on the sphere, slip flag, ledger terms.
  double fx[kChunk], fy[kChunk], fz[kChunk], tx[kChunk], ty[kChunk], tz[kChunk], slide[kChunk];
  double heat[kChunk], visc[kChunk], cent[kChunk];
  double onset[kChunk];  // 1 if apart at the last step (ledger)
};

/// The law on nt packed wall contacts, one vector lane per contact: kinematics at the
/// contact point, Cundall-Strack, torque.
template <bool Viscous, bool Zeta, bool Ledger, bool Single>
VOIDSPAN_SIMD_CLONES void wall_law_chunk(WallChunk& c, std::size_t nt, const PairParams single, double dt) {
  for (std::size_t q = 0; q < nt; ++q) {
    ContactKinematics kin;
    kin.nx = c.nx[q];
    kin.ny = c.ny[q];
    kin.nz = c.nz[q];
    kin.delta = c.delta[q];
    const double a = c.ri[q] - 0.5 * kin.delta;
    // v_rel = v_p + w_p x (-a n) - V_wall
    kin.vx = c.vx[q] - c.Vx[q] - a * (c.wy[q] * kin.nz - c.wz[q] * kin.ny);
    kin.vy = c.vy[q] - c.Vy[q] - a * (c.wz[q] * kin.nx - c.wx[q] * kin.nz);
    kin.vz = c.vz[q] - c.Vz[q] - a * (c.wx[q] * kin.ny - c.wy[q] * kin.nx);
    kin.m_eff = 1.0 / c.im[q];
    PairParams pp;
    ContactDissipation diss;
    const ContactForce f = law_on_slot<Viscous, Zeta, Ledger, Single>(c, q, single, kin, dt, pp, diss);
    c.fx[q] = f.fx;
    c.fy[q] = f.fy;
    c.fz[q] = f.fz;
    c.tx[q] = -a * (kin.ny * f.ftz - kin.nz * f.fty);
    c.ty[q] = -a * (kin.nz * f.ftx - kin.nx * f.ftz);
    c.tz[q] = -a * (kin.nx * f.fty - kin.ny * f.ftx);
    if constexpr (Ledger) {
      c.heat[q] = diss.friction;
      c.visc[q] = diss.viscous;
      // The normal spring's share of the centring (cundall_strack.h).
      const double un = c.vx[q] * kin.nx + c.vy[q] * kin.ny + c.vz[q] * kin.nz;
      const double vn_rel = un - (c.Vx[q] * kin.nx + c.Vy[q] * kin.ny + c.Vz[q] * kin.nz);
      const double previous = c.onset[q] != 0.0 ? 0.0 : spring_wall_previous(kin.delta, un, vn_rel, dt);
      c.cent[q] = diss.centring + spring_centring_term(pp.kn, dt, previous, kin.delta, un);
    }
  }
}

/// The wall contacts [k0, k1) of one scatter block: forces and torques added to the
/// spheres in contact order, the per-wall and ledger sums into `row` in contact order.
template <bool Viscous, bool Zeta, bool Ledger, bool Single>
void block_wall_contacts(SimulationState& s, std::size_t k0, std::size_t k1, const WallRow& L, double* row) {
  ParticleStore& p = s.p;
  WallContactStore& wc = s.wall_contacts;
  const WallStore& ws = s.walls;
  const MaterialTable& mt = s.materials;
  const PairParams single = mt.pairs.empty() ? PairParams{} : mt.pairs[0];
  const double dt = s.dt;
  const bool record = s.record_contact_forces;
  std::fill(row, row + L.size(), 0.0);
  WallChunk c;
  double heat[kChunk];  // friction heat per candidate, summed in contact order
  double lag[kChunk];   // normal-spring lag of the contacts just opened, same order
  for (std::size_t c0 = k0; c0 < k1; c0 += kChunk) {
    const std::size_t c1 = std::min(k1, c0 + kChunk);
    // 1. Overlap test, branch-free: the touching candidates and those just opened are
    //    listed by writing every slot and advancing the counts by the tests' 0/1.
    std::size_t nt = 0, no = 0;
    std::uint32_t opened[kChunk];
    for (std::size_t k = c0; k < c1; ++k) {
      const std::uint32_t i = wc.p[k], w = wc.w[k];
      const double delta = ws.overlap(w, p.x[i], p.y[i], p.z[i], p.radius[i]);
      const std::size_t touch = delta > 0.0 ? 1u : 0u;
      c.k[nt] = static_cast<std::uint32_t>(k);
      c.delta[nt] = delta;
      nt += touch;
      opened[no] = static_cast<std::uint32_t>(k);
      no += (wc.state[k] != 0 ? 1u : 0u) & (touch ^ 1u);
      if constexpr (Ledger) heat[k - c0] = lag[k - c0] = 0.0;
    }
    // Contacts just opened: the tangential spring is released, its energy leaves the
    // elastic term and is booked as friction heat. With dashpots F_n = k_n delta - c_n v_n
    // is not small at separation, so neither is the capped spring (without this the
    // ledger misses an O(1) amount per contact, whatever dt).
    for (std::size_t o = 0; o < no; ++o) {
      const std::uint32_t k = opened[o];
      if constexpr (Ledger) {
        const std::uint32_t i = wc.p[k], w = wc.w[k];
        const PairParams& pp =
            Single ? single : mt.get(static_cast<std::size_t>(ws.material[w]), static_cast<std::size_t>(p.material[i]));
        heat[k - c0] = 0.5 * pp.kt * (wc.xix[k] * wc.xix[k] + wc.xiy[k] * wc.xiy[k] + wc.xiz[k] * wc.xiz[k]);
        lag[k - c0] = wall_spring_lag(s, k, pp.kn);
      }
      wc.state[k] = 0;
      wc.xix[k] = wc.xiy[k] = wc.xiz[k] = 0.0;
    }
    // 2. Gather the touching contacts' state into the chunk.
    for (std::size_t t = 0; t < nt; ++t) {
      const std::uint32_t k = c.k[t], i = wc.p[k], w = wc.w[k];
      const auto& nv = ws.normal[w];
      const auto& V = ws.velocity[w];
      c.nx[t] = nv[0];
      c.ny[t] = nv[1];
      c.nz[t] = nv[2];
      c.vx[t] = p.vx[i];
      c.vy[t] = p.vy[i];
      c.vz[t] = p.vz[i];
      c.wx[t] = p.wx[i];
      c.wy[t] = p.wy[i];
      c.wz[t] = p.wz[i];
      c.Vx[t] = V[0];
      c.Vy[t] = V[1];
      c.Vz[t] = V[2];
      c.ri[t] = p.radius[i];
      c.im[t] = p.inv_mass[i];
      c.xix[t] = wc.xix[k];
      c.xiy[t] = wc.xiy[k];
      c.xiz[t] = wc.xiz[k];
      if constexpr (Ledger) c.onset[t] = wc.state[k] == 0 ? 1.0 : 0.0;
      if constexpr (!Single)
        c.params.put(t, mt.get(static_cast<std::size_t>(ws.material[w]), static_cast<std::size_t>(p.material[i])));
    }
    // 3. The law, vectorised over the chunk.
    wall_law_chunk<Viscous, Zeta, Ledger, Single>(c, nt, single, dt);
    // 4. Scatter in contact order.
    for (std::size_t q = 0; q < nt; ++q) {
      const std::size_t k = c.k[q];
      const std::uint32_t i = wc.p[k], w = wc.w[k];
      wc.xix[k] = c.xix[q];
      wc.xiy[k] = c.xiy[q];
      wc.xiz[k] = c.xiz[q];
      wc.state[k] = static_cast<std::uint8_t>(c.slide[q]);
      // The record is read only by outputs, checkpoints and the unbalanced-force ratio.
      if (record) put_wrench<false>(wc, k, c, q);
      put_wrench<true>(p, i, c, q);
      double* F = row + L.force(w);
      F[0] -= c.fx[q];
      F[1] -= c.fy[q];
      F[2] -= c.fz[q];
      row[L.count(w)] += 1.0;
      if constexpr (Ledger) {
        const auto& V = ws.velocity[w];
        row[L.work()] += (c.fx[q] * V[0] + c.fy[q] * V[1] + c.fz[q] * V[2]) * dt;
        heat[k - c0] = c.heat[q];
        row[L.viscous()] += c.visc[q];
        row[L.centring()] += c.cent[q];
      }
    }
    if constexpr (Ledger)
      for (std::size_t k = c0; k < c1; ++k) {
        row[L.friction()] += heat[k - c0];
        row[L.centring()] += lag[k - c0];
      }
  }
}

/// Block b's wall contacts. Each block takes the contacts of its own spheres (the
/// candidates are sorted by sphere), adds them to those spheres in contact order and
/// sums its per-wall forces and ledger terms in a row of its own; the rows are added in
/// block order afterwards. So no sphere's or contact's data moves to another core and
/// no sum depends on the thread count.
template <bool Viscous, bool Zeta, bool Ledger, bool Single>
void wall_block(SimulationState& s, std::size_t b, std::uint32_t) {
  const std::vector<std::uint32_t>& cp = s.wall_contacts.p;
  const auto begin = static_cast<std::uint32_t>(b * kScatterBlock);
  const auto end = static_cast<std::uint32_t>(std::min(s.p.size(), (b + 1) * kScatterBlock));
  const auto k0 = static_cast<std::size_t>(std::lower_bound(cp.begin(), cp.end(), begin) - cp.begin());
  const auto k1 = static_cast<std::size_t>(std::lower_bound(cp.begin() + static_cast<long>(k0), cp.end(), end) - cp.begin());
  const WallRow L{s.walls.size()};
  block_wall_contacts<Viscous, Zeta, Ledger, Single>(s, k0, k1, L, s.wall_block_sums.data() + b * L.size());
}

void wall_prepare(SimulationState& s) {
  s.wall_block_sums.resize((s.p.size() + kScatterBlock - 1) / kScatterBlock * WallRow{s.walls.size()}.size());
}

template <bool Ledger>
void wall_finish(SimulationState& s) {
  WallStore& ws = s.walls;
  const WallRow L{ws.size()};
  const std::size_t nblocks = s.wall_block_sums.size() / L.size();
  const double* rows = s.wall_block_sums.data();
  for (std::size_t w = 0; w < ws.size(); ++w) {
    ws.force[w] = {0.0, 0.0, 0.0};
    ws.contact_count[w] = 0;
  }
  for (std::size_t b = 0; b < nblocks; ++b) {
    const double* row = rows + b * L.size();
    for (std::size_t w = 0; w < ws.size(); ++w) {
      for (int a = 0; a < 3; ++a) ws.force[w][static_cast<std::size_t>(a)] += row[L.force(w) + static_cast<std::size_t>(a)];
      ws.contact_count[w] += static_cast<std::int64_t>(row[L.count(w)]);
    }
    if constexpr (Ledger) {
      s.energy.walls += row[L.work()];
      s.energy.friction += row[L.friction()];
      s.energy.viscous += row[L.viscous()];
      s.energy.centring += row[L.centring()];
    }
  }
}

}  // namespace

BlockPhase select_wall_phase(const MaterialTable& m, bool ledger) {
  return pick_law_variant(m, ledger, []<bool Viscous, bool Zeta, bool Ledger, bool Single>() {
    return BlockPhase{&wall_prepare, &wall_block<Viscous, Zeta, Ledger, Single>, &wall_finish<Ledger>};
  });
}

void walls_move_stage(SimulationState& s) {
  WallStore& ws = s.walls;
  bool any_servo = false;
  for (std::size_t w = 0; w < ws.size(); ++w) any_servo = any_servo || ws.mode[w] == WallStore::kStress;
  if (any_servo) servo_walls(s);
  for (std::size_t w = 0; w < ws.size(); ++w)
    for (int a = 0; a < 3; ++a) ws.point[w][a] += ws.velocity[w][a] * s.dt;
}

void servo_walls(SimulationState& s) {
  WallStore& ws = s.walls;
  // The summed k_n of each wall's touching contacts: the stiffness the wall moves against.
  thread_local std::vector<double> k_sum;
  k_sum.assign(ws.size(), 0.0);
  const WallContactStore& wc = s.wall_contacts;
  for (std::size_t k = 0; k < wc.size(); ++k)
    if (wc.state[k] != 0 && ws.mode[wc.w[k]] == WallStore::kStress)
      k_sum[wc.w[k]] += s.materials.get(static_cast<std::size_t>(ws.material[wc.w[k]]),
                                        static_cast<std::size_t>(s.p.material[wc.p[k]])).kn;
  for (std::size_t w = 0; w < ws.size(); ++w) {
    const auto& n = ws.normal[w];
    const auto& F = ws.force[w];
    const double A = ws.current_area(w);
    ws.stress[w] = A > 0.0 ? -(F[0] * n[0] + F[1] * n[1] + F[2] * n[2]) / A : 0.0;
    if (ws.mode[w] != WallStore::kStress) continue;
    // The one finite check of the wall force, where the servo reads it.
    if (!std::isfinite(ws.stress[w])) {
      s.nonfinite = true;
      continue;
    }
    // Move along n (into the sample) by the share `gain` of the force error over the
    // contacts' stiffness; with no contact, close in at the speed cap.
    const double cap = ws.max_speed[w];
    double speed = cap;
    if (k_sum[w] > 0.0) speed = ws.gain[w] * (ws.target_stress[w] - ws.stress[w]) * A / (k_sum[w] * s.dt);
    speed = std::clamp(speed, -cap, cap);
    const std::array<double, 3> v{speed * n[0], speed * n[1], speed * n[2]};
    // The wall phase booked this step's wall work with the old velocity; the wall moves
    // with the new one (as a constant-velocity wall does with its only one).
    if (s.ledger)
      s.energy.walls -= (F[0] * (v[0] - ws.velocity[w][0]) + F[1] * (v[1] - ws.velocity[w][1]) +
                         F[2] * (v[2] - ws.velocity[w][2])) * s.dt;
    ws.velocity[w] = v;
  }
}

}  // namespace voidspan::dem
