// The analytical design API: one typed input, one result per method.
//
// Everything here is SI (N, m, Pa, rad). The CLI converts the config's engineering
// units (kN/m, kPa, deg) at the boundary. Each method is a pure function
// `DesignResult f(const DesignInput&)`; no JSON, no I/O. Every intermediate quantity
// an auditor needs is kept in the result.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace voidspan::analytical {

/// A scalar output that does not apply to the method (e.g. BS 8006 has no T_H, a
/// design without arching no K) is NaN, never 0: the writers turn it into null with a
/// "not applicable" note, and any arithmetic on it stays visibly undefined.
inline constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

enum class CavityShape { strip, circular };  // plane strain | axisymmetric
enum class ArchingModel { terzaghi, none };   // none = full overburden
enum class KRule { one, rankine_active, jaky, krynine, value };
enum class EdgeFriction { lower, upper, both, none, value };
enum class CavityStrain { local, uniform_TH, uniform_Tedge };
enum class SettlementRule { plane_parabolic, axisym_parabolic, plane_uniform };
enum class Method { briancon_villard, fixed_ends, giroud, bs8006, rafael_inverse };

/// Reduction-factor scheme for the design strength of the sheet.
enum class StrengthScheme { iso_tr_20432, ebgeo };

struct CavityDef {
  double width_m = 2.0;  ///< L (strip width) or D (circular diameter), > 0
  CavityShape shape = CavityShape::strip;
};

struct FillDef {
  double height_m = 0.5;                ///< H > 0
  double unit_weight_N_per_m3 = 17e3;   ///< gamma > 0
  double friction_angle_rad = 0.7679;   ///< phi in (0, pi/2)
  double cohesion_Pa = 0.0;             ///< c >= 0
  double surcharge_Pa = 0.0;            ///< q_s >= 0
  double expansion_coefficient = 1.05;  ///< Ce >= 1 (bulking of the collapsed soil)
};

struct ArchingDef {
  ArchingModel model = ArchingModel::terzaghi;
  KRule k_rule = KRule::one;
  double k_value = 1.0;  ///< used when k_rule == value, > 0
};

struct SheetDef {
  double stiffness_N_per_m = 1.1e6;                  ///< J > 0
  std::optional<double> tensile_strength_N_per_m;   ///< T_char; not checked when absent
  std::optional<double> strain_at_break;            ///< not checked when absent
};

struct InterfaceDef {
  double upper_friction_angle_rad = 0.5236;  ///< delta_u (soil/sheet), [0, pi/2)
  double lower_friction_angle_rad = 0.4363;  ///< delta_l (subsoil/sheet), [0, pi/2)
  double mobilisation_displacement_m = 0.005;  ///< U0 > 0
};

struct AnchorageDef {
  std::optional<double> left_length_m = 3.0;  ///< empty = infinite
  std::optional<double> right_length_m;       ///< empty = infinite
};

struct OptionsDef {
  EdgeFriction edge_friction = EdgeFriction::lower;
  double edge_friction_value = 0.0;  ///< friction coefficient when edge_friction == value
  CavityStrain cavity_strain = CavityStrain::local;
  SettlementRule settlement_rule = SettlementRule::plane_parabolic;
  int quadrature_points = 64;  ///< Gauss-Legendre points for the unstretched length
  double profile_step_m = 0.1; ///< spacing of the output profiles
  bool profiles = true;        ///< false: no output profiles (a sweep writes none; saves their cost)
};

/// Partial factors, reduction factors and limits. An absent limit is not checked.
struct ChecksDef {
  double load_factor_fill = 1.0;       ///< f_fs on gamma (BS 8006 ULS commonly 1.3)
  double load_factor_surcharge = 1.0;  ///< f_q on the surcharge
  StrengthScheme strength_scheme = StrengthScheme::iso_tr_20432;
  // ISO/TR 20432 / BS 8006-1:2010: T_D = T_char / (RF_CR RF_ID RF_W RF_CH f_s)
  double rf_creep = 1.0, rf_installation = 1.0, rf_weathering = 1.0, rf_chemical = 1.0;
  double material_factor = 1.0;  ///< f_s (ISO) or gamma_M (EBGEO)
  // EBGEO: R_Bd = R_Bk0 / (A1 A2 A3 A4 A5 gamma_M)
  double a1 = 1.0, a2 = 1.0, a3 = 1.0, a4 = 1.0, a5 = 1.0;
  std::optional<double> strain_limit;             ///< eps_allow
  std::optional<double> settlement_limit_m;       ///< d_s,allow
  std::optional<double> settlement_ratio_limit;   ///< (d_s / D_s)_allow, e.g. 0.01
  double draw_angle_rad = 0.0;                    ///< theta_d: D_s = D + 2 H tan(theta_d)
  double pullout_factor_required = 1.0;           ///< required T_cap / T_A
  double bs8006_lambda = 1.0;                     ///< lambda of BS 8006 (0.67 often used for circular)
  std::optional<double> allowed_settlement_m;     ///< input of the RAFAEL inverse design
  // BS 8006 bond length L_b = f_n f_p T / (sigma_v (alpha_u tan d_u + alpha_l tan d_l))
  double bond_factor_fn = 1.0;    ///< f_n, economic ramification factor
  double bond_factor_fp = 1.0;    ///< f_p, pull-out partial factor
  double bond_alpha_upper = 1.0;  ///< interaction coefficient, upper face
  double bond_alpha_lower = 1.0;  ///< interaction coefficient, lower face
};

struct DesignInput {
  Method method = Method::briancon_villard;
  CavityDef cavity;
  FillDef fill;
  ArchingDef arching;
  SheetDef sheet;
  InterfaceDef interfaces;
  AnchorageDef anchorage;
  OptionsDef options;
  ChecksDef checks;
};

enum class Regime { elastic, elasto_plastic, sliding, none };  // none: not applicable
/// ok and ok_with_sliding have a state of the sheet; anchorage_failure (the anchorages
/// cannot hold it) and no_solution (the method finds no state, e.g. no Giroud arc up to
/// a semicircle, or a root that cannot be bracketed) have none: their state outputs are
/// reported as missing and their sheet checks do not pass.
enum class Status { ok, ok_with_sliding, anchorage_failure, no_solution };

/// True when the status carries a state of the sheet (ok, ok_with_sliding).
inline bool has_equilibrium(Status s) { return s == Status::ok || s == Status::ok_with_sliding; }

/// One anchorage side.
struct AnchorSideResult {
  Regime regime = Regime::none;
  std::optional<double> length_m;         ///< empty = infinite
  double edge_displacement_m = 0.0;       ///< U: displacement of the sheet at the edge towards the cavity (includes sliding_m)
  double mobilised_length_m = 0.0;        ///< s_p: fully mobilised (plastic) length
  double decay_length_m = 0.0;            ///< distance where T falls below 1 % of T_A
  double free_end_displacement_m = 0.0;   ///< u_end (0 for infinite; includes sliding_m)
  double capacity_N_per_m = 0.0;          ///< tau_max * LG (inf for infinite)
  double pullout_safety_factor = 0.0;     ///< T_cap / T_A (inf for infinite)
  double sliding_m = 0.0;                 ///< rigid slip beyond capacity (sliding regime)
  double elastic_length_m = 0.0;          ///< L_e = LG - s_p (finite), inf for infinite
};

/// Profiles along the sheet, x measured from the cavity centre (m). Edge points
/// appear twice (cavity side, then anchorage side) because of the capstan drop.
struct Profile {
  std::vector<double> x_m, strain, tension_N_per_m, horizontal_displacement_m, sag_m;
};

/// One design check: value vs limit, margin = 1 - value/limit (>= 0 passes).
struct CheckResult {
  std::string name;     ///< e.g. "rupture_uls"
  std::string formula;  ///< what was compared, for the report
  std::string unit;     ///< SI unit of value and limit ("N/m", "m", "" = dimensionless)
  double value = 0.0;
  double limit = 0.0;
  double margin = 0.0;
  bool passed = true;
};

struct DesignResult {
  Method method = Method::briancon_villard;
  Status status = Status::ok;
  std::string status_reason;  ///< why anchorage_failure or no_solution, or which side slides

  // Load
  double K = kNotApplicable;  ///< earth pressure coefficient used (not applicable without arching)
  double q_Pa = 0.0;        ///< vertical load on the sheet over the cavity
  double q0_Pa = 0.0;       ///< vertical stress on the anchorages
  double overburden_Pa = 0.0;  ///< gamma H + q_s (factored)
  double tau_max_Pa = 0.0;  ///< q0 (tan delta_u + tan delta_l)
  double T_p_N_per_m = 0.0; ///< sqrt(J tau_max U0): end of linear mobilisation

  // Membrane
  double sag_m = 0.0;                 ///< f (max deflection of the sheet)
  double T_H_N_per_m = 0.0;           ///< horizontal tension component
  double edge_angle_rad = 0.0;        ///< theta at the edge
  double T_max_N_per_m = 0.0;         ///< cavity side of the edge
  double T_anchor_N_per_m = 0.0;      ///< anchorage side (after the capstan drop)
  double edge_friction_coefficient = 0.0;  ///< mu_e used in exp(-mu_e theta)
  double arc_length_m = 0.0;          ///< S (deformed) over the cavity
  double unstretched_length_m = 0.0;  ///< S0 over the cavity
  double strain_max = 0.0, strain_centre = 0.0, strain_anchor = 0.0;

  AnchorSideResult left, right;
  double surface_settlement_m = 0.0;  ///< d_s under the selected rule, >= 0
  /// The selected rule's volume balance before the clamp at 0: negative when the
  /// expansion of the collapsed soil more than fills the sag (the surface cannot heave).
  double surface_settlement_raw_m = 0.0;
  std::string surface_settlement_note;  ///< why d_s was clamped at 0 (empty when it was not)
  // Every rule's d_s, each clamped at 0 (not applicable to BS 8006's equal-volume troughs).
  double settlement_plane_parabolic_m = 0.0;
  double settlement_axisym_parabolic_m = 0.0;
  double settlement_plane_uniform_m = 0.0;
  double surface_trough_width_m = 0.0;  ///< D_s

  // Inverse design (rafael_inverse) and BS 8006 extras
  std::optional<double> required_stiffness_N_per_m;
  double bs8006_lambda = 1.0;

  double design_strength_N_per_m = 0.0;  ///< T_D (0 when no strength given)
  std::vector<CheckResult> checks;
  Profile profile;

  std::optional<double> bond_length_m;   ///< BS 8006 bond (anchorage) length

  int root_iterations = 0;  ///< Brent iterations of the compatibility solve
  bool converged = true;    ///< the main root met its tolerance
  double compatibility_residual_m = 0.0;  ///< S0 - L - U_l - U_r at the solution (BV)
  std::vector<std::string> assumptions;  ///< human-readable switches and assumptions used
};

/// Runs one method. Never throws for a physical outcome (failure is a Status);
/// throws std::invalid_argument only for inputs that bypassed validation.
DesignResult run_design(const DesignInput& in);

const char* to_string(Method m);
const char* to_string(Regime r);
const char* to_string(Status s);

}  // namespace voidspan::analytical
