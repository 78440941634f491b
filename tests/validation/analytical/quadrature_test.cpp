// §2.1 / §7: the unstretched length S0 by Gauss-Legendre and the closed-form arc
// length against adaptive Gauss-Kronrod quadrature of integrands written out here.
#include <gtest/gtest.h>

#include "analytical/membrane_parabola.h"
#include "numerical_routes.h"

namespace voidspan::analytical {
namespace {

// Both routes integrate an analytic integrand to near machine precision (qag at 1e-13
// relative, 64-point Gauss-Legendre converges geometrically), so 1e-12 leaves room only
// for rounding.
constexpr double kQuadTol = 1e-12;

struct Shape {
  double L, q, f, J;
};

class S0VsAdaptive : public ::testing::TestWithParam<Shape> {};

TEST_P(S0VsAdaptive, AllCavityStrainRules) {
  const Shape s = GetParam();
  const double T_H = s.q * s.L * s.L / (8.0 * s.f);
  auto ds = [&](double x) { return std::sqrt(1.0 + std::pow(8.0 * s.f * x / (s.L * s.L), 2)); };
  auto local = [&](double x) { return ds(x) / (1.0 + T_H * ds(x) / s.J); };
  const double S_num = numerical::adaptive_integral(ds, -0.5 * s.L, 0.5 * s.L);
  const double S0_num = numerical::adaptive_integral(local, -0.5 * s.L, 0.5 * s.L);
  const double T_edge = T_H * std::sqrt(1.0 + 16.0 * s.f * s.f / (s.L * s.L));

  ParabolaInput in{s.L, s.q, s.f, s.J, CavityStrain::local, 64};
  const ParabolaResult p = parabola(in);
  EXPECT_NEAR(p.arc_length / S_num, 1.0, kQuadTol);
  EXPECT_NEAR(p.unstretched_length / S0_num, 1.0, kQuadTol);
  in.cavity_strain = CavityStrain::uniform_TH;
  EXPECT_NEAR(parabola(in).unstretched_length / (S_num / (1.0 + T_H / s.J)), 1.0, kQuadTol);
  in.cavity_strain = CavityStrain::uniform_Tedge;
  EXPECT_NEAR(parabola(in).unstretched_length / (S_num / (1.0 + T_edge / s.J)), 1.0, kQuadTol);
}

INSTANTIATE_TEST_SUITE_P(Shapes, S0VsAdaptive,
                         ::testing::Values(Shape{2.0, 6741.88, 0.2095, 1.1e6},  // worked case
                                           Shape{2.0, 6741.88, 0.01, 1.1e6},    // shallow
                                           Shape{5.0, 30e3, 1.5, 2e5},          // deep, soft
                                           Shape{1.0, 1e3, 0.5, 5e4}));         // semicircle-deep

// §2.1 "closed form (substitution t = sinh u)": with k x = sinh u, s = cosh u,
// S0 = (2/k) int_0^U cosh^2 u / (1 + b cosh u) du, b = T_H/J, U = asinh(kL/2), and
// cosh^2/(1 + b cosh) = cosh/b - 1/b^2 + (1/b^2)/(1 + b cosh), whose last integral is
// 2/sqrt(1-b^2) atanh(sqrt((1-b)/(1+b)) tanh(U/2)) for b < 1.
// The 1/b^2 terms cancel: ~1/b^2 ulps are lost, so the tolerance is 10 eps / b^2.
TEST(S0ClosedForm, SinhSubstitution) {
  for (const Shape s : {Shape{2.0, 6741.88, 0.2095, 1.1e6}, Shape{5.0, 30e3, 1.5, 2e5}, Shape{1.0, 1e3, 0.5, 5e4}}) {
    const double k = 8.0 * s.f / (s.L * s.L), b = s.q * s.L * s.L / (8.0 * s.f) / s.J;
    const double U = std::asinh(0.5 * k * s.L);
    const double I = 2.0 / std::sqrt(1.0 - b * b) * std::atanh(std::sqrt((1.0 - b) / (1.0 + b)) * std::tanh(0.5 * U));
    const double closed = 2.0 / k * (std::sinh(U) / b - U / (b * b) + I / (b * b));
    const double gl = parabola({s.L, s.q, s.f, s.J, CavityStrain::local, 64}).unstretched_length;
    EXPECT_NEAR(gl / closed, 1.0, 10.0 * 2.2e-16 / (b * b)) << "b = " << b;
  }
}

// Fewer Gauss-Legendre points converge towards the 64-point value (the option is live).
TEST(S0GaussLegendre, ConvergesWithPoints) {
  ParabolaInput in{2.0, 6741.88, 0.2095, 1.1e6, CavityStrain::local, 64};
  const double ref = parabola(in).unstretched_length;
  double prev_err = 1.0;
  for (int n : {2, 4, 8}) {
    in.quadrature_points = n;
    const double err = std::fabs(parabola(in).unstretched_length - ref) / ref;
    EXPECT_LT(err, prev_err) << n << " points";
    prev_err = err;
  }
  EXPECT_GT(std::fabs(parabola({2.0, 6741.88, 0.2095, 1.1e6, CavityStrain::local, 1}).unstretched_length - ref), 1e-6);
}

// The partial integral used for the displacement profile adds up to S0.
TEST(S0GaussLegendre, PiecesAddUp) {
  const ParabolaInput in{2.0, 6741.88, 0.2095, 1.1e6, CavityStrain::local, 64};
  const ParabolaResult p = parabola(in);
  const double a = parabola_unstretched_between(in, p, -1.0, -0.3);
  const double b = parabola_unstretched_between(in, p, -0.3, 1.0);
  EXPECT_NEAR((a + b) / p.unstretched_length, 1.0, kQuadTol);
}

}  // namespace
}  // namespace voidspan::analytical
