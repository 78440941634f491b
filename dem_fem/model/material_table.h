// Per material-pair contact parameters, resolved once at build time so the kernels
// only index a small table (no string, no branch on a damping mode per contact).
#pragma once

#include <cstddef>
#include <vector>

#include "dem_fem/def/scene_def.h"

namespace voidspan::dem {

/// Dashpot coefficient c = m_eff * gamma + 2 zeta sqrt(m_eff k): covers LAMMPS's
/// mass-proportional rate (gamma) and the damping-ratio/restitution forms (zeta,
/// fem-dem §3.4) with one formula; unused terms are 0.
struct PairParams {
  double kn = 0.0, kt = 0.0, mu = 0.0;
  double inv_kt = 0.0;  // 1/k_t, 0 when k_t = 0 (slip resets the spring to 0)
  double gamma_n = 0.0, gamma_t = 0.0;  // [1/s]
  double zeta_n = 0.0, zeta_t = 0.0;    // [-]
};

struct MaterialTable {
  std::size_t count = 0;
  std::vector<PairParams> pairs;  // count * count
  bool any_viscous = false;
  bool any_zeta = false;  // a sqrt per contact is only paid when some pair uses zeta
  const PairParams& get(std::size_t a, std::size_t b) const { return pairs[a * count + b]; }
};

/// Mixing for unlike materials: series springs scaled so like pairs keep k
/// (k = 2 k_a k_b / (k_a + k_b)), friction min(mu_a, mu_b), damping arithmetic mean.
MaterialTable make_material_table(const std::vector<MaterialDef>& materials);

/// zeta from a restitution coefficient: zeta = -ln e / sqrt(pi^2 + ln^2 e) (fem-dem §3.4).
double zeta_from_restitution(double e);

}  // namespace voidspan::dem
