#include "analytical/gauss_legendre.h"

#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace voidspan::analytical {
namespace {
struct TableDeleter {
  void operator()(gsl_integration_glfixed_table* t) const { gsl_integration_glfixed_table_free(t); }
};
using TablePtr = std::unique_ptr<gsl_integration_glfixed_table, TableDeleter>;
}  // namespace

const gsl_integration_glfixed_table* gauss_legendre_table(int n) {
  if (n < 1) throw std::invalid_argument("gauss_legendre_table: n must be >= 1");
  // A handful of distinct n per run: a linear scan beats a map.
  thread_local std::vector<std::pair<int, TablePtr>> cache;
  for (const auto& [k, t] : cache)
    if (k == n) return t.get();
  cache.emplace_back(n, TablePtr(gsl_integration_glfixed_table_alloc(static_cast<size_t>(n))));
  return cache.back().second.get();
}

}  // namespace voidspan::analytical
