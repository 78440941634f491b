#include "dem_fem/core/added_forces.h"

#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

void add_block(SimulationState& s, std::size_t b, std::uint32_t) {
  ParticleStore& p = s.p;
  for (const SphereForceInbox& in : s.inboxes) {
    if (b + 1 >= in.block_begin.size()) continue;  // not filled this step: nothing to add
    for (std::uint32_t k = in.block_begin[b]; k < in.block_begin[b + 1]; ++k) {
      const std::uint32_t i = in.sphere[k];
      p.fx[i] += in.fx[k];
      p.fy[i] += in.fy[k];
      p.fz[i] += in.fz[k];
      p.tx[i] += in.tx[k];
      p.ty[i] += in.ty[k];
      p.tz[i] += in.tz[k];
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
