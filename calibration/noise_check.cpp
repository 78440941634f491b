#include "calibration/noise_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace voidspan::calib {
namespace {

struct Moments {
  double mean = 0.0;
  double ss = 0.0;  // sum of squared deviations
  int n = 0;
};

Moments moments(const std::vector<std::optional<std::vector<double>>>& runs, std::size_t i) {
  Moments m;
  for (const auto& r : runs)
    if (r) {
      m.mean += (*r)[i];
      ++m.n;
    }
  if (m.n == 0) return m;
  m.mean /= m.n;
  for (const auto& r : runs)
    if (r) m.ss += ((*r)[i] - m.mean) * ((*r)[i] - m.mean);
  return m;
}

}  // namespace

NoiseEstimate estimate_noise(const std::vector<std::optional<std::vector<double>>>& centre,
                             const std::vector<std::optional<std::vector<double>>>& offset, std::size_t targets) {
  NoiseEstimate e;
  for (std::size_t i = 0; i < targets; ++i) {
    const Moments c = moments(centre, i), o = moments(offset, i);
    if (c.n < 2 || o.n < 2)
      throw std::runtime_error("phase A (noise check): fewer than 2 successful runs at the " +
                               std::string(c.n < 2 ? "centre" : "offset") + " point; cannot measure the noise");
    e.dof = c.n + o.n - 2;
    e.sigma.push_back(std::sqrt((c.ss + o.ss) / e.dof));
    e.diagonal_change.push_back(o.mean - c.mean);

    // Correlation over the seeds usable at both points (two-pass: E50 is ~1e7 Pa with
    // a noise of a few %, where the one-pass formula loses the digits that matter).
    std::vector<std::pair<double, double>> xy;
    for (std::size_t s = 0; s < std::min(centre.size(), offset.size()); ++s)
      if (centre[s] && offset[s]) xy.emplace_back((*centre[s])[i], (*offset[s])[i]);
    e.pairs = static_cast<int>(xy.size());
    double mx = 0.0, my = 0.0;
    for (const auto& [x, y] : xy) mx += x, my += y;
    mx /= static_cast<double>(xy.size()), my /= static_cast<double>(xy.size());
    double vx = 0.0, vy = 0.0, cxy = 0.0;
    for (const auto& [x, y] : xy) vx += (x - mx) * (x - mx), vy += (y - my) * (y - my), cxy += (x - mx) * (y - my);
    // No variance beyond round-off: differences are exact, which is what rho = 1 means
    // to CRN.
    constexpr double kRoundoff = 1e-12;
    const double floor_x = kRoundoff * kRoundoff * mx * mx * static_cast<double>(xy.size());
    const double floor_y = kRoundoff * kRoundoff * my * my * static_cast<double>(xy.size());
    const bool noisy = xy.size() >= 2 && vx > floor_x && vy > floor_y && vx > 0.0 && vy > 0.0;
    e.rho.push_back(noisy ? std::clamp(cxy / std::sqrt(vx * vy), -1.0, 1.0) : 1.0);
  }
  return e;
}

double crn_difference_sd(double sigma, double rho, int m) {
  return sigma * std::sqrt(2.0 * (1.0 - std::max(rho, 0.0)) / m);
}

}  // namespace voidspan::calib
