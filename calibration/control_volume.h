// The porosity of an axis-aligned control volume with each body's exact union volume
// inside it (dem_fem/diagnostics/box_cut_volume.h): the triaxial's inner volume
// (docs/triaxial.md) and the compare fill's (docs/compare.md "The fill's porosity").
#pragma once

#include <cstdint>

#include "dem_fem/diagnostics/box_cut_volume.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::calib {

/// Solid volume inside `box` [m^3] of the bodies of `material` (index into the scene's
/// materials; < 0: every body), at grain density `density_kg_per_m3`: a cluster wholly
/// inside counts mass/density (the engine's exact union), one cut by the box its
/// union's part inside it, a free sphere its part inside it.
double solid_volume_in_box(const dem::Simulation& sim, double density_kg_per_m3, const dem::AxisBox& box,
                           std::int32_t material = -1);

/// 1 - solid_volume_in_box / the box's volume (the box must not be empty).
double box_porosity(const dem::Simulation& sim, double density_kg_per_m3, const dem::AxisBox& box,
                    std::int32_t material = -1);

}  // namespace voidspan::calib
