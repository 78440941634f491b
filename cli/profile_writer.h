// Profile along the sheet -> CSV with the unit in each column name.
#pragma once

#include <string>

#include "analytical/design.h"

namespace voidspan::cli {

/// Columns: x_m, strain, tension_kN_per_m, horizontal_displacement_m, sag_m.
/// Edge points appear twice (cavity side, then anchorage side), as in the result.
std::string profile_csv(const analytical::Profile& p);

}  // namespace voidspan::cli
