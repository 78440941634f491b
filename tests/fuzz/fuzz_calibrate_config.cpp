// libFuzzer target of the calibration reader (docs/robustness.md), with the triaxial
// protocol checks that `voidspan calibrate` runs before any DEM step (as
// fuzz_triaxial_config). The calibration itself is not run.
#include <cstddef>
#include <cstdint>

#include "calibrate_config.h"
#include "calibration/errors.h"
#include "fuzz_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voidspan::fuzz::read_config_bytes(data, size, [](const voidspan::cli::Json& doc, const std::string& source) {
    const voidspan::cli::CalibrateConfig cfg = voidspan::cli::read_calibrate_config(doc, source);
    try {
      voidspan::calib::validate_protocol(cfg.triaxial.protocol);
    } catch (const voidspan::calib::CalibInputError&) {
      // refused with its field, as the command does
    }
  });
}
