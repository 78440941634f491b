#include "calibration/uncertainty.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace voidspan::calib {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Singular values below this fraction of the largest are a null space: relative
// round-off of the Gram matrix is ~1e-16, its square root ~1e-8.
constexpr double kRankTol = 1e-8;
// A parameter takes part in a null direction when its component exceeds this.
constexpr double kNullComponent = 1e-6;

}  // namespace

LaplaceResult laplace_covariance(const std::vector<std::vector<double>>& jacobian,
                                 const std::vector<double>& variances) {
  const std::size_t t = jacobian.size();
  const std::size_t n = t ? jacobian.front().size() : 0;
  LaplaceResult r;
  r.unit_sd.assign(n, kInf);
  r.unit_sd_conditional.assign(n, kInf);
  r.correlation.assign(n, std::vector<double>(n, kNaN));
  r.condition = kInf;

  std::vector<std::size_t> cols;  // measured columns
  for (std::size_t j = 0; j < n; ++j) {
    bool finite = true;
    for (std::size_t i = 0; i < t; ++i) finite = finite && std::isfinite(jacobian[i][j]);
    if (finite) cols.push_back(j);
  }
  if (cols.empty() || t == 0) return r;

  Eigen::MatrixXd m(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < t; ++i)
    for (std::size_t c = 0; c < cols.size(); ++c)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = jacobian[i][cols[c]] / std::sqrt(variances[i]);
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const double norm = m.col(static_cast<Eigen::Index>(c)).norm();
    if (norm > 0.0) r.unit_sd_conditional[cols[c]] = 1.0 / norm;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();  // min(t, cols) values, descending
  const Eigen::MatrixXd& v = svd.matrixV();
  const auto k_cols = static_cast<Eigen::Index>(cols.size());
  const double s_max = s.size() ? s(0) : 0.0;

  // Columns of V past the last significant singular value span the null space
  // (including the directions a short target list cannot see at all).
  Eigen::Index rank = 0;
  while (rank < s.size() && s(rank) > kRankTol * s_max) ++rank;
  std::vector<bool> determined(cols.size(), true);
  for (Eigen::Index k = rank; k < k_cols; ++k)
    for (Eigen::Index c = 0; c < k_cols; ++c)
      if (std::fabs(v(c, k)) > kNullComponent) determined[static_cast<std::size_t>(c)] = false;
  if (rank == k_cols && s_max > 0.0) r.condition = s_max / s(rank - 1);

  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(k_cols, k_cols);
  for (Eigen::Index k = 0; k < rank; ++k) cov += v.col(k) * v.col(k).transpose() / (s(k) * s(k));
  for (std::size_t a = 0; a < cols.size(); ++a) {
    if (!determined[a]) continue;
    const auto ia = static_cast<Eigen::Index>(a);
    r.unit_sd[cols[a]] = std::sqrt(cov(ia, ia));
    for (std::size_t b = 0; b < cols.size(); ++b) {
      if (!determined[b]) continue;
      const auto ib = static_cast<Eigen::Index>(b);
      r.correlation[cols[a]][cols[b]] = cov(ia, ib) / std::sqrt(cov(ia, ia) * cov(ib, ib));
    }
  }
  return r;
}

}  // namespace voidspan::calib
