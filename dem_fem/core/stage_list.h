// The fixed list of stages of one step (architecture.md: "one step is a fixed list of
// small stages, each a free function over the stores"), assembled once by
// build_simulation from what the scene contains, each timed by name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace voidspan::dem {

struct SimulationState;
using StageFn = void (*)(SimulationState&);

struct Stage {
  std::string name;
  StageFn fn = nullptr;
  double seconds = 0.0;
  std::int64_t calls = 0;
};

struct StageList {
  std::vector<Stage> stages;
  void add(std::string name, StageFn fn) { stages.push_back(Stage{std::move(name), fn, 0.0, 0}); }
};

}  // namespace voidspan::dem
