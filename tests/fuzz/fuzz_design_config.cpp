// libFuzzer target of the design reader (docs/robustness.md). What the reader accepts
// is also designed and rendered as `voidspan design --json` would: every accepted
// config must design within a bounded time and memory (issue 15 finding 1), and the
// design must not reject what the reader let through (std::invalid_argument escapes).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "analytical/design.h"
#include "design_config.h"
#include "design_output.h"
#include "fuzz_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voidspan::fuzz::read_config_bytes(data, size, [](const voidspan::cli::Json& doc, const std::string& source) {
    namespace an = voidspan::analytical;
    const voidspan::cli::DesignConfig cfg = voidspan::cli::read_design_config(doc, source);
    std::vector<an::DesignResult> results;
    for (const an::DesignInput& in : cfg.runs) results.push_back(an::run_design(in));
    static_cast<void>(voidspan::cli::design_document_json(cfg, results).dump());
    static_cast<void>(voidspan::cli::design_summary_text(cfg, results));
  });
}
