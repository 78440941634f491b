// The state of a staged run (scene key "stages", scene/run_stages.h) that the stage
// checkpoints carry: which stage runs next and the particle reference positions of the
// last stage with reference_positions (sphere-keyed, permuted with the spheres).
#pragma once

#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct StageStore {
  std::int64_t next_stage = 0;        // index of the stage to run next
  std::uint8_t has_reference = 0;     // 1 once a stage set the reference positions
  std::vector<double> x_ref, y_ref, z_ref;  // per sphere [m], when has_reference
  /// Stored energy (kinetic + elastic) carried away by particles removed by a stage
  /// action, cumulative [J] (EnergyLedger::removed_energy).
  double removed_energy = 0.0;
};

}  // namespace voidspan::dem
