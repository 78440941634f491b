#include "analytical/briancon_villard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analytical/roots.h"

namespace voidspan::analytical {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// §6.3 item 7: x-tolerance 1e-15 max(1, f) on the sag.
constexpr RootTolerance kSagTolerance{1e-15, 1e-15, 200};
// Edge slope a = 4f/L is bracketed by doubling/halving; 2^-200 .. 2^200 spans any
// physical sheet, so running out means "no bracket", reported as a regime.
constexpr int kMaxBracketSteps = 200;

ParabolaInput parabola_input(const BVInput& in, double f) {
  return {in.span_m, in.load_Pa, f, in.stiffness_N_per_m, in.cavity_strain, in.quadrature_points};
}

AnchorageParams side(const BVInput& in, const AnchorageParams& a) {
  AnchorageParams p = a;
  p.stiffness_N_per_m = in.stiffness_N_per_m;
  return p;
}

// ln(T_A / (qL/2)) as a function of the edge slope a = tan(theta) = 4f/L:
// T_A = (qL/2) sqrt(1 + a^2)/a exp(-mu atan a), strictly decreasing in a.
double log_anchor_tension_ratio(double a, double mu) {
  return 0.5 * std::log1p(a * a) - std::log(a) - mu * std::atan(a);
}

struct State {
  ParabolaResult membrane;
  double T_A = 0.0;
  AnchorageResult left, right;
  double g = 0.0;  // S0 - L - U_l - U_r
};

State evaluate(const BVInput& in, const AnchorageParams& pl, const AnchorageParams& pr, double f) {
  State s;
  s.membrane = parabola(parabola_input(in, f));
  s.T_A = s.membrane.T_edge * std::exp(-in.edge_friction * s.membrane.theta);  // capstan, §6.3 item 3
  s.left = anchorage_response(pl, s.T_A);
  s.right = anchorage_response(pr, s.T_A);
  s.g = s.membrane.unstretched_length - in.span_m - s.left.U - s.right.U;
  return s;
}

}  // namespace

double bv_anchor_tension(double span_m, double load_Pa, double mu_e, double sag_m) {
  const double a = 4.0 * sag_m / span_m;
  return 0.5 * load_Pa * span_m * std::exp(log_anchor_tension_ratio(a, mu_e));
}

BVResult solve_briancon_villard(const BVInput& in) {
  BVResult r;
  const double L = in.span_m;
  const AnchorageParams pl = side(in, in.left), pr = side(in, in.right);
  const double cap_l = pl.length_m ? pl.tau_max_Pa * *pl.length_m : kInf;
  const double cap_r = pr.length_m ? pr.tau_max_Pa * *pr.length_m : kInf;
  const double cap = std::min(cap_l, cap_r);
  const double half_qL = 0.5 * in.load_Pa * L;
  r.min_edge_tension = half_qL * std::exp(-in.edge_friction * std::numbers::pi / 2.0);

  if (!(in.load_Pa > 0.0)) {
    // No load (e.g. cohesion carries the column): flat, unstressed sheet.
    r.left = anchorage_response(pl, 0.0);
    r.right = anchorage_response(pr, 0.0);
    r.converged = true;
    r.reason = "no load on the sheet over the cavity";
    return r;
  }
  if ((!pl.length_m && !(pl.tau_max_Pa > 0.0)) || (!pr.length_m && !(pr.tau_max_Pa > 0.0))) {
    // Without interface friction an infinite anchorage pulls in without bound (U = inf):
    // nothing holds the sheet, whatever the sag.
    r.status = Status::anchorage_failure;
    r.reason = "no interface friction (tau_max = 0) on an infinite anchorage: nothing holds the sheet";
    r.T_A = r.min_edge_tension;
    r.left = anchorage_response(pl, r.T_A);
    r.right = anchorage_response(pr, r.T_A);
    return r;
  }
  auto g = [&](double f) { return evaluate(in, pl, pr, f).g; };
  auto finish = [&](double f) {
    const State s = evaluate(in, pl, pr, f);
    r.sag_m = f;
    r.membrane = s.membrane;
    r.T_A = s.T_A;
    r.left = s.left;
    r.right = s.right;
    r.residual_m = s.g;
  };

  double f_lo = 0.0;
  if (std::isfinite(cap)) {
    if (!(cap > r.min_edge_tension)) {
      r.status = Status::anchorage_failure;
      r.reason = "pull-out capacity tau_max*LG below the lowest possible edge tension "
                 "(qL/2)exp(-mu_e*pi/2): no equilibrium";
      r.T_A = r.min_edge_tension;
      r.left = anchorage_response(pl, r.T_A);
      r.right = anchorage_response(pr, r.T_A);
      return r;
    }
    // Sag at which T_A(f) = cap: bracket the edge slope a, then Brent on ln T_A.
    const double target = std::log(cap / half_qL);
    auto h = [&](double a) { return log_anchor_tension_ratio(a, in.edge_friction) - target; };
    double a_lo = 1.0, a_hi = 1.0;
    int n = 0;
    while (h(a_lo) < 0.0 && n++ < kMaxBracketSteps) a_lo *= 0.5;
    n = 0;
    while (h(a_hi) > 0.0 && n++ < kMaxBracketSteps) a_hi *= 2.0;
    if (h(a_lo) < 0.0 || h(a_hi) > 0.0) {
      r.status = Status::anchorage_failure;
      r.reason = "pull-out capacity too close to the lowest possible edge tension to bracket";
      return r;
    }
    const RootResult ra = find_root(h, a_lo, a_hi, kSagTolerance);
    f_lo = ra.x * L / 4.0;
    r.sag_at_capacity_m = f_lo;
    const State s = evaluate(in, pl, pr, f_lo);
    if (s.g >= 0.0) {
      // The sheet would need T_A > capacity: f is pinned where T_A = T_cap and the weaker
      // side(s) slide rigidly by the length still missing over the cavity (§6.3 item 7).
      finish(f_lo);
      const bool sl = cap_l == cap, sr = cap_r == cap;
      if (sl) r.left = anchorage_response(pl, cap_l);  // exactly at capacity: sliding
      if (sr) r.right = anchorage_response(pr, cap_r);
      const double missing = r.membrane.unstretched_length - L - r.left.U - r.right.U;
      const double slip = missing / ((sl ? 1.0 : 0.0) + (sr ? 1.0 : 0.0));
      if (sl) r.sliding_left_m = slip;
      if (sr) r.sliding_right_m = slip;
      r.residual_m = 0.0;
      r.converged = ra.converged;
      r.iterations = ra.iterations;
      const char* who = sl && sr ? "both sides" : sl ? "the left side" : "the right side";
      // The capacity tau_max LG is kept during the slip (small-displacement, Lagrangian
      // anchorage). A slip as long as the anchorage itself pulls the sheet out: failure.
      const double LG_slide = sl ? *pl.length_m : *pr.length_m;
      if (slip >= LG_slide) {
        r.status = Status::anchorage_failure;
        r.reason = std::string("rigid slip of ") + who + " would exceed its anchorage length: sheet pulled out";
        return r;
      }
      r.status = Status::ok_with_sliding;
      r.reason = std::string("edge tension reaches the pull-out capacity of ") + who +
                 ", which slides rigidly; the sag is pinned at T_A = tau_max*LG";
      return r;
    }
  } else {
    f_lo = 1e-3 * L;  // S0 -> 0 as f -> 0, so g < 0 for a small enough sag
    int n = 0;
    while (g(f_lo) >= 0.0 && ++n < kMaxBracketSteps) f_lo *= 0.5;
    if (n == kMaxBracketSteps) f_lo = 0.0;  // marks "no lower bracket"
  }
  double f_hi = std::max(0.5 * L, 2.0 * f_lo);
  if (f_lo == 0.0 || !expand_upper(g, f_hi, true, 2.0, kMaxBracketSteps)) {
    // With friction on both sides g runs from -inf (f -> 0) to +inf (f -> inf): only
    // inputs beyond the range of doubles get here, and that is no anchorage failure.
    r.status = Status::no_solution;
    r.reason = "no bracket for the compatibility equation S0(f) = L + U_l + U_r";
    return r;
  }
  const RootResult root = find_root(g, f_lo, f_hi, kSagTolerance);
  finish(root.x);
  r.iterations = root.iterations;
  r.converged = root.converged;
  return r;
}

}  // namespace voidspan::analytical
