// libFuzzer target of the triaxial reader (docs/robustness.md), with the driver's own
// protocol checks that `voidspan triaxial` runs before any DEM step (CalibInputError is
// exit 2 there, so an expected answer here). The test itself is not run: its cost grows
// with the sample the input asks for.
#include <cstddef>
#include <cstdint>

#include "calibration/errors.h"
#include "fuzz_config.h"
#include "triaxial_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voidspan::fuzz::read_config_bytes(data, size, [](const voidspan::cli::Json& doc, const std::string& source) {
    const voidspan::cli::TriaxialConfig cfg = voidspan::cli::read_triaxial_config(doc, source);
    try {
      voidspan::calib::validate_protocol(cfg.protocol);
    } catch (const voidspan::calib::CalibInputError&) {
      // refused with its field, as the command does
    }
  });
}
