// Surface settlement from the sheet sag with a bulking coefficient Ce
// (analytical-methods.md §6.3 item 8): volume balances of the collapsed column.
#pragma once

#include "analytical/design.h"

namespace voidspan::analytical {

/// Each rule's d_s is clamped at 0: when the bulked soil more than fills the sag, the
/// balance is negative, a heave no volume balance can produce; the surface stays put.
struct SettlementResult {
  double plane_parabolic = 0.0;   ///< max(0, f - 1.5 H (Ce - 1))
  double axisym_parabolic = 0.0;  ///< max(0, f - 2 H (Ce - 1))
  double plane_uniform = 0.0;     ///< max(0, 2f/3 - H (Ce - 1))
  double selected = 0.0;          ///< the one of `rule`
  double selected_raw = 0.0;      ///< the balance of `rule` before the clamp (may be < 0)
};

SettlementResult surface_settlement(SettlementRule rule, double sag_m, double H, double Ce);

/// Inverse of a rule: the sag that gives surface settlement d_s (RAFAEL inverse, §5).
double sag_for_settlement(SettlementRule rule, double settlement_m, double H, double Ce);

/// Trough width at the surface D_s = D + 2 H tan(theta_d) (§3).
double surface_trough_width(double D, double H, double draw_angle_rad);

}  // namespace voidspan::analytical
