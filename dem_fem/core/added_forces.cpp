#include "dem_fem/core/added_forces.h"

#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

void add_block(SimulationState& s, std::size_t b, std::uint32_t) {
  ParticleStore& p = s.p;
  for (const SphereForceInbox& in : s.inboxes) {
    if (b + 1 >= in.block_begin.size()) continue;  // not filled this step: nothing to add
    for (std::uint32_t k = in.block_begin[b]; k < in.block_begin[b + 1]; ++k) {
      put_wrench<true>(p, in.sphere[k], in, k);
    }
  }
}

}  // namespace

BlockPhase added_forces_phase() { return BlockPhase{nullptr, &add_block, nullptr}; }

std::size_t register_force_inbox(SimulationState& s, const std::string& producer) {
  s.inboxes.push_back(SphereForceInbox{});
  s.inboxes.back().producer = producer;
  return s.inboxes.size() - 1;
}

}  // namespace voidspan::dem
