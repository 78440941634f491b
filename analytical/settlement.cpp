#include "analytical/settlement.h"

#include <cmath>

namespace voidspan::analytical {

SettlementResult surface_settlement(SettlementRule rule, double f, double H, double Ce) {
  SettlementResult s;
  const double bulk = H * (Ce - 1.0);  // volume gained by the collapsed column per unit area
  s.plane_parabolic = f - 1.5 * bulk;
  s.axisym_parabolic = f - 2.0 * bulk;
  s.plane_uniform = 2.0 * f / 3.0 - bulk;
  switch (rule) {
    case SettlementRule::plane_parabolic: s.selected = s.plane_parabolic; break;
    case SettlementRule::axisym_parabolic: s.selected = s.axisym_parabolic; break;
    case SettlementRule::plane_uniform: s.selected = s.plane_uniform; break;
  }
  return s;
}

double sag_for_settlement(SettlementRule rule, double d_s, double H, double Ce) {
  const double bulk = H * (Ce - 1.0);
  switch (rule) {
    case SettlementRule::plane_parabolic: return d_s + 1.5 * bulk;
    case SettlementRule::axisym_parabolic: return d_s + 2.0 * bulk;
    case SettlementRule::plane_uniform: return 1.5 * (d_s + bulk);
  }
  return d_s;
}

double surface_trough_width(double D, double H, double draw_angle_rad) {
  return D + 2.0 * H * std::tan(draw_angle_rad);
}

}  // namespace voidspan::analytical
