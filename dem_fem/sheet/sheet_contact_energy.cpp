#include "dem_fem/sheet/sheet_contact_energy.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace voidspan::dem {

double sheet_contact_elastic_energy(const SheetContactStore& s) {
  double e = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) e += sheet_slot_elastic_energy(s, k);
  return e;
}

double sheet_contact_spring_lag(const SheetContactStore& s, const SheetTopology& topo, const SheetNodesView& nodes,
                                const SheetSpheresView& spheres, double dt) {
  double lag = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k)
    lag += 0.5 * dt * sheet_slot_normal_spring_power(s, k, topo, nodes, spheres.vel(s.sphere[k]));
  return lag;
}

double sheet_contact_dt_single(double k, double inv_mass_particle, double inv_mass_node) {
  const double w2 = k * (inv_mass_particle + inv_mass_node);
  return w2 > 0.0 ? 2.0 / std::sqrt(w2) : std::numeric_limits<double>::infinity();
}

SheetContactDtEstimate sheet_contact_dt_bound(const SheetContactStore& s, const SheetTopology& topo,
                                              std::span<const double> sphere_inv_mass_eff,
                                              std::span<const double> node_inv_mass) {
  std::vector<double> row_s(sphere_inv_mass_eff.size(), 0.0), row_n(node_inv_mass.size(), 0.0);
  for (std::size_t k = 0; k < s.size(); ++k) {
    std::uint32_t nd[3];
    const int nn = topo.feature_nodes(s.feature[k], nd);
    const double w[3] = {s.w0[k], s.w1[k], s.w2[k]};
    const double kc = std::max(s.kn[k], s.kt[k]);
    const double bp = std::sqrt(sphere_inv_mass_eff[s.sphere[k]]);
    double b[3] = {0.0, 0.0, 0.0};
    double sum = bp;
    for (int i = 0; i < nn; ++i) {
      b[i] = std::fabs(w[i]) * std::sqrt(node_inv_mass[nd[i]]);
      sum += b[i];
    }
    row_s[s.sphere[k]] += kc * bp * sum;
    for (int i = 0; i < nn; ++i) row_n[nd[i]] += kc * b[i] * sum;
  }
  SheetContactDtEstimate est;
  double lmax = 0.0;
  for (std::size_t i = 0; i < row_s.size(); ++i)
    if (row_s[i] > lmax) {
      lmax = row_s[i];
      est.node_limited = false;
      est.index = static_cast<std::uint32_t>(i);
    }
  for (std::size_t i = 0; i < row_n.size(); ++i)
    if (row_n[i] > lmax) {
      lmax = row_n[i];
      est.node_limited = true;
      est.index = static_cast<std::uint32_t>(i);
    }
  if (lmax > 0.0) est.dt = 2.0 / std::sqrt(lmax);
  return est;
}

}  // namespace voidspan::dem
