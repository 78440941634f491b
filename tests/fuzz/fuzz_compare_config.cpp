// libFuzzer target of the compare reader (docs/robustness.md): the compare config, the
// design and scene documents it derives, and the scene reader on the derived scene (what
// `voidspan compare` checks before it builds anything). Building and running the scene
// is left out: its cost grows with the particle count the input asks for.
#include <cstddef>
#include <cstdint>

#include "compare_config.h"
#include "fuzz_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voidspan::fuzz::read_config_bytes(data, size, [](const voidspan::cli::Json& doc, const std::string& source) {
    static_cast<void>(voidspan::cli::read_compare_config(doc, source));
  });
}
