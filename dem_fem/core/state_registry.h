// What a store registers at build time so that the generic machinery handles it without
// knowing its type (docs/dem-engine.md, "How to add a body type"): its section of the
// checkpoint, and, for a store that refers to spheres by index, its remap when the
// spheres are reordered (spatial sort) or removed (leave policy "remove").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace voidspan::dem {

struct SimulationState;
class Archive;

/// A named part of the checkpoint payload: describe() reads or writes it (Archive knows
/// which). Sections are written in registration order and read by name.
struct StateSection {
  std::string name;
  void (*describe)(Archive&, SimulationState&) = nullptr;
};

/// order[k] = old index of new sphere k (shorter than before after a removal); inv[old]
/// = new index, or kDroppedSphere.
inline constexpr std::uint32_t kDroppedSphere = 0xffffffffu;
struct SphereKeyedStore {
  std::string name;
  void (*remap)(SimulationState&, const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& inv) = nullptr;
};

}  // namespace voidspan::dem
