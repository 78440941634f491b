// libFuzzer target of the scene reader (docs/robustness.md). The reader only: building
// the scene runs the DEM generators, whose cost grows with the particle count the
// input asks for (the malformed-config test covers `check` and `simulate`, which do).
#include <cstddef>
#include <cstdint>

#include "fuzz_config.h"
#include "scene_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voidspan::fuzz::read_config_bytes(data, size, [](const voidspan::cli::Json& doc, const std::string& source) {
    static_cast<void>(voidspan::cli::read_scene_config(doc, source));
  });
}
