#include "compare_run.h"

#include <stdexcept>

namespace voidspan::cli {

CompareRun run_compare_stages(dem::Simulation&, const dem::SceneDef&, const std::string&, std::int32_t,
                              dem::Observer&) {
  throw std::runtime_error("staged runs need the engine's stages (branch stages), not merged yet");
}

}  // namespace voidspan::cli
