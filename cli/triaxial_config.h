// The "triaxial" config (docs/triaxial.md §Config): a strict JSON reader producing the
// driver's protocol, the contact micro-parameters, the seed and the analysis options.
#pragma once

#include <cstdint>
#include <string>

#include "calibration/triaxial_dem.h"
#include "commands.h"
#include "config_reader.h"

namespace voidspan::cli {

struct TriaxialConfig {
  calib::TriaxialProtocol protocol;
  calib::MicroParameters micro;
  calib::TriaxialAnalysisOptions analysis;
  std::uint64_t seed = 1;
  /// Shear a sample consolidated earlier (its consolidated.ckpt) instead of preparing one.
  std::string from_checkpoint;
  /// The config's directory: a packing path resolves against it.
  std::string base_dir;
  Json resolved;
};

/// Reads the protocol objects (sample, preparation, consolidation, shear, damping,
/// time_step, threads) of `top`; shared with the calibration config.
void read_triaxial_protocol(ObjectReader& top, TriaxialConfig& cfg);
/// The "material" object: k_n, k_t, mu (the micro-parameters) and the density.
void read_triaxial_material(ObjectReader r, TriaxialConfig& cfg);
/// kind (must be `kind`: InputError otherwise), voidspan_version, title.
void read_config_head(const Json& doc, ObjectReader& top, const std::string& kind, const std::string& source);
/// Whole "kind": "triaxial" document; throws InputError listing every error.
TriaxialConfig read_triaxial_config(const Json& doc, const std::string& source);
Json resolve_triaxial_config_json(const Json& doc, const std::string& source);

/// The JSON pointer of a driver field ("preparation.target_porosity" ->
/// "/preparation/target_porosity", "sigma3_Pa" -> "/consolidation/sigma3_Pa").
std::string triaxial_field_pointer(const std::string& field);

void add_triaxial_command(CLI::App& app, Action& action);

}  // namespace voidspan::cli
