#include "dem_fem/sheet/sheet_time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dem_fem/sheet/sheet_error.h"

namespace voidspan::dem {

void sheet_nodal_stiffness_bound(const SheetStore& s, std::vector<double>& k) {
  k.assign(s.node_count(), 0.0);
  for (const SheetInfo& info : s.sheets) {
    const std::size_t K = static_cast<std::size_t>(info.family_count);
    for (std::int32_t q = 0; q < info.element_count; ++q) {
      const std::size_t e = static_cast<std::size_t>(info.element_first + q);
      double k0 = 0.0, k1 = 0.0, k2 = 0.0;
      for (std::size_t f = 0; f < K; ++f) {
        const std::size_t ef = element_family_index(info, e, f);
        if (s.broken[ef]) continue;
        const FibreFamily& fam = s.families[info.family_first + f];
        const double mu = std::max(fam.stiffness_N_per_m, fam.compression_stiffness_N_per_m);
        const double a = std::fabs(s.c0[ef]), b = std::fabs(s.c1[ef]), c = std::fabs(s.c2[ef]);
        const double w = s.area0[e] * mu * (a + b + c);
        k0 += w * a, k1 += w * b, k2 += w * c;
      }
      k[s.n0[e]] += k0;
      k[s.n1[e]] += k1;
      k[s.n2[e]] += k2;
    }
  }
}

SheetTimeStep sheet_critical_time_step(const SheetStore& s, int sheet) {
  std::vector<double> k;
  sheet_nodal_stiffness_bound(s, k);
  SheetTimeStep r;
  r.critical_s = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.node_count(); ++i) {
    if (sheet >= 0 && s.node_sheet[i] != sheet) continue;
    if (s.inv_mass[i] == 0.0 || !(k[i] > 0.0)) continue;  // no free DOF, or nothing holds it
    const double dt = 2.0 * std::sqrt(s.mass[i] / k[i]);
    if (dt < r.critical_s) {
      r.critical_s = dt;
      r.node = static_cast<std::int32_t>(i);
      r.sheet = s.node_sheet[i];
      r.stiffness_N_per_m = k[i];
      r.mass_kg = s.mass[i];
    }
  }
  return r;
}

SheetMassScaling required_mass_scaling(const SheetStore& s, int sheet, double dt_target_s) {
  if (sheet < 0 || static_cast<std::size_t>(sheet) >= s.sheets.size())
    throw SheetError("sheet", std::to_string(sheet) + " does not exist");
  if (!(dt_target_s > 0.0) || !std::isfinite(dt_target_s)) throw SheetError("dt_target_s", "must be > 0 and finite");
  const double now = sheet_critical_time_step(s, sheet).critical_s;
  SheetMassScaling m;
  m.critical_s_physical = now / std::sqrt(s.sheets[static_cast<std::size_t>(sheet)].mass_scaling);
  const double r = dt_target_s / m.critical_s_physical;
  m.factor = std::isfinite(r) ? std::max(1.0, r * r) : 1.0;
  m.critical_s_scaled = m.critical_s_physical * std::sqrt(m.factor);
  return m;
}

}  // namespace voidspan::dem
