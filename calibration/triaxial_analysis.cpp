#include "calibration/triaxial_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "calibration/errors.h"
#include "calibration/least_squares.h"

namespace voidspan::calib {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMinSamples = 5;
constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

// Messages are appended piece by piece: GCC 12 -Wrestrict misfires on
// "literal" + std::string temporaries.
void require(bool ok, const char* field, const char* rule, std::size_t index = kNoIndex, std::size_t got = kNoIndex) {
  if (ok) return;
  std::string msg = field;
  if (index != kNoIndex) {
    msg += '[';
    msg += std::to_string(index);
    msg += ']';
  }
  msg += ": ";
  msg += rule;
  if (got != kNoIndex) {
    msg += ", got ";
    msg += std::to_string(got);
  }
  throw std::invalid_argument(msg);
}

void validate(const TriaxialHistory& h, const TriaxialAnalysisOptions& opt) {
  const std::size_t n = h.eps_a.size();
  require(n >= kMinSamples, "history.eps_a", "needs at least 5 samples", kNoIndex, n);
  require(h.eps_v.size() == n, "history.eps_v", "must have one value per eps_a sample");
  require(h.sigma1.size() == n, "history.sigma1", "must have one value per eps_a sample");
  require(h.sigma3.size() == n, "history.sigma3", "must have one value per eps_a sample");
  require(h.porosity.empty() || h.porosity.size() == n, "history.porosity", "must be empty or one value per sample");
  require(h.coordination.empty() || h.coordination.size() == n, "history.coordination",
          "must be empty or one value per sample");
  for (std::size_t k = 0; k < n; ++k) {
    require(std::isfinite(h.eps_a[k]) && std::isfinite(h.eps_v[k]), "history.eps_a", "strains must be finite", k);
    require(k == 0 || h.eps_a[k] > h.eps_a[k - 1], "history.eps_a", "must increase strictly", k);
    require(h.sigma3[k] > 0.0 && std::isfinite(h.sigma3[k]), "history.sigma3", "must be > 0 (compression positive)", k);
    require(h.sigma1[k] > 0.0 && std::isfinite(h.sigma1[k]), "history.sigma1", "must be > 0 (compression positive)", k);
  }
  validate_options(opt);
}

/// Samples [lo, hi) with |x - xc| <= h (x sorted).
std::pair<std::size_t, std::size_t> window(const std::vector<double>& x, double xc, double h) {
  const auto lo = std::lower_bound(x.begin(), x.end(), xc - h);
  const auto hi = std::upper_bound(lo, x.end(), xc + h);
  return {static_cast<std::size_t>(lo - x.begin()), static_cast<std::size_t>(hi - x.begin())};
}

struct Peak {
  double x = 0.0;
  double y = 0.0;
  bool at_end = false;
};

// Located on the moving average over +-h (robust to single noisy samples), then
// refined by a least-squares parabola over the same window: unbiased for a smooth
// peak, whose moving average would be lowered by ~h^2 |y''| / 6.
Peak robust_peak(const std::vector<double>& x, const std::vector<double>& y, double h) {
  const std::size_t n = x.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + y[k];
  std::size_t best = 0;
  double best_mean = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const auto [lo, hi] = window(x, x[k], h);
    const double mean = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
    if (mean > best_mean) {
      best_mean = mean;
      best = k;
    }
  }
  const auto [lo, hi] = window(x, x[best], h);
  const std::vector<double> c = polyfit(x, y, lo, hi, x[best], 2);
  if (c.empty()) return {x[best], y[best], best == n - 1};
  const double t_lo = x[lo] - x[best];
  const double t_hi = x[hi - 1] - x[best];
  double t = 0.0;
  bool clamped_right = false;
  if (c[2] < 0.0) {
    t = -c[1] / (2.0 * c[2]);
    clamped_right = t >= t_hi;
    t = std::clamp(t, t_lo, t_hi);
  } else {
    clamped_right = c[1] > 0.0;
    t = clamped_right ? t_hi : 0.0;
  }
  return {x[best] + t, c[0] + t * (c[1] + t * c[2]), hi == n && clamped_right};
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (y.empty()) return kNaN;
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  if (it == x.begin()) return y.front();
  if (it == x.end()) return y.back();
  const auto k = static_cast<std::size_t>(it - x.begin());
  const double w = (xq - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

struct WindowStats {
  double mean = kNaN;
  double std = kNaN;
};

// Exact mean and standard deviation of the piecewise-linear y(x) over [a, b]: strain
// weighted, so an uneven output interval does not bias the residual angle.
WindowStats piecewise_linear_stats(const std::vector<double>& x, const std::vector<double>& y, double a, double b) {
  if (a < x.front() || b > x.back()) return {};
  auto integrate = [&](auto&& segment) {
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < x.size(); ++k) {
      const double l = std::max(a, x[k]);
      const double r = std::min(b, x[k + 1]);
      if (r > l) sum += segment(l, r, interpolate(x, y, l), interpolate(x, y, r));
    }
    return sum;
  };
  const double width = b - a;
  const double mean = integrate([](double l, double r, double yl, double yr) { return 0.5 * (r - l) * (yl + yr); }) / width;
  const double var = integrate([mean](double l, double r, double yl, double yr) {
                       const double p = yl - mean, q = yr - mean;
                       return (r - l) * (p * p + p * q + q * q) / 3.0;
                     }) / width;
  return {mean, std::sqrt(std::max(var, 0.0))};
}

}  // namespace

void validate_options(const TriaxialAnalysisOptions& opt) {
  if (!(opt.peak_half_window >= 0.0)) throw CalibInputError("analysis.peak_half_window", "must be >= 0");
  if (!(opt.initial_fraction > 0.0 && opt.initial_fraction < 1.0))
    throw CalibInputError("analysis.initial_fraction", "must be in (0, 1)");
  if (opt.residual_window && !(opt.residual_window->first < opt.residual_window->second))
    throw CalibInputError("analysis.residual_window", "lower strain must be < upper strain");
}

double mobilised_friction(double sigma1, double sigma3) { return std::asin((sigma1 - sigma3) / (sigma1 + sigma3)); }

TriaxialMetrics analyse_triaxial(const TriaxialHistory& h, const TriaxialAnalysisOptions& opt) {
  validate(h, opt);
  const std::vector<double>& ea = h.eps_a;
  const std::size_t n = ea.size();
  std::vector<double> phi(n), q(n), eps_r(n);
  for (std::size_t k = 0; k < n; ++k) {
    phi[k] = mobilised_friction(h.sigma1[k], h.sigma3[k]);
    q[k] = h.sigma1[k] - h.sigma3[k];
    eps_r[k] = 0.5 * (h.eps_v[k] - ea[k]);  // eps_v = eps_a + 2 eps_r
  }
  const double hw = opt.peak_half_window;

  TriaxialMetrics m;
  const Peak pp = robust_peak(ea, phi, hw);
  m.phi_peak = pp.y;
  m.eps_a_peak = pp.x;
  m.peak_at_end = pp.at_end;
  const Peak qp = robust_peak(ea, q, hw);
  m.q_peak = qp.y;
  m.eps_a_q_peak = qp.x;

  const auto [res_lo, res_hi] =
      opt.residual_window.value_or(std::pair{ea.back() - 0.2 * (ea.back() - ea.front()), ea.back()});
  m.residual_lo = res_lo;
  m.residual_hi = res_hi;
  const WindowStats rs = piecewise_linear_stats(ea, phi, res_lo, res_hi);
  m.phi_residual = rs.mean;
  m.phi_residual_std = rs.std;

  // Secant modulus from the start of shear to half the peak deviator (first crossing).
  const double q0 = q.front(), e0 = ea.front();
  const double q50 = q0 + 0.5 * (m.q_peak - q0);
  m.E50 = m.eps_a_50 = kNaN;
  for (std::size_t k = 1; k < n && ea[k - 1] <= m.eps_a_q_peak; ++k) {
    if (q[k] >= q50) {
      const double w = (q50 - q[k - 1]) / (q[k] - q[k - 1]);
      m.eps_a_50 = ea[k - 1] + w * (ea[k] - ea[k - 1]);
      m.E50 = (q50 - q0) / (m.eps_a_50 - e0);
      break;
    }
  }

  // Initial linear part: drained triaxial with constant sigma3, so dq/deps_a = E and
  // -deps_r/deps_a = nu (least-squares slopes, intercepts free).
  std::size_t k_init = 0;
  while (k_init < n && q[k_init] - q0 <= opt.initial_fraction * (m.q_peak - q0)) ++k_init;
  m.initial_samples = k_init;
  const std::vector<double> eq = polyfit(ea, q, 0, k_init, e0, 1);
  const std::vector<double> er = polyfit(ea, eps_r, 0, k_init, e0, 1);
  const bool have_initial = k_init >= 3 && !eq.empty() && !er.empty();
  m.E_initial = have_initial ? eq[1] : kNaN;
  m.nu = have_initial ? -er[1] : kNaN;

  // Dilatancy at the peak: derivative of a parabola fitted to eps_v over +-h.
  // Vermeer & de Borst (1984), triaxial form, compression positive:
  //   sin psi = -deps_v / (2 deps_a - deps_v) = -d / (2 - d),  d = deps_v/deps_a.
  const auto [dlo, dhi] = window(ea, m.eps_a_peak, hw);
  const std::vector<double> cv = polyfit(ea, h.eps_v, dlo, dhi, m.eps_a_peak, 2);
  m.dilatancy_rate_peak = cv.empty() ? kNaN : cv[1];
  const double sin_psi = -m.dilatancy_rate_peak / (2.0 - m.dilatancy_rate_peak);
  m.psi_peak = (std::fabs(sin_psi) <= 1.0) ? std::asin(sin_psi) : kNaN;

  m.porosity_initial = h.porosity.empty() ? kNaN : h.porosity.front();
  m.porosity_peak = interpolate(ea, h.porosity, m.eps_a_peak);
  m.coordination_initial = h.coordination.empty() ? kNaN : h.coordination.front();
  m.coordination_peak = interpolate(ea, h.coordination, m.eps_a_peak);
  return m;
}

std::map<std::string, double> to_outputs(const TriaxialMetrics& m) {
  // The names a calibration target may use (targets.h), each with its metric.
  static constexpr std::pair<const char*, double TriaxialMetrics::*> kOutputs[] = {
      {"phi_peak", &TriaxialMetrics::phi_peak},
      {"eps_a_peak", &TriaxialMetrics::eps_a_peak},
      {"q_peak", &TriaxialMetrics::q_peak},
      {"phi_residual", &TriaxialMetrics::phi_residual},
      {"phi_residual_std", &TriaxialMetrics::phi_residual_std},
      {"E50", &TriaxialMetrics::E50},
      {"E_initial", &TriaxialMetrics::E_initial},
      {"nu", &TriaxialMetrics::nu},
      {"psi_peak", &TriaxialMetrics::psi_peak},
      {"porosity_initial", &TriaxialMetrics::porosity_initial},
      {"porosity_peak", &TriaxialMetrics::porosity_peak},
      {"coordination_initial", &TriaxialMetrics::coordination_initial},
      {"coordination_peak", &TriaxialMetrics::coordination_peak},
  };
  std::map<std::string, double> out;
  for (const auto& [name, member] : kOutputs)
    if (std::isfinite(m.*member)) out[name] = m.*member;
  // A peak at the very end is not a peak: the test stopped before it.
  if (m.peak_at_end) {
    out.erase("phi_peak");
    out.erase("eps_a_peak");
    out.erase("psi_peak");
  }
  return out;
}

PeakPassedMonitor::PeakPassedMonitor(PeakStopRule rule)
    : rule_(rule), q_max_(-std::numeric_limits<double>::infinity()) {}

bool PeakPassedMonitor::update(double eps_a, double q) {
  if (passed_) return true;
  if (q > q_max_) {
    q_max_ = q;
    eps_at_max_ = eps_a;
  }
  if (q_max_ > 0.0 && q <= (1.0 - rule_.drop_fraction) * q_max_) {
    if (!below_) below_ = true, below_since_ = eps_a;
    passed_ = eps_a - below_since_ >= rule_.sustain_strain;
  } else {
    below_ = false;
  }
  return passed_;
}

bool peak_clearly_passed(const TriaxialHistory& h, const PeakStopRule& rule) {
  PeakPassedMonitor mon(rule);
  const std::size_t n = std::min(h.eps_a.size(), std::min(h.sigma1.size(), h.sigma3.size()));
  for (std::size_t k = 0; k < n; ++k)
    if (mon.update(h.eps_a[k], h.sigma1[k] - h.sigma3[k])) return true;
  return false;
}

}  // namespace voidspan::calib
