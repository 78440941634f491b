// The points to tessellate: one per rigid body (cluster centroid, free sphere centre),
// keyed by id so that two frames of a run can be matched although the engine re-sorts
// its stores and may remove bodies between them.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "dem_fem/scene/simulation.h"
#include "dem_fem/strain/strain_field.h"

namespace voidspan::dem::strain {

struct BodyCentres {
  struct Key {
    bool cluster = false;  ///< cluster id or free sphere id (their id ranges may overlap)
    std::int64_t id = -1;
    friend auto operator<=>(const Key&, const Key&) = default;
  };
  std::vector<Key> key;              ///< sorted
  std::vector<Vec3d> position;       ///< [m]
  std::vector<std::int32_t> material;  ///< a cluster's: its first member's
  std::size_t size() const { return key.size(); }
};

/// Every body of `sim`, or those of one material (index into SceneDef::materials).
BodyCentres body_centres(const Simulation& sim, std::optional<std::int32_t> material = std::nullopt);

/// The bodies whose centre lies in `region` (e.g. the fill, at the reference state).
BodyCentres inside(const BodyCentres& bodies, const Region& region);

/// The bodies present in both frames, in `reference`'s order.
struct MatchedCentres {
  std::vector<Vec3d> reference, current;
  std::size_t only_in_reference = 0;  ///< removed since (e.g. the subsoil over the cavity)
  std::size_t only_in_current = 0;
};
MatchedCentres match(const BodyCentres& reference, const BodyCentres& current);

}  // namespace voidspan::dem::strain
