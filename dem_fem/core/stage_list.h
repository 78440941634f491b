// The fixed list of stages of one step (architecture.md: "one step is a fixed list of
// small stages, each a free function over the stores"), assembled once by
// build_simulation from what the scene contains, each timed by name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem_fem/def/values.h"

namespace voidspan::dem {

struct SimulationState;
struct Stage;
using StageFn = void (*)(SimulationState&);
/// The timing rows of a stage made of parts (the fused sphere stage lists its phases);
/// a stage without one is a single row.
using StageRowsFn = void (*)(const SimulationState&, const Stage&, std::vector<StageTiming>&);

struct Stage {
  std::string name;
  StageFn fn = nullptr;
  double seconds = 0.0;
  std::int64_t calls = 0;
  StageRowsFn rows = nullptr;
};

struct StageList {
  std::vector<Stage> stages;
  void add(std::string name, StageFn fn, StageRowsFn rows = nullptr) {
    stages.push_back(Stage{std::move(name), fn, 0.0, 0, rows});
  }
};

}  // namespace voidspan::dem
