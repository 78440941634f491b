#include "analytical/anchorage.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "analytical/roots.h"

namespace voidspan::analytical {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDecayFraction = 0.01;  // "T drops to 1 % of T_A" (§6.3 item 9)
// Beyond this argument sinh(z) = cosh(z) = e^z / 2 to 1e-17 relative; long stiff
// anchorages reach lambda LG ~ 1e3, where sinh itself overflows.
constexpr double kLargeArg = 20.0;

// sinh(y)/sinh(z) and cosh(y)/cosh(z) for 0 <= y <= z without overflow.
double sinh_ratio(double y, double z) {
  return std::exp(y - z) * std::expm1(-2.0 * y) / std::expm1(-2.0 * z);
}
double cosh_ratio(double y, double z) {
  return std::exp(y - z) * (1.0 + std::exp(-2.0 * y)) / (1.0 + std::exp(-2.0 * z));
}

// asinh(c sinh(z)) for c > 0, z >= 0, evaluated in logs when sinh(z) is large.
double asinh_of_scaled_sinh(double c, double z) {
  if (z < kLargeArg) return std::asinh(c * std::sinh(z));
  const double log_w = std::log(c) + z - std::numbers::ln2;  // ln(c sinh z)
  return log_w > kLargeArg ? log_w + std::numbers::ln2 : std::asinh(std::exp(log_w));
}

// Distance from the edge where T = 0.01 T_A, when the elastic zone starts at s_p with
// tension T_s and, for a finite sheet, T(X) = T_s sinh(lambda (LG - X)) / sinh(lambda L_e).
double decay_distance(const AnchorageParams& a, const AnchorageResult& r, double T_s) {
  const double target = kDecayFraction * r.T_A;
  if (r.T_A <= 0.0) return 0.0;
  if (target >= T_s)  // reached inside the plastic zone, where T = T_A - tau_max X
    return (r.T_A - target) / a.tau_max_Pa;
  if (!a.length_m)  // infinite: T = T_s exp(-lambda (X - s_p))
    return r.plastic_length + std::log(T_s / target) / r.lambda;
  const double LG = *a.length_m;
  return LG - asinh_of_scaled_sinh(target / T_s, r.lambda * r.elastic_length) / r.lambda;
}

}  // namespace

AnchorageResult anchorage_response(const AnchorageParams& a, double T_A) {
  AnchorageResult r;
  const double J = a.stiffness_N_per_m, tau = a.tau_max_Pa, U0 = a.mobilisation_m;
  r.k = tau / U0;
  r.lambda = std::sqrt(r.k / J);
  r.T_p = J * r.lambda * U0;  // = sqrt(J tau U0): tension at which u(0) reaches U0
  r.T_A = T_A;
  if (!a.length_m) {
    // §6.3 item 5, infinite sheet.
    r.capacity = kInf;
    r.safety = kInf;
    r.elastic_length = kInf;
    if (T_A <= r.T_p) {
      r.regime = Regime::elastic;
      r.U = T_A / (J * r.lambda);
      r.decay_length = decay_distance(a, r, T_A);
    } else {
      r.regime = Regime::elasto_plastic;
      r.plastic_length = (T_A - r.T_p) / tau;
      r.U = T_A * T_A / (2.0 * J * tau) + 0.5 * U0;  // first integral, T^2 = 2J int tau du
      r.decay_length = decay_distance(a, r, r.T_p);
    }
    return r;
  }
  // §6.3 item 6, finite sheet with a free end.
  const double LG = *a.length_m;
  r.capacity = tau * LG;
  const double lLG = r.lambda * LG;
  const double T_el = r.T_p * std::tanh(lLG);  // largest edge tension with no plastic zone
  if (T_A <= T_el) {
    r.regime = Regime::elastic;
    r.elastic_length = LG;
    r.U = T_A / (J * r.lambda * std::tanh(lLG));  // T_A coth(lambda LG) / (J lambda)
    r.u_end = T_A / (J * r.lambda * std::sinh(lLG));
    r.decay_length = decay_distance(a, r, T_A);
  } else {
    if (T_A >= r.capacity) {
      r.regime = Regime::sliding;
      r.T_A = T_A = r.capacity;  // the sheet cannot carry more; excess is rigid slip
      r.elastic_length = 0.0;
    } else {
      r.regime = Regime::elasto_plastic;
      // T_p tanh(lambda L_e) + tau (LG - L_e) = T_A, strictly decreasing in L_e since
      // d/dL_e = tau (sech^2 - 1) < 0; bracketed by [0, LG] because T_el < T_A < T_cap.
      auto h = [&](double Le) { return r.T_p * std::tanh(r.lambda * Le) + tau * (LG - Le) - T_A; };
      const RootResult root = find_root(h, 0.0, LG, RootTolerance{1e-15 * LG, 1e-15, 200});
      r.elastic_length = root.x;
      r.iterations = root.iterations;
    }
    const double sp = LG - r.elastic_length;
    r.plastic_length = sp;
    r.U = U0 + (T_A * sp - 0.5 * tau * sp * sp) / J;  // u'' = tau/J over the plastic zone
    r.u_end = U0 / std::cosh(r.lambda * r.elastic_length);
    r.decay_length = decay_distance(a, r, r.T_p * std::tanh(r.lambda * r.elastic_length));
  }
  r.safety = T_A > 0.0 ? r.capacity / T_A : kInf;
  return r;
}

AnchoragePoint anchorage_state_at(const AnchorageParams& a, const AnchorageResult& r, double X) {
  const double J = a.stiffness_N_per_m, tau = a.tau_max_Pa;
  const double sp = r.plastic_length;
  if (X <= sp && r.regime != Regime::elastic) {
    // Plastic zone: T = T_A - tau X, u = U - (T_A X - tau X^2 / 2) / J.
    return {r.T_A - tau * X, r.U - (r.T_A * X - 0.5 * tau * X * X) / J};
  }
  if (!a.length_m) {
    // Exponential tail from the start of the elastic zone (u = U0 there when plastic).
    const double T0 = r.regime == Regime::elastic ? r.T_A : r.T_p;
    const double e = std::exp(-r.lambda * (X - sp));
    return {T0 * e, T0 / (J * r.lambda) * e};
  }
  // Finite elastic zone of length L_e: u = u_end cosh(lambda (LG - X)) and
  // T = J lambda u_end sinh(lambda (LG - X)), written relative to the start of the zone
  // (T_s, u_s at X = s_p) so that large lambda L_e neither overflows nor gives 0 * inf.
  const double Y = r.lambda * (*a.length_m - X), Z = r.lambda * r.elastic_length;
  if (Z == 0.0) return {0.0, r.u_end};
  const bool elastic = r.regime == Regime::elastic;
  const double T_s = elastic ? r.T_A : r.T_p * std::tanh(Z);
  const double u_s = elastic ? r.U : a.mobilisation_m;
  return {T_s * sinh_ratio(Y, Z), u_s * cosh_ratio(Y, Z)};
}

}  // namespace voidspan::analytical
