// Cached GSL Gauss-Legendre tables (gsl_integration_glfixed), one set per thread.
#pragma once

#include <gsl/gsl_integration.h>

namespace voidspan::analytical {

/// Table for n points (n >= 1), allocated on first use per thread and kept, so the
/// compatibility solve integrates without allocating.
const gsl_integration_glfixed_table* gauss_legendre_table(int n);

}  // namespace voidspan::analytical
