// The one dense least-squares solver of the library (column-pivoted Householder QR,
// Eigen), shared by the local polynomial fits of the triaxial analysis and the
// quadratic response surface, so that rank handling is decided in one place.
#pragma once

#include <cstddef>
#include <vector>

namespace voidspan::calib {

/// Minimises |A c - y|_2 for A given row-major with `cols` columns. Returns an empty
/// vector when A has fewer rows than columns or is numerically rank-deficient
/// (relative pivot threshold 1e-12): the caller then reports the quantity as unknown.
std::vector<double> least_squares(const std::vector<double>& a_rowmajor, std::size_t cols,
                                  const std::vector<double>& y);

/// Polynomial c0 + c1 t + ... of `degree` in t = x - x0, fitted to the samples
/// [lo, hi); empty when fewer than degree + 1 distinct abscissae.
std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y,
                            std::size_t lo, std::size_t hi, double x0, int degree);

}  // namespace voidspan::calib
