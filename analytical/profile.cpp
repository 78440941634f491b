#include "analytical/profile.h"

#include <cmath>

namespace voidspan::analytical {
namespace {

void push(Profile& p, double x, double T, double strain, double u, double y) {
  p.x_m.push_back(x);
  p.tension_N_per_m.push_back(T);
  p.strain.push_back(strain);
  p.horizontal_displacement_m.push_back(u);
  p.sag_m.push_back(y);
}

// `sign` = -1 for the left side (x = -L/2 - X, displacement towards the cavity is +x).
void append_anchorage(const AnchorageParams& a, const AnchorageResult& r, double slip, double L,
                      double step, bool left, Profile& out) {
  // Beyond the distance where T has decayed to 1 % of T_A, T and u barely change: an
  // infinite side is drawn to that distance (rounded up to a whole step, at least one),
  // and so is a finite side too long to be drawn at every step, which then ends on its
  // free end. A finite side is never drawn beyond its length.
  const double decay = std::ceil(r.decay_length / step) * step;
  std::vector<double> X;
  if (!a.length_m) {
    grid_points(std::fmax(decay, step), step, X);
  } else {
    const double LG = *a.length_m;
    grid_points(anchorage_drawn_to_decay(LG, step) ? std::fmin(decay, LG) : LG, step, X);
    if (X.back() < LG) X.push_back(LG);
  }
  const double J = a.stiffness_N_per_m;
  const double dir = left ? -1.0 : 1.0;
  const std::size_t n = X.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double Xi = left ? X[n - 1 - i] : X[i];
    const AnchoragePoint s = anchorage_state_at(a, r, Xi);
    push(out, dir * (0.5 * L + Xi), s.T, s.T / J, -dir * (s.u + slip), 0.0);
  }
}

}  // namespace

double profile_spacing(double length, double step) {
  return std::fmax(step, length / static_cast<double>(kMaxProfileIntervals));
}

bool anchorage_drawn_to_decay(double length, double step) {
  return !(length <= static_cast<double>(kMaxProfileIntervals) * step);
}

void grid_points(double length, double step, std::vector<double>& out) {
  out.clear();
  if (!(length > 0.0 && std::isfinite(length))) {
    out.push_back(0.0);
    return;
  }
  const double h = profile_spacing(length, step);
  const double tiny = 1e-9 * h;
  // h >= length / kMaxProfileIntervals, so the loop ends by itself within the bound;
  // the bound only guards against rounding.
  for (std::size_t k = 0; k <= kMaxProfileIntervals; ++k) {
    const double x = static_cast<double>(k) * h;
    if (x >= length - tiny) break;
    out.push_back(x);
  }
  out.push_back(length);
}

void append_cavity_profile(const ParabolaInput& in, const ParabolaResult& p, double U_left,
                           double step, Profile& out) {
  const double L = in.span_m, J = in.stiffness_N_per_m;
  std::vector<double> s;
  grid_points(L, step, s);
  // Material coordinate of the point at x: X0(x) = -L/2 - U_left + int_{-L/2}^{x} ds/(1+eps).
  double x_prev = -0.5 * L, X0 = -0.5 * L - U_left;
  for (double si : s) {
    const double x = -0.5 * L + si;
    if (x > x_prev) X0 += parabola_unstretched_between(in, p, x_prev, x);
    x_prev = x;
    const double T = parabola_tension(L, in.sag_m, p.T_H, x);
    const double eps = in.cavity_strain == CavityStrain::local ? T / J
                       : in.cavity_strain == CavityStrain::uniform_TH ? p.strain_centre
                                                                      : p.strain_edge;
    push(out, x, T, eps, x - X0, parabola_sag(L, in.sag_m, x));
  }
}

Profile uniform_strain_profile(double b, double y, double eps, double T, bool circular, double step) {
  Profile out;
  std::vector<double> s;
  grid_points(b, step, s);
  const double R = (0.25 * b * b + y * y) / (2.0 * y);  // arc radius through the chord ends
  const double k = 8.0 * y / (b * b);                    // parabola: y'(x) = -k x
  // Arc length from the centre to x (odd in x).
  auto arc = [&](double x) {
    if (y <= 0.0) return x;  // flat sheet
    if (circular) return R * std::asin(x / R);
    const double kx = k * x;
    return 0.5 * x * std::sqrt(1.0 + kx * kx) + std::asinh(kx) / (2.0 * k);
  };
  for (double si : s) {
    const double x = -0.5 * b + si;
    const double sag = y <= 0.0 ? 0.0 : circular ? std::sqrt(R * R - x * x) - (R - y) : y * (1.0 - 4.0 * x * x / (b * b));
    const double X0 = -0.5 * b + (arc(x) - arc(-0.5 * b)) / (1.0 + eps);
    push(out, x, T, eps, x - X0, sag);
  }
  return out;
}

Profile bv_profile(const BVInput& in, const BVResult& r, double step) {
  Profile out;
  AnchorageParams pl = in.left, pr = in.right;
  pl.stiffness_N_per_m = pr.stiffness_N_per_m = in.stiffness_N_per_m;
  append_anchorage(pl, r.left, r.sliding_left_m, in.span_m, step, true, out);
  const ParabolaInput pin{in.span_m, in.load_Pa, r.sag_m, in.stiffness_N_per_m, in.cavity_strain,
                          in.quadrature_points};
  append_cavity_profile(pin, r.membrane, r.left.U + r.sliding_left_m, step, out);
  append_anchorage(pr, r.right, r.sliding_right_m, in.span_m, step, false, out);
  return out;
}

}  // namespace voidspan::analytical
