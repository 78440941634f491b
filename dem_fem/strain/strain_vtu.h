// ParaView output of the strain field: the tetrahedra (VTK_TETRA) at the current
// positions, with the displacement since the reference as point data and the strain as
// cell data.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "dem_fem/strain/strain_field.h"

namespace voidspan::dem::strain {

/// Cell data: dV_over_V, eps_v, reference_volume_m3, quality, flags (TetFlag bits),
/// excluded, and `zone` / `dilated_zone` when given (one entry per tetrahedron).
void write_strain_vtu(const std::string& path, const DelaunayMesh& mesh, const StrainField& field,
                      std::span<const Vec3d> current_points, std::span<const std::uint8_t> zone = {},
                      std::span<const std::uint8_t> dilated = {});

}  // namespace voidspan::dem::strain
