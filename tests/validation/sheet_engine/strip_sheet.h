// The fem-dem §4.2 strip (tests/validation/sheet/strip_case.h) as a scene's sheet JSON:
// 40 x 1 elements, both ends held, under a follower pressure.
#pragma once

#include "validation/sheet/strip_case.h"
#include "validation/sheet_engine/sheet_engine_helpers.h"

namespace voidspan::test {

inline Json strip_sheet() {
  using namespace dem::test;
  return {{"name", "strip"},
          {"mesh", {{"kind", "rectangle"}, {"size_m", {kStripSpan, kStripSpan / 40}}, {"counts", {40, 1}}}},
          {"fibres", Json::array({{{"count", 1}, {"stiffness_N_per_m", kStripStiffness}}})},
          {"areal_mass_kg_per_m2", kStripArealMass},
          {"loads", {{"follower_pressure_Pa", -kStripPressure}}},
          {"supports", Json::array({{{"nodes", "all"}, {"dofs", {"y"}}},
                                    {{"nodes", "edge"}, {"edge", "xmin"}},
                                    {{"nodes", "edge"}, {"edge", "xmax"}}})}};
}

}  // namespace voidspan::test
