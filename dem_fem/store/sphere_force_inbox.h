// Forces and torques on spheres computed by a stage that runs before the fused sphere
// stage (the sheet contacts, and any later producer that finds its contacts from its
// own side). The producer fills one inbox per step, entries sorted by sphere index and
// `block_begin` set; the `added_forces` phase of the fused stage adds each block's
// entries to its spheres, inbox by inbox in registration order: a fixed order, so the
// sums do not depend on the thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace voidspan::dem {

struct SphereForceInbox {
  std::string producer;               // for messages and timing tables
  std::vector<std::uint32_t> sphere;  // ascending sphere index (several entries per sphere allowed)
  std::vector<double> fx, fy, fz, tx, ty, tz;
  /// Per scatter block b (store/pair_store.h, kScatterBlock), its entries are
  /// block_begin[b] .. block_begin[b + 1].
  std::vector<std::uint32_t> block_begin;

  std::size_t size() const { return sphere.size(); }
  void clear() {
    for (auto* a : {&fx, &fy, &fz, &tx, &ty, &tz}) a->clear();
    sphere.clear();
  }
  void push(std::uint32_t i, double Fx, double Fy, double Fz, double Tx, double Ty, double Tz) {
    sphere.push_back(i);
    fx.push_back(Fx);
    fy.push_back(Fy);
    fz.push_back(Fz);
    tx.push_back(Tx);
    ty.push_back(Ty);
    tz.push_back(Tz);
  }
  /// Sets block_begin from the sorted sphere indices, for `nblocks` scatter blocks of
  /// `block` spheres.
  void index_blocks(std::size_t nblocks, std::size_t block) {
    block_begin.assign(nblocks + 1, 0);
    std::size_t k = 0;
    for (std::size_t b = 0; b < nblocks; ++b) {
      block_begin[b] = static_cast<std::uint32_t>(k);
      while (k < sphere.size() && sphere[k] < (b + 1) * block) ++k;
    }
    block_begin[nblocks] = static_cast<std::uint32_t>(k);
  }
};

}  // namespace voidspan::dem
