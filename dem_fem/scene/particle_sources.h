// Particle sources of a scene (SceneDef::sources): file, seeded random cloud, lattice,
// explicit list. Every failure is a SceneError naming the source ("/sources/<k>/...").
#pragma once

#include <vector>

#include "dem_fem/model/cluster_shape.h"
#include "dem_fem/def/body_spec.h"

namespace voidspan::dem {

/// Bodies of all sources in scene order. `shapes[k]` is the resolved cluster shape of
/// source k (unused for sphere sources); shapes of clusters read member by member
/// (cluster_id_column) are appended and named by BodySpec::shape. Random clouds avoid
/// every body placed before.
std::vector<BodySpec> generate_bodies(const SceneDef& def, std::vector<ResolvedShape>& shapes);

}  // namespace voidspan::dem
