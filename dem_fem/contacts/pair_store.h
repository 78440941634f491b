// Sphere-sphere pair store: the Verlet half list (i < j, sorted by (i, j)) with the
// persistent tangential history of each pair and the per-pair j-side results that the
// gather stage sums in a fixed order (fem-dem §3.10: no atomics, bit-reproducible for
// any thread count). History survives rebuilds through a sorted merge (pair_merge.h).
#pragma once

#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct PairStore {
  std::vector<std::uint32_t> i, j;
  std::vector<double> xix, xiy, xiz;                 // tangential spring displacement
  std::vector<double> fjx, fjy, fjz, tjx, tjy, tjz;  // force / torque on j this step
  std::vector<std::uint8_t> state;                   // 0 apart, 1 touching, 2 sliding
  std::vector<std::uint32_t> i_begin;  // pairs of i: i_begin[i] .. i_begin[i+1]
  std::vector<std::uint32_t> j_begin;  // j-side: j_pairs[j_begin[p] .. j_begin[p+1]]
  std::vector<std::uint32_t> j_pairs;

  std::size_t size() const { return i.size(); }

  /// Resizes the per-pair arrays (not the CSR offsets).
  void resize(std::size_t n) {
    for (auto* a : {&i, &j, &j_pairs}) a->assign(n, 0u);
    for (auto* a : {&xix, &xiy, &xiz, &fjx, &fjy, &fjz, &tjx, &tjy, &tjz}) a->assign(n, 0.0);
    state.assign(n, 0);
  }
};

/// Wall-sphere candidates (distance < radius + skin at the last rebuild), sorted by
/// (particle, wall), with their own tangential history.
struct WallContactStore {
  std::vector<std::uint32_t> p, w;
  std::vector<double> xix, xiy, xiz;
  std::vector<double> fx, fy, fz, tx, ty, tz;  // on the particle this step
  std::vector<double> diss_friction, diss_viscous;  // this step, for the ledger
  std::vector<std::uint8_t> state;

  std::size_t size() const { return p.size(); }
  void resize(std::size_t n) {
    p.assign(n, 0u);
    w.assign(n, 0u);
    for (auto* a : {&xix, &xiy, &xiz, &fx, &fy, &fz, &tx, &ty, &tz, &diss_friction, &diss_viscous}) a->assign(n, 0.0);
    state.assign(n, 0);
  }
};

}  // namespace voidspan::dem
