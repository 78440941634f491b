#include "dem_fem/model/material_table.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace voidspan::dem {

double zeta_from_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

namespace {

PairParams own_params(const MaterialDef& m) {
  PairParams p;
  p.kn = m.normal_stiffness_N_per_m;
  p.kt = m.tangential_stiffness_N_per_m;
  p.mu = m.friction_coefficient;
  using Mode = ViscousDampingDef::Mode;
  switch (m.viscous.mode) {
    case Mode::none: break;
    case Mode::rate: p.gamma_n = m.viscous.normal; p.gamma_t = m.viscous.tangential; break;
    case Mode::ratio: p.zeta_n = m.viscous.normal; p.zeta_t = m.viscous.tangential; break;
    case Mode::restitution:
      p.zeta_n = m.viscous.normal < 1.0 ? zeta_from_restitution(m.viscous.normal) : 0.0;
      p.zeta_t = p.zeta_n;
      break;
  }
  return p;
}

double series(double a, double b) { return a + b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }

}  // namespace

MaterialTable make_material_table(const std::vector<MaterialDef>& materials) {
  MaterialTable t;
  t.count = materials.size();
  t.pairs.resize(t.count * t.count);
  for (std::size_t a = 0; a < t.count; ++a) {
    for (std::size_t b = 0; b < t.count; ++b) {
      const PairParams pa = own_params(materials[a]), pb = own_params(materials[b]);
      PairParams p;
      p.kn = series(pa.kn, pb.kn);
      p.kt = series(pa.kt, pb.kt);
      p.mu = std::min(pa.mu, pb.mu);
      p.inv_kt = p.kt > 0.0 ? 1.0 / p.kt : 0.0;
      p.gamma_n = 0.5 * (pa.gamma_n + pb.gamma_n);
      p.gamma_t = 0.5 * (pa.gamma_t + pb.gamma_t);
      p.zeta_n = 0.5 * (pa.zeta_n + pb.zeta_n);
      p.zeta_t = 0.5 * (pa.zeta_t + pb.zeta_t);
      t.any_viscous = t.any_viscous || p.gamma_n > 0 || p.gamma_t > 0 || p.zeta_n > 0 || p.zeta_t > 0;
      t.any_zeta = t.any_zeta || p.zeta_n > 0 || p.zeta_t > 0;
      t.pairs[a * t.count + b] = p;
    }
  }
  return t;
}

}  // namespace voidspan::dem
