// Sphere-sphere pair store: the Verlet half list (i < j, sorted by (i, j)) with the
// persistent tangential history of each pair and the per-pair j-side results that the
// gather stage sums in a fixed order (fem-dem §3.10: no atomics, bit-reproducible for
// any thread count). History survives rebuilds through a sorted merge (pair_merge.h).
#pragma once

#include <cstdint>
#include <vector>

namespace voidspan::dem {

/// Force a pair applies to its j sphere (i receives the opposite) at the last force
/// evaluation; outputs and the unbalanced-force ratio read it while the pair touches.
struct PairForce {
  double fx = 0, fy = 0, fz = 0;
};

/// What a cross-block pair adds to its j sphere this step (zero while apart); only
/// cross pairs have one, so the kernel's write traffic stays small.
struct JSide {
  double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
};

/// Spheres are grouped in fixed scatter blocks of kScatterBlock indices (independent of
/// the thread count). A pair whose i and j share a block adds its j-side result straight
/// into the j sphere (the block is owned by one thread); a cross-block pair leaves it in
/// its `cross_js` slot for the gather, which adds the cross pairs of each sphere in
/// ascending pair order. Every sphere thus sums the same terms in the same order for
/// any thread count.
inline constexpr std::size_t kScatterBlock = 512;
inline constexpr std::uint32_t kInBlock = 0xffffffffu;  // slot of a pair inside one block

struct PairStore {
  std::vector<std::uint32_t> i, j;
  std::vector<double> xix, xiy, xiz;  // tangential spring displacement
  std::vector<std::uint8_t> state;    // 0 apart, 1 touching, 2 sliding
  std::vector<PairForce> force;       // per pair, last evaluation
  std::vector<std::uint32_t> slot;    // per pair: index into cross_js, or kInBlock
  std::vector<std::uint32_t> i_begin;  // pairs of i: i_begin[i] .. i_begin[i+1]
  std::vector<std::uint32_t> j_begin;  // cross slots of sphere p as j: j_slots[j_begin[p] .. j_begin[p+1]]
  std::vector<std::uint32_t> j_slots;
  std::vector<JSide> cross_js;         // per cross pair, in pair order
  /// Per scatter block: the lowest i of the pairs whose j is in the block, and the
  /// highest j of the pairs whose i is in it (kInBlock / 0 without pairs). They tell a
  /// thread which of its blocks other threads' kernels reach and which of its blocks
  /// reach other threads (core/sphere_pipeline.cpp).
  std::vector<std::uint32_t> block_min_i, block_max_j;
  /// The pairs the kernel tests (neighbors/active_pairs.h): indices into the list,
  /// ascending; block b's are active[active_begin[b] .. active_begin[b+1]]. Not valid
  /// after the list changes until the neighbor stage rebuilds it.
  std::vector<std::uint32_t> active, active_begin;
  bool active_valid = false;

  std::size_t size() const { return i.size(); }
  /// The per-pair arrays that persist from step to step (what a checkpoint carries); the
  /// slots, CSR offsets, cross slots and the active sublist are derived from them.
  template <class F>
  void for_each_array(F&& f) {
    f(i);
    f(j);
    f(xix);
    f(xiy);
    f(xiz);
    f(state);
    f(force);  // the last evaluation's pair forces (outputs read them)
  }
  const PairForce& on_j(std::size_t k) const { return force[k]; }

  /// Resizes the per-pair arrays (not the CSR offsets and slots).
  void resize(std::size_t n) {
    for (auto* a : {&i, &j}) a->assign(n, 0u);
    for (auto* a : {&xix, &xiy, &xiz}) a->assign(n, 0.0);
    force.assign(n, PairForce{});
    state.assign(n, 0);
    active_valid = false;
  }
};

/// Wall-sphere candidates (distance < radius + skin at the last rebuild), sorted by
/// (particle, wall), with their own tangential history.
struct WallContactStore {
  std::vector<std::uint32_t> p, w;
  std::vector<double> xix, xiy, xiz;
  std::vector<double> fx, fy, fz, tx, ty, tz;  // on the particle this step
  std::vector<std::uint8_t> state;

  std::size_t size() const { return p.size(); }
  template <class F>
  void for_each_array(F&& f) {
    f(p);
    f(w);
    for (auto* a : {&xix, &xiy, &xiz, &fx, &fy, &fz, &tx, &ty, &tz}) f(*a);
    f(state);
  }
  void resize(std::size_t n) {
    p.assign(n, 0u);
    w.assign(n, 0u);
    for (auto* a : {&xix, &xiy, &xiz, &fx, &fy, &fz, &tx, &ty, &tz}) a->assign(n, 0.0);
    state.assign(n, 0);
  }
};

}  // namespace voidspan::dem
