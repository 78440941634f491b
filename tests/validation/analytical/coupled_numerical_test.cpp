// §7: the whole Briançon-Villard solution against a fully numerical route written
// here: S0 by adaptive quadrature, both anchorages by ODE shooting, the capstan drop,
// and a GSL Brent root of the compatibility S0(f) = L + U_l + U_r.
#include <ostream>
#include <gtest/gtest.h>

#include "analytical/briancon_villard.h"
#include "numerical_routes.h"
#include "unit/analytical/test_support.h"

namespace voidspan::analytical {
namespace {

// The anchorage ODE's accuracy (numerical_routes.h) bounds the whole route's.
using numerical::kOdeTol;

struct Case {
  const char* name;
  BVInput in;
};
// Name the case in test listings instead of dumping its bytes.
inline void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }


BVInput base() {
  BVInput b;
  b.span_m = 2.0;
  b.load_Pa = 6741.88311;
  b.stiffness_N_per_m = 1.1e6;
  b.edge_friction = std::tan(test::deg(25.0));
  b.left = {1.1e6, 8871.09238, 0.005, 3.0};
  b.right = {1.1e6, 8871.09238, 0.005, std::nullopt};
  return b;
}

// Root bracketed around `guess` (the shooting has no solution above a finite side's
// capacity, which small sags would demand); the bracket does not bias the root.
double numerical_sag(const BVInput& in, double guess) {
  const double L = in.span_m, q = in.load_Pa, J = in.stiffness_N_per_m;
  const numerical::FrictionLaw ll{J, in.left.tau_max_Pa, in.left.mobilisation_m};
  const numerical::FrictionLaw lr{J, in.right.tau_max_Pa, in.right.mobilisation_m};
  auto g = [&](double f) {
    const double T_H = q * L * L / (8.0 * f);
    auto ds = [&](double x) { return std::sqrt(1.0 + std::pow(8.0 * f * x / (L * L), 2)); };
    const double T_edge = T_H * ds(0.5 * L);
    const double eps_u = in.cavity_strain == CavityStrain::uniform_TH ? T_H / J : T_edge / J;
    auto integrand = [&](double x) {
      return in.cavity_strain == CavityStrain::local ? ds(x) / (1.0 + T_H * ds(x) / J) : ds(x) / (1.0 + eps_u);
    };
    const double S0 = numerical::adaptive_integral(integrand, -0.5 * L, 0.5 * L);
    const double T_A = T_edge * std::exp(-in.edge_friction * std::atan(4.0 * f / L));
    return S0 - L - numerical::shoot(ll, T_A, in.left.length_m).U - numerical::shoot(lr, T_A, in.right.length_m).U;
  };
  struct Ctx { decltype(g)* f; } ctx{&g};
  gsl_function F{[](double f, void* p) { return (*static_cast<Ctx*>(p)->f)(f); }, &ctx};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, 0.97 * guess, 1.03 * guess);
  for (int i = 0; i < 200; ++i) {
    gsl_root_fsolver_iterate(s);
    if (gsl_root_fsolver_x_upper(s) - gsl_root_fsolver_x_lower(s) < 1e-14) break;
  }
  const double f = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  return f;
}

class CoupledVsNumerical : public ::testing::TestWithParam<Case> {};

TEST_P(CoupledVsNumerical, SagTensionsAndDisplacements) {
  const BVInput in = GetParam().in;
  const BVResult r = solve_briancon_villard(in);
  ASSERT_EQ(r.status, Status::ok);
  const double f = numerical_sag(in, r.sag_m);
  EXPECT_NEAR(r.sag_m / f, 1.0, kOdeTol);
  const double T_A = bv_anchor_tension(in.span_m, in.load_Pa, in.edge_friction, f);
  EXPECT_NEAR(r.T_A / T_A, 1.0, kOdeTol);
  const numerical::FrictionLaw law{in.stiffness_N_per_m, in.left.tau_max_Pa, in.left.mobilisation_m};
  EXPECT_NEAR(r.left.U / numerical::shoot(law, T_A, in.left.length_m).U, 1.0, kOdeTol);
  EXPECT_NEAR(r.right.U / numerical::shoot(law, T_A, in.right.length_m).U, 1.0, kOdeTol);
}

Case make(const char* name, void (*edit)(BVInput&)) {
  BVInput b = base();
  edit(b);
  return {name, b};
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CoupledVsNumerical,
    ::testing::Values(make("worked_case", [](BVInput&) {}),
                      make("elastic_anchorages", [](BVInput& b) { b.left.mobilisation_m = b.right.mobilisation_m = 0.05; }),
                      make("both_finite", [](BVInput& b) { b.right.length_m = 2.0; }),
                      make("uniform_Tedge", [](BVInput& b) { b.cavity_strain = CavityStrain::uniform_Tedge; }),
                      make("uniform_TH_no_edge_friction", [](BVInput& b) {
                        b.cavity_strain = CavityStrain::uniform_TH;
                        b.edge_friction = 0.0;
                      }),
                      make("wide_soft", [](BVInput& b) {
                        b.span_m = 4.0;
                        b.stiffness_N_per_m = 3e5;
                        b.load_Pa = 12e3;
                      })),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace voidspan::analytical
