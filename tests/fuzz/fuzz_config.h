// The pattern of every config reader's libFuzzer target (docs/robustness.md): the
// fuzzer's bytes are a config file, parsed and read as `voidspan` would. Whatever the
// bytes, that must end without a crash, a hang, a huge allocation or undefined
// behaviour (the fuzz build has ASan and UBSan). InputError, which the program turns
// into exit 2, is the expected answer to bad bytes; any other exception escapes, and
// libFuzzer reports it with the input.
//
// A new reader joins with a file fuzz_<kind>_config.cpp:
//   extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
//     return voidspan::fuzz::read_config_bytes(data, size, [](const voidspan::cli::Json& doc,
//                                                            const std::string& source) {
//       voidspan::cli::read_<kind>_config(doc, source);
//     });
//   }
// and one voidspan_fuzz_target() line in tests/fuzz/CMakeLists.txt naming its seeds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "config_reader.h"

namespace voidspan::fuzz {

/// A source path in data/examples, so that the relative paths of the seeds (particle
/// files, checkpoints) resolve as they do for the examples themselves.
inline const std::string kSource = std::string(VOIDSPAN_SOURCE_DIR) + "/data/examples/fuzz_input.json";

template <class Read>
int read_config_bytes(const std::uint8_t* data, std::size_t size, Read&& read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const cli::Json doc = cli::parse_json_text(text, kSource);
    read(doc, kSource);
  } catch (const cli::InputError&) {
    // bad input, reported as such: the expected outcome for most inputs
  }
  return 0;
}

}  // namespace voidspan::fuzz
