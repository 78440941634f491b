#include "calibration/doe.h"

#include <cmath>
#include <limits>
#include <numeric>

#include "calibration/seed_plan.h"

namespace voidspan::calib {
namespace {

// 64 candidates: enough for the maximin choice to avoid clumped designs of 5-30
// points, at negligible cost next to one triaxial run.
constexpr int kCandidates = 64;

double min_distance_sq(const std::vector<std::vector<double>>& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < pts.size(); ++a)
    for (std::size_t b = a + 1; b < pts.size(); ++b) {
      double d = 0.0;
      for (std::size_t k = 0; k < pts[a].size(); ++k) d += (pts[a][k] - pts[b][k]) * (pts[a][k] - pts[b][k]);
      best = std::fmin(best, d);
    }
  return best;
}

}  // namespace

std::vector<std::vector<double>> latin_hypercube(std::size_t points, std::size_t dims, std::uint64_t seed) {
  std::uint64_t state = seed;
  std::vector<std::vector<double>> best;
  double best_score = -1.0;
  for (int c = 0; c < kCandidates; ++c) {
    std::vector<std::vector<double>> pts(points, std::vector<double>(dims));
    for (std::size_t k = 0; k < dims; ++k) {
      std::vector<std::size_t> perm(points);
      std::iota(perm.begin(), perm.end(), 0);
      for (std::size_t i = points; i > 1; --i) {  // Fisher-Yates, own generator
        const auto j = static_cast<std::size_t>(uniform01(state) * static_cast<double>(i));
        std::swap(perm[i - 1], perm[j]);
      }
      for (std::size_t i = 0; i < points; ++i)
        pts[i][k] = (static_cast<double>(perm[i]) + uniform01(state)) / static_cast<double>(points);
    }
    const double score = points > 1 ? min_distance_sq(pts) : 0.0;
    if (score > best_score) {
      best_score = score;
      best = std::move(pts);
    }
  }
  return best;
}

}  // namespace voidspan::calib
