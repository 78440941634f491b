#include "calibration/response_surface.h"

#include <cmath>

#include "calibration/least_squares.h"

namespace voidspan::calib {

std::size_t QuadraticSurface::terms(std::size_t dims) { return (dims + 1) * (dims + 2) / 2; }

void QuadraticSurface::basis(const std::vector<double>& u, std::vector<double>& row) {
  row.push_back(1.0);
  for (const double x : u) row.push_back(x);
  for (std::size_t j = 0; j < u.size(); ++j)
    for (std::size_t k = j; k < u.size(); ++k) row.push_back(u[j] * u[k]);
}

std::optional<QuadraticSurface> QuadraticSurface::fit(const std::vector<std::vector<double>>& u,
                                                      const std::vector<double>& y) {
  if (u.empty() || u.size() != y.size()) return std::nullopt;
  const std::size_t p = terms(u.front().size());
  std::vector<double> a;
  a.reserve(u.size() * p);
  for (const auto& x : u) basis(x, a);
  QuadraticSurface s;
  s.coef_ = least_squares(a, p, y);
  if (s.coef_.empty()) return std::nullopt;
  double mean = 0.0;
  for (const double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double r = y[i] - s(u[i]);
    ss_res += r * r;
    ss_tot += (y[i] - mean) * (y[i] - mean);
  }
  s.r2_ = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
  s.rms_ = std::sqrt(ss_res / static_cast<double>(y.size()));
  return s;
}

double QuadraticSurface::operator()(const std::vector<double>& u) const {
  std::vector<double> row;
  row.reserve(coef_.size());
  basis(u, row);
  double v = 0.0;
  for (std::size_t i = 0; i < coef_.size(); ++i) v += coef_[i] * row[i];
  return v;
}

}  // namespace voidspan::calib
