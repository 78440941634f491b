// One phase of the fused sphere stage (core/sphere_pipeline.cpp): the part of a step's
// work that one scatter block (store/pair_store.h) needs, with a serial set-up before
// the blocks and a serial fixed-order reduction after them. The pair kernel, the pair
// gather, the wall contacts and the sphere integration are phases; which ones a scene
// has is chosen once, at build time, like the stage list.
#pragma once

#include <cstddef>
#include <cstdint>

namespace voidspan::dem {

struct SimulationState;

struct BlockPhase {
  /// Before any block (serial): size the per-block scratch.
  void (*prepare)(SimulationState&) = nullptr;
  /// Block b. j_remote: the first sphere of the next thread's blocks (spheres from there
  /// on sit in another core's cache; only the pair kernel uses it, to prefetch them).
  void (*block)(SimulationState&, std::size_t b, std::uint32_t j_remote) = nullptr;
  /// After every block (serial): the per-block partial sums, added in block order.
  void (*finish)(SimulationState&) = nullptr;

  bool present() const { return block != nullptr; }
};

}  // namespace voidspan::dem
