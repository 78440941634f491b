// A prepared embankment reused (numerical.prepared_from, docs/compare.md "A prepared
// embankment"): what the checkpoint's particles and mesh were built from must be this
// config's too. The run that wrote DIR/simulation/stage_equilibrium.checkpoint left its
// resolved config (DIR/resolved_config.json) and its derived scene (DIR/scene.json)
// beside it; each field that fixes the box, the fill, the subsoil lattice, the sheet
// mesh or the preparation is compared with this config's, and a difference is an input
// error at that field saying both values. The cavity, the sheet's stiffness and
// interface, the micro-parameters, the anchorage and the collapse may change.
#pragma once

#include <string>
#include <vector>

#include "config_reader.h"

namespace voidspan::cli {

struct CompareConfig;

/// The fields (JSON pointers into a resolved compare config) a prepared embankment
/// fixes, for a config with a uniform subsoil lattice; a per-segment lattice also
/// fixes /geometry/cavity.
const std::vector<std::string>& prepared_embankment_fields();

/// Adds to `errors` every field of `cfg.resolved` that differs from the prepared run's,
/// and a derived scene whose particle sources, walls or sheet mesh differ from that
/// run's scene.json (at /numerical/prepared_from). Nothing when cfg has no prepared_from.
void check_prepared_embankment(const CompareConfig& cfg, ConfigErrors& errors);

}  // namespace voidspan::cli
