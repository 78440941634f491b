#include "calibration/least_squares.h"

#include <Eigen/Dense>

#include <cmath>

namespace voidspan::calib {

std::vector<double> least_squares(const std::vector<double>& a_rowmajor, std::size_t cols,
                                  const std::vector<double>& y) {
  const std::size_t rows = y.size();
  if (cols == 0 || rows < cols || a_rowmajor.size() != rows * cols) return {};
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMatrix> a(a_rowmajor.data(), static_cast<Eigen::Index>(rows),
                                      static_cast<Eigen::Index>(cols));
  const Eigen::Map<const Eigen::VectorXd> b(y.data(), static_cast<Eigen::Index>(rows));
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-12);
  if (qr.rank() < static_cast<Eigen::Index>(cols)) return {};
  const Eigen::VectorXd c = qr.solve(b);
  return {c.data(), c.data() + c.size()};
}

std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y,
                            std::size_t lo, std::size_t hi, double x0, int degree) {
  if (hi <= lo || degree < 0) return {};
  const auto cols = static_cast<std::size_t>(degree) + 1;
  // Scale t by the window half-range so the columns are O(1): the QR rank test then
  // compares like with like whatever the strain magnitude.
  double scale = 0.0;
  for (std::size_t k = lo; k < hi; ++k) scale = std::fmax(scale, std::fabs(x[k] - x0));
  if (scale == 0.0) scale = 1.0;
  std::vector<double> a;
  std::vector<double> b;
  a.reserve((hi - lo) * cols);
  for (std::size_t k = lo; k < hi; ++k) {
    const double t = (x[k] - x0) / scale;
    double p = 1.0;
    for (std::size_t j = 0; j < cols; ++j, p *= t) a.push_back(p);
    b.push_back(y[k]);
  }
  std::vector<double> c = least_squares(a, cols, b);
  double s = 1.0;
  for (double& cj : c) {
    cj /= s;
    s *= scale;
  }
  return c;
}

}  // namespace voidspan::calib
