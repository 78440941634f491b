// run_design: validation, the (factored) load, dispatch to one method, settlement,
// checks and the assumption list. The physics lives in the per-method files.
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "analytical/briancon_villard.h"
#include "analytical/bs8006.h"
#include "analytical/checks.h"
#include "analytical/design.h"
#include "analytical/fixed_ends.h"
#include "analytical/giroud.h"
#include "analytical/profile.h"
#include "analytical/rafael.h"
#include "analytical/settlement.h"
#include "analytical/terzaghi.h"

namespace voidspan::analytical {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("run_design: ") + what);
}

void validate(const DesignInput& in) {
  constexpr double half_pi = std::numbers::pi / 2.0;
  require(in.cavity.width_m > 0.0, "cavity.width_m must be > 0");
  require(in.fill.height_m > 0.0, "fill.height_m must be > 0");
  require(in.fill.unit_weight_N_per_m3 > 0.0, "fill.unit_weight must be > 0");
  require(in.fill.friction_angle_rad > 0.0 && in.fill.friction_angle_rad < half_pi,
          "fill.friction_angle must be in (0, 90) deg");
  require(in.fill.cohesion_Pa >= 0.0 && in.fill.surcharge_Pa >= 0.0, "cohesion and surcharge must be >= 0");
  require(in.fill.expansion_coefficient >= 1.0, "fill.expansion_coefficient must be >= 1");
  require(in.arching.k_rule != KRule::value || in.arching.k_value > 0.0, "arching.k_value must be > 0");
  require(in.sheet.stiffness_N_per_m > 0.0, "sheet.stiffness must be > 0");
  require(in.interfaces.upper_friction_angle_rad >= 0.0 && in.interfaces.upper_friction_angle_rad < half_pi &&
              in.interfaces.lower_friction_angle_rad >= 0.0 && in.interfaces.lower_friction_angle_rad < half_pi,
          "interface friction angles must be in [0, 90) deg");
  require(in.interfaces.mobilisation_displacement_m > 0.0, "interfaces.U0 must be > 0");
  require(!in.anchorage.left_length_m || *in.anchorage.left_length_m > 0.0, "left anchorage length must be > 0");
  require(!in.anchorage.right_length_m || *in.anchorage.right_length_m > 0.0, "right anchorage length must be > 0");
  // A bound on the points keeps the quadrature table (allocated once per n) small.
  require(in.options.quadrature_points >= 1 && in.options.quadrature_points <= 1024,
          "options.quadrature_points must be in [1, 1024]");
  require(in.options.profile_step_m > 0.0, "options.profile_step_m must be > 0");
  require(in.options.edge_friction != EdgeFriction::value || in.options.edge_friction_value >= 0.0,
          "options.edge_friction_value must be >= 0");
  require(in.checks.load_factor_fill > 0.0 && in.checks.load_factor_surcharge > 0.0, "load factors must be > 0");
  require(strength_reduction(in.checks) > 0.0, "reduction and material factors must be > 0");
  require(in.method != Method::rafael_inverse || (in.checks.allowed_settlement_m && *in.checks.allowed_settlement_m > 0.0),
          "rafael_inverse needs checks.allowed_settlement_m > 0");
}

const char* name(KRule k) {
  switch (k) {
    case KRule::one: return "one (K = 1)";
    case KRule::rankine_active: return "rankine_active (Ka = tan^2(45 - phi/2))";
    case KRule::jaky: return "jaky (K0 = 1 - sin phi)";
    case KRule::krynine: return "krynine ((1 - sin^2 phi)/(1 + sin^2 phi))";
    case KRule::value: return "value";
  }
  return "?";
}
const char* name(EdgeFriction e) {
  switch (e) {
    case EdgeFriction::lower: return "lower (tan delta_lower)";
    case EdgeFriction::upper: return "upper (tan delta_upper)";
    case EdgeFriction::both: return "both (tan delta_upper + tan delta_lower)";
    case EdgeFriction::none: return "none";
    case EdgeFriction::value: return "value";
  }
  return "?";
}
const char* name(CavityStrain c) {
  switch (c) {
    case CavityStrain::local: return "local (eps = T(x)/J)";
    case CavityStrain::uniform_TH: return "uniform_TH (eps = T_H/J)";
    case CavityStrain::uniform_Tedge: return "uniform_Tedge (eps = T_edge/J)";
  }
  return "?";
}
const char* name(SettlementRule s) {
  switch (s) {
    case SettlementRule::plane_parabolic: return "plane_parabolic (d_s = f - 1.5 H (Ce - 1))";
    case SettlementRule::axisym_parabolic: return "axisym_parabolic (d_s = f - 2 H (Ce - 1))";
    case SettlementRule::plane_uniform: return "plane_uniform (d_s = 2f/3 - H (Ce - 1))";
  }
  return "?";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double edge_friction_coefficient(const DesignInput& in) {
  const double tu = std::tan(in.interfaces.upper_friction_angle_rad);
  const double tl = std::tan(in.interfaces.lower_friction_angle_rad);
  switch (in.options.edge_friction) {
    case EdgeFriction::lower: return tl;
    case EdgeFriction::upper: return tu;
    case EdgeFriction::both: return tu + tl;
    case EdgeFriction::none: return 0.0;
    case EdgeFriction::value: return in.options.edge_friction_value;
  }
  return tl;
}

// Load on the sheet: Terzaghi over the cavity (or full overburden), q0 = gamma H + q_s on
// the anchorages, with the load factors of ChecksDef on gamma and the surcharge (§10).
void fill_load(const DesignInput& in, bool arching_allowed, DesignResult& r) {
  const double gamma = in.fill.unit_weight_N_per_m3 * in.checks.load_factor_fill;
  const double qs = in.fill.surcharge_Pa * in.checks.load_factor_surcharge;
  TerzaghiInput t{in.cavity.shape, in.cavity.width_m, in.fill.height_m, gamma, in.fill.friction_angle_rad,
                  in.fill.cohesion_Pa, qs, arching_allowed ? in.arching.model : ArchingModel::none,
                  in.arching.k_rule, in.arching.k_value};
  const TerzaghiResult tr = terzaghi_load(t);
  r.K = t.model == ArchingModel::none ? kNotApplicable : tr.K;  // no arching: no K is used
  r.q_Pa = tr.q_Pa;
  r.overburden_Pa = tr.overburden_Pa;
  r.q0_Pa = tr.overburden_Pa;
  r.tau_max_Pa = r.q0_Pa * (std::tan(in.interfaces.upper_friction_angle_rad) +
                            std::tan(in.interfaces.lower_friction_angle_rad));
  r.T_p_N_per_m = std::sqrt(in.sheet.stiffness_N_per_m * r.tau_max_Pa * in.interfaces.mobilisation_displacement_m);
  auto& a = r.assumptions;
  a.push_back("load factors: f_fs = " + num(in.checks.load_factor_fill) + " on gamma, f_q = " +
              num(in.checks.load_factor_surcharge) + " on the surcharge");
  if (t.model == ArchingModel::none) {
    a.push_back(std::string("no arching: q = gamma H + q_s (full factored overburden)") +
                (arching_allowed ? "" : ", as the method prescribes"));
  } else {
    a.push_back(std::string("Terzaghi arching, ") +
                (in.cavity.shape == CavityShape::strip ? "plane strain (lever B)" : "axisymmetric (lever r = D/2)") +
                ", K rule " + name(in.arching.k_rule) + ", K = " + num(tr.K) + ", K tan(phi) = " + num(tr.K_tan_phi));
    if (tr.clamped) a.push_back("cohesion makes the Terzaghi stress negative; q = 0 used");
  }
}

// The Briançon-Villard path states it, and fixed ends take the same convention.
void circular_as_strip(const DesignInput& in, DesignResult& r) {
  if (in.cavity.shape == CavityShape::circular)
    r.assumptions.push_back("circular cavity: axisymmetric Terzaghi load, membrane solved with the plane-strain strip "
                            "parabola over the diameter D");
}

AnchorSideResult side_result(const AnchorageResult& a, std::optional<double> length, double slip) {
  AnchorSideResult s;
  s.regime = a.regime;
  s.length_m = length;
  s.edge_displacement_m = a.U + slip;
  s.mobilised_length_m = a.plastic_length;
  s.decay_length_m = a.decay_length;
  s.free_end_displacement_m = length ? a.u_end + slip : 0.0;
  s.capacity_N_per_m = a.capacity;
  s.pullout_safety_factor = a.safety;
  s.sliding_m = slip;
  s.elastic_length_m = a.elastic_length;
  return s;
}

void fill_membrane(const ParabolaResult& p, double J, DesignResult& r) {
  r.T_H_N_per_m = p.T_H;
  r.edge_angle_rad = p.theta;
  r.T_max_N_per_m = p.T_edge;
  r.arc_length_m = p.arc_length;
  r.unstretched_length_m = p.unstretched_length;
  r.strain_max = p.T_edge / J;
  r.strain_centre = p.T_H / J;
}

void run_briancon_villard(const DesignInput& in, DesignResult& r) {
  const double J = in.sheet.stiffness_N_per_m;
  BVInput b;
  b.span_m = in.cavity.width_m;
  b.load_Pa = r.q_Pa;
  b.stiffness_N_per_m = J;
  b.edge_friction = r.edge_friction_coefficient = edge_friction_coefficient(in);
  b.left = {J, r.tau_max_Pa, in.interfaces.mobilisation_displacement_m, in.anchorage.left_length_m};
  b.right = {J, r.tau_max_Pa, in.interfaces.mobilisation_displacement_m, in.anchorage.right_length_m};
  b.cavity_strain = in.options.cavity_strain;
  b.quadrature_points = in.options.quadrature_points;
  const BVResult s = solve_briancon_villard(b);
  r.status = s.status;
  r.status_reason = s.reason;
  r.T_anchor_N_per_m = s.T_A;
  r.left = side_result(s.left, in.anchorage.left_length_m, s.sliding_left_m);
  r.right = side_result(s.right, in.anchorage.right_length_m, s.sliding_right_m);
  r.root_iterations = s.iterations;
  r.converged = s.converged || s.status == Status::anchorage_failure;
  r.compatibility_residual_m = s.residual_m;
  auto& a = r.assumptions;
  circular_as_strip(in, r);
  a.push_back("anchorage stress q0 = gamma H + q_s on both faces; tau_max = q0 (tan delta_u + tan delta_l)");
  a.push_back(std::string("edge friction ") + name(in.options.edge_friction) + ": T_A = T_edge exp(-mu_e theta), mu_e = " +
              num(b.edge_friction));
  a.push_back(std::string("cavity strain ") + name(in.options.cavity_strain) + "; S0 by " +
              std::to_string(in.options.quadrature_points) + "-point Gauss-Legendre");
  a.push_back("anchorage: tau(u) = tau_max min(u/U0, 1), U0 = " + num(in.interfaces.mobilisation_displacement_m) +
              " m, Lagrangian coordinates (small displacement); no friction over the cavity");
  a.push_back("compatibility S0(f) = L + U_left + U_right, Brent x-tolerance 1e-15 max(1, f)");
  if (s.status == Status::no_solution) return;
  if (s.status == Status::anchorage_failure) {
    // The pull-out demand is the edge tension the anchorages would have to carry: that
    // of the same design with unlimited anchorage lengths (solvable when there is friction).
    b.left.length_m.reset();
    b.right.length_m.reset();
    r.T_anchor_N_per_m = solve_briancon_villard(b).T_A;
    for (AnchorSideResult* side : {&r.left, &r.right})
      side->pullout_safety_factor =
          r.T_anchor_N_per_m > 0.0 ? side->capacity_N_per_m / r.T_anchor_N_per_m : kNotApplicable;
    a.push_back("anchorage failure: no equilibrium, membrane quantities left at 0; pull-out demand T_A = " +
                num(r.T_anchor_N_per_m) + " N/m from the same design with unlimited anchorages");
    return;
  }
  fill_membrane(s.membrane, J, r);
  r.sag_m = s.sag_m;
  r.strain_anchor = s.T_A / J;
  if (in.options.profiles) r.profile = bv_profile(b, s, in.options.profile_step_m);
  const double step = in.options.profile_step_m;
  std::string drawn = "profiles every " + num(step) + " m; infinite sides drawn to their 1 % decay distance";
  for (const auto& [side, length] : {std::pair{"left", in.anchorage.left_length_m}, {"right", in.anchorage.right_length_m}})
    if (length && anchorage_drawn_to_decay(*length, step))
      drawn += std::string("; the ") + side + " anchorage, longer than " + std::to_string(kMaxProfileIntervals) +
               " steps, to its 1 % decay distance and its free end";
  a.push_back(drawn);
}

void run_fixed_ends(const DesignInput& in, DesignResult& r) {
  const ParabolaInput p{in.cavity.width_m, r.q_Pa, 0.0, in.sheet.stiffness_N_per_m, in.options.cavity_strain,
                        in.options.quadrature_points};
  const FixedEndsResult s = solve_fixed_ends(p);
  fill_membrane(s.membrane, in.sheet.stiffness_N_per_m, r);
  r.sag_m = s.sag_m;
  r.T_anchor_N_per_m = s.membrane.T_edge;
  r.strain_anchor = r.strain_max;
  r.root_iterations = s.iterations;
  r.converged = s.converged;
  ParabolaInput ps = p;
  ps.sag_m = s.sag_m;
  if (s.converged && in.options.profiles)
    append_cavity_profile(ps, s.membrane, 0.0, in.options.profile_step_m, r.profile);
  circular_as_strip(in, r);
  r.assumptions.push_back(std::string("fixed ends: rigid anchorages, no edge drop, S0(f) = L; cavity strain ") +
                          name(in.options.cavity_strain));
}

void run_giroud(const DesignInput& in, DesignResult& r) {
  const GiroudResult g = giroud_design({in.cavity.shape, in.cavity.width_m, r.q_Pa, in.sheet.stiffness_N_per_m});
  r.sag_m = g.sag_m;
  r.T_max_N_per_m = r.T_H_N_per_m = r.T_anchor_N_per_m = g.tension_N_per_m;
  r.strain_max = r.strain_centre = r.strain_anchor = g.strain;
  r.edge_angle_rad = g.solved ? std::asin(1.0 / (2.0 * g.omega)) : 0.0;  // half arc angle
  r.arc_length_m = in.cavity.width_m * (1.0 + g.strain);
  r.unstretched_length_m = in.cavity.width_m;
  r.root_iterations = g.iterations;
  r.converged = g.solved;
  if (g.solved && g.sag_m > 0.0 && in.options.profiles)
    r.profile = uniform_strain_profile(in.cavity.width_m, g.sag_m, g.strain, g.tension_N_per_m, true,
                                       in.options.profile_step_m);
  r.assumptions.push_back(std::string("Giroud et al. (1990) circular arc, uniform normal pressure p = q, ") +
                          (in.cavity.shape == CavityShape::strip ? "long void T = p b Omega" : "circular void T = p r Omega(y/2r)") +
                          ", fixed ends, uniform strain, T = J eps");
  if (!g.solved) r.status_reason = "no self-consistent arc up to a semicircle (p too large for J)";
}

void run_bs8006(const DesignInput& in, DesignResult& r) {
  r.bs8006_lambda = in.checks.bs8006_lambda;
  const Bs8006Result b = bs8006_design({in.cavity.width_m, r.q_Pa, in.checks.bs8006_lambda, in.sheet.stiffness_N_per_m});
  r.sag_m = b.sag_m;
  r.T_max_N_per_m = r.T_anchor_N_per_m = b.tension_N_per_m;
  r.strain_max = r.strain_centre = r.strain_anchor = b.strain;
  r.root_iterations = b.iterations;
  r.converged = b.converged;
  r.edge_angle_rad = std::atan(4.0 * b.sag_m / in.cavity.width_m);  // of the parabola y = D sqrt(3 eps/8)
  // BS 8006 gives the tension only: no horizontal component or lengths of the sheet.
  r.T_H_N_per_m = r.arc_length_m = r.unstretched_length_m = kNotApplicable;
  if (b.converged && in.options.profiles)
    r.profile = uniform_strain_profile(in.cavity.width_m, b.sag_m, b.strain, b.tension_N_per_m, false,
                                       in.options.profile_step_m);
  r.bond_length_m = bs8006_bond_length(in.checks.bond_factor_fn, in.checks.bond_factor_fp, b.tension_N_per_m, r.q0_Pa,
                                       in.checks.bond_alpha_upper, std::tan(in.interfaces.upper_friction_angle_rad),
                                       in.checks.bond_alpha_lower, std::tan(in.interfaces.lower_friction_angle_rad));
  r.assumptions.push_back("BS 8006: T_rs = 0.5 lambda w_T D sqrt(1 + 1/(6 eps)), lambda = " + num(r.bs8006_lambda) +
                          ", self-consistent with T = J eps, y = D sqrt(3 eps/8)");
  r.assumptions.push_back("BS 8006 bond length L_b = f_n f_p T/(q0 (alpha_u tan d_u + alpha_l tan d_l)), rigid-plastic");
}

void run_rafael(const DesignInput& in, DesignResult& r) {
  const RafaelResult s = rafael_inverse_design({in.cavity.shape, in.cavity.width_m, in.fill.height_m,
                                                in.fill.expansion_coefficient, r.q_Pa, *in.checks.allowed_settlement_m});
  r.sag_m = s.sag_m;
  r.T_max_N_per_m = r.T_anchor_N_per_m = s.tension_N_per_m;
  r.strain_max = r.strain_centre = r.strain_anchor = s.strain;
  r.edge_angle_rad = std::atan(4.0 * s.sag_m / in.cavity.width_m);
  r.required_stiffness_N_per_m = s.required_stiffness_N_per_m;
  // The inverse gives the edge tension and strain from the sag only.
  r.T_H_N_per_m = r.arc_length_m = r.unstretched_length_m = kNotApplicable;
  if (in.options.profiles)
    r.profile = uniform_strain_profile(in.cavity.width_m, s.sag_m, s.strain, s.tension_N_per_m, false,
                                       in.options.profile_step_m);
  r.assumptions.push_back(std::string("RAFAEL-style inverse (reconstructed): anchorages do not move, f from d_s,allow by ") +
                          name(s.rule) + ", eps = (8/3)(f/D)^2, T = (qD/2) sqrt(1 + D^2/(16 f^2)), J_req = T/eps");
}

// A method that found no state of the sheet (no bracket, no convergence, or a result
// that is not finite) says so with no_solution: zeros would pass every check.
void settle_status(DesignResult& r) {
  const bool finite = std::isfinite(r.sag_m) && std::isfinite(r.T_max_N_per_m) && std::isfinite(r.strain_max);
  if (has_equilibrium(r.status) && !(r.converged && finite)) {
    r.status = Status::no_solution;
    if (r.status_reason.empty())
      r.status_reason = r.converged ? "the solution is not finite (inputs beyond the method's range)"
                                    : "main root not bracketed or not converged";
  }
  if (r.status == Status::no_solution) {
    r.profile = {};  // a profile of no solution would only mislead
    r.assumptions.push_back("no solution (" + r.status_reason +
                            "): no state of the sheet is reported and no check passes");
  }
}

void settlement(const DesignInput& in, DesignResult& r) {
  const double H = in.fill.height_m, D = in.cavity.width_m;
  r.surface_trough_width_m = surface_trough_width(D, H, in.checks.draw_angle_rad);
  if (!has_equilibrium(r.status)) {
    // no state of the sheet: no settlement either (reported as missing)
  } else if (in.method == Method::bs8006) {
    // §3 (reconstructed): equal-volume parabolic troughs, no bulking; the Ce rules do not apply.
    const double ratio = D / r.surface_trough_width_m;
    r.surface_settlement_m = r.surface_settlement_raw_m =
        r.sag_m * (in.cavity.shape == CavityShape::strip ? ratio : ratio * ratio);
    r.settlement_plane_parabolic_m = r.settlement_axisym_parabolic_m = r.settlement_plane_uniform_m = kNotApplicable;
    r.assumptions.push_back("BS 8006 settlement: equal-volume parabolic troughs, d_s = y (D/D_s)" +
                            std::string(in.cavity.shape == CavityShape::strip ? "" : "^2") + ", no bulking");
  } else {
    const SettlementRule rule = in.method == Method::rafael_inverse
                                    ? (in.cavity.shape == CavityShape::circular ? SettlementRule::axisym_parabolic
                                                                                : SettlementRule::plane_parabolic)
                                    : in.options.settlement_rule;
    const SettlementResult st = surface_settlement(rule, r.sag_m, H, in.fill.expansion_coefficient);
    r.settlement_plane_parabolic_m = st.plane_parabolic;
    r.settlement_axisym_parabolic_m = st.axisym_parabolic;
    r.settlement_plane_uniform_m = st.plane_uniform;
    r.surface_settlement_m = st.selected;
    r.surface_settlement_raw_m = st.selected_raw;
    r.assumptions.push_back(std::string("settlement rule ") + name(rule) + ", Ce = " + num(in.fill.expansion_coefficient));
    if (st.selected_raw < 0.0) {
      r.surface_settlement_note = "the expansion of the collapsed soil fills the sag: d_s = 0 (raw volume balance " +
                                  num(st.selected_raw) + " m)";
      r.assumptions.push_back(r.surface_settlement_note + "; every rule's d_s is clamped at 0");
    }
  }
  r.assumptions.push_back("surface trough D_s = D + 2 H tan(theta_d), theta_d = " + num(in.checks.draw_angle_rad * kDeg) + " deg");
}

}  // namespace

DesignResult run_design(const DesignInput& in) {
  validate(in);
  DesignResult r;
  r.method = in.method;
  r.assumptions.push_back(std::string("method ") + to_string(in.method));
  // BS 8006 and RAFAEL load the sheet with the full overburden by definition (§1, §5).
  const bool arching = in.method != Method::bs8006 && in.method != Method::rafael_inverse;
  fill_load(in, arching, r);
  switch (in.method) {
    case Method::briancon_villard: run_briancon_villard(in, r); break;
    case Method::fixed_ends: run_fixed_ends(in, r); break;
    case Method::giroud: run_giroud(in, r); break;
    case Method::bs8006: run_bs8006(in, r); break;
    case Method::rafael_inverse: run_rafael(in, r); break;
  }
  if (in.method != Method::briancon_villard) {
    // Only Briançon-Villard models the mobilisation of the anchorages (T_p) and the
    // capstan drop at the edge; tau_max stays, BS 8006's bond length rests on it.
    r.T_p_N_per_m = r.edge_friction_coefficient = kNotApplicable;
  }
  settle_status(r);
  const double cavity_spacing = profile_spacing(in.cavity.width_m, in.options.profile_step_m);
  if (!r.profile.x_m.empty() && cavity_spacing > in.options.profile_step_m)
    r.assumptions.push_back("cavity profile every " + num(cavity_spacing) + " m instead of " +
                            num(in.options.profile_step_m) + " m: at most " + std::to_string(kMaxProfileIntervals) +
                            " intervals per segment");
  settlement(in, r);
  if (in.sheet.tensile_strength_N_per_m)
    r.design_strength_N_per_m = design_strength(in.checks, *in.sheet.tensile_strength_N_per_m);
  ChecksInput ci{r.T_max_N_per_m, r.strain_max, r.surface_settlement_m, r.surface_trough_width_m, {}};
  if (in.method == Method::briancon_villard) {
    if (in.anchorage.left_length_m) ci.anchors.push_back({"left", r.T_anchor_N_per_m, r.left.capacity_N_per_m});
    if (in.anchorage.right_length_m) ci.anchors.push_back({"right", r.T_anchor_N_per_m, r.right.capacity_N_per_m});
  }
  r.checks = run_checks(in.checks, in.sheet, ci);
  if (r.status == Status::anchorage_failure) {
    // Without equilibrium only the pull-out checks mean anything.
    std::erase_if(r.checks, [](const CheckResult& c) { return c.name.rfind("pullout_", 0) != 0; });
    r.assumptions.push_back("anchorage failure: only the pull-out checks are reported");
  } else if (r.status == Status::no_solution) {
    // No state to compare: every check is kept, with no value, and fails, so that a
    // design without a solution can never read as one that passes.
    for (CheckResult& c : r.checks) {
      c.value = c.margin = kNotApplicable;
      c.passed = false;
    }
  }
  r.assumptions.push_back(std::string("strength scheme ") +
                          (in.checks.strength_scheme == StrengthScheme::ebgeo ? "EBGEO" : "ISO/TR 20432") +
                          ", total reduction " + num(strength_reduction(in.checks)));
  return r;
}

}  // namespace voidspan::analytical
