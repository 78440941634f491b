#include "analytical/settlement.h"

#include <cmath>

namespace voidspan::analytical {

SettlementResult surface_settlement(SettlementRule rule, double f, double H, double Ce) {
  SettlementResult s;
  const double bulk = H * (Ce - 1.0);  // volume gained by the collapsed column per unit area
  const double plane_parabolic = f - 1.5 * bulk;
  const double axisym_parabolic = f - 2.0 * bulk;
  const double plane_uniform = 2.0 * f / 3.0 - bulk;
  switch (rule) {
    case SettlementRule::plane_parabolic: s.selected_raw = plane_parabolic; break;
    case SettlementRule::axisym_parabolic: s.selected_raw = axisym_parabolic; break;
    case SettlementRule::plane_uniform: s.selected_raw = plane_uniform; break;
  }
  s.plane_parabolic = std::fmax(0.0, plane_parabolic);
  s.axisym_parabolic = std::fmax(0.0, axisym_parabolic);
  s.plane_uniform = std::fmax(0.0, plane_uniform);
  s.selected = std::fmax(0.0, s.selected_raw);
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
