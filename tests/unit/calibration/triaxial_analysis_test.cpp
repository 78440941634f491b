// Triaxial post-processing on synthetic curves with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "calibration/errors.h"
#include "calibration/triaxial_analysis.h"
#include "unit/calibration/synthetic_triaxial.h"

namespace voidspan::calib {
namespace {

using test::deg;

constexpr double kSigma3 = 10e3;
// Pure round-off after a few dozen operations on O(1) values.
constexpr double kRoundoff = 1e-10;
// A least-squares parabola over +-0.5 % strain on the smooth peak 2x/(1+x^2) (peak at
// 3 % strain, so H = h/eps_p = 1/6): the t^3 and t^4 terms of the curve bias the
// vertex value by O(H^4) = 8e-4 times coefficients below 1/4 (relative, on q), and
// its position by O(H^2) of eps_p. In angle that is ~5e-5 rad (0.003 deg).
constexpr double kPeakValueRel = 2e-4;
constexpr double kPeakAngleTol = 5e-5;
constexpr double kPeakStrainTol = 4e-4;
// E50 from linear interpolation between samples 1e-4 apart: O(d eps^2 q''/q') relative.
constexpr double kSecantTol = 1e-4;

/// History on a uniform grid from q(eps) and eps_v(eps), sigma3 constant.
TriaxialHistory make_history(double eps_max, double step, const std::function<double(double)>& q,
                             const std::function<double(double)>& eps_v) {
  TriaxialHistory h;
  for (double e = 0.0; e <= eps_max + 1e-12; e += step) {
    h.eps_a.push_back(e);
    h.eps_v.push_back(eps_v(e));
    h.sigma3.push_back(kSigma3);
    h.sigma1.push_back(kSigma3 + q(e));
  }
  return h;
}

/// q for a mobilised angle phi at constant sigma3: sigma1 = sigma3 (1 + sin)/(1 - sin).
double q_for(double phi) { return kSigma3 * (1.0 + std::sin(phi)) / (1.0 - std::sin(phi)) - kSigma3; }

struct PeakCurve {
  double eps_p = 0.03;
  double q_p = q_for(deg(44.0));
  double a = 0.3, b = 8.0;  // eps_v = a eps - b eps^2: contraction, then dilation
  double q(double e) const {
    const double x = e / eps_p;
    return q_p * 2.0 * x / (1.0 + x * x);
  }
  double eps_v(double e) const { return a * e - b * e * e; }
  TriaxialHistory history() const {
    return make_history(0.2, 1e-4, [this](double e) { return q(e); }, [this](double e) { return eps_v(e); });
  }
};

TEST(TriaxialAnalysis, PeakSecantModulusAndDilatancyOfAKnownCurve) {
  const PeakCurve c;
  const TriaxialMetrics m = analyse_triaxial(c.history());
  EXPECT_NEAR(m.phi_peak, deg(44.0), kPeakAngleTol);
  EXPECT_NEAR(m.eps_a_peak, c.eps_p, kPeakStrainTol);
  EXPECT_FALSE(m.peak_at_end);
  EXPECT_NEAR(m.q_peak / c.q_p, 1.0, kPeakValueRel);
  // q = q_p / 2 at x = 2 - sqrt(3).
  const double eps50 = (2.0 - std::sqrt(3.0)) * c.eps_p;
  EXPECT_NEAR(m.eps_a_50 / eps50, 1.0, kSecantTol);
  EXPECT_NEAR(m.E50 / (0.5 * c.q_p / eps50), 1.0, kSecantTol);
  // eps_v is a parabola: its fitted derivative at the reported peak is exact, and
  // sin psi = -d / (2 - d) (Vermeer & de Borst 1984, compression positive).
  const double d = c.a - 2.0 * c.b * m.eps_a_peak;
  EXPECT_NEAR(m.dilatancy_rate_peak, d, kRoundoff);
  EXPECT_NEAR(m.psi_peak, std::asin(-d / (2.0 - d)), kRoundoff);
  EXPECT_GT(m.psi_peak, 0.0);  // dilating at the peak
}

TEST(TriaxialAnalysis, LinearElasticStartGivesYoungsModulusAndPoissonRatio) {
  const double E = 20e6, nu = 0.27, q_p = q_for(deg(40.0));
  const double q1 = 0.4 * q_p, e1 = q1 / E, e_p = 0.02;  // linear up to 40 % of the peak
  auto q = [&](double e) {
    if (e <= e1) return E * e;
    const double s = (e - e1) / (e_p - e1);
    return q1 + (q_p - q1) * 2.0 * s / (1.0 + s * s);
  };
  // Drained, constant sigma3: eps_r = -nu eps_a, so eps_v = (1 - 2 nu) eps_a.
  auto ev = [&](double e) { return e <= e1 ? (1.0 - 2.0 * nu) * e : (1.0 - 2.0 * nu) * e1 - 0.2 * (e - e1); };
  const TriaxialHistory h = make_history(0.1, 2e-5, q, ev);
  const TriaxialMetrics m = analyse_triaxial(h);  // initial_fraction 0.3 < 0.4
  EXPECT_GE(m.initial_samples, 3u);
  EXPECT_NEAR(m.E_initial / E, 1.0, kRoundoff);
  EXPECT_NEAR(m.nu, nu, kRoundoff);
  // Half the peak lies beyond the linear part; E50 is the secant there, below E.
  EXPECT_LT(m.E50, E);
}

TEST(TriaxialAnalysis, ResidualAngleIsTheStrainWeightedMeanOverTheWindow) {
  // phi linear in eps on an uneven grid: the piecewise-linear mean and standard
  // deviation are exact, and the sample mean (biased to the dense end) is not.
  const double phi0 = deg(33.0), slope = deg(10.0);
  TriaxialHistory h;
  for (int k = 0; k <= 400; ++k) {
    const double e = 0.3 * std::pow(k / 400.0, 1.5);
    const double phi = phi0 + slope * (e - 0.27);
    h.eps_a.push_back(e);
    h.eps_v.push_back(0.0);
    h.sigma3.push_back(kSigma3);
    h.sigma1.push_back(kSigma3 + q_for(phi));
  }
  const TriaxialMetrics m = analyse_triaxial(h);  // default window: last 20 % = [0.24, 0.30]
  EXPECT_NEAR(m.residual_lo, 0.24, kRoundoff);
  EXPECT_NEAR(m.phi_residual, phi0, kRoundoff);
  EXPECT_NEAR(m.phi_residual_std, slope * 0.06 / std::sqrt(12.0), kRoundoff);

  TriaxialAnalysisOptions opt;
  opt.residual_window = std::pair{0.1, 0.2};
  const TriaxialMetrics w = analyse_triaxial(h, opt);
  EXPECT_NEAR(w.phi_residual, phi0 + slope * (0.15 - 0.27), kRoundoff);
  opt.residual_window = std::pair{0.25, 0.35};  // past the end of the test
  EXPECT_EQ(to_outputs(analyse_triaxial(h, opt)).count("phi_residual"), 0u);
}

TEST(TriaxialAnalysis, RobustPeakIgnoresANoiseSpike) {
  PeakCurve c;
  TriaxialHistory h = c.history();
  for (std::size_t k = 0; k < h.eps_a.size(); ++k) {
    // +-0.15 deg of sample-to-sample noise, and one +3 deg spike at 8 % strain.
    const double phi = mobilised_friction(h.sigma1[k], h.sigma3[k]) +
                       deg(0.15) * test::SyntheticTriaxial::normal(k) + (k == 800 ? deg(3.0) : 0.0);
    h.sigma1[k] = kSigma3 + q_for(phi);
  }
  const TriaxialMetrics m = analyse_triaxial(h);
  // The window averages ~100 samples: the peak is known to ~0.15/sqrt(100) deg.
  EXPECT_NEAR(m.phi_peak, deg(44.0), deg(0.1));
  EXPECT_NEAR(m.eps_a_peak, c.eps_p, 0.003);
}

TEST(TriaxialAnalysis, TestEndingBeforeThePeakHasNoPeakOutput) {
  const TriaxialHistory h = make_history(0.05, 1e-4, [](double e) { return 5e4 * e / (0.01 + e); },
                                         [](double e) { return 0.2 * e; });
  const TriaxialMetrics m = analyse_triaxial(h);
  EXPECT_TRUE(m.peak_at_end);
  const auto out = to_outputs(m);
  EXPECT_EQ(out.count("phi_peak"), 0u);
  EXPECT_EQ(out.count("E50"), 1u);
}

TEST(TriaxialAnalysis, PeakPassedAfterASustainedDrop) {
  const PeakCurve c;
  const PeakStopRule rule{0.05, 0.02};
  // q <= 0.95 q_p first at x = (1 + sqrt(1 - 0.95^2)) / 0.95, then 2 % of strain more.
  const double x95 = (1.0 + std::sqrt(1.0 - 0.95 * 0.95)) / 0.95;
  const double expected = x95 * c.eps_p + rule.sustain_strain;
  PeakPassedMonitor mon(rule);
  double stopped_at = -1.0;
  for (double e = 0.0; e <= 0.2; e += 1e-4)
    if (mon.update(e, c.q(e))) {
      stopped_at = e;
      break;
    }
  EXPECT_NEAR(stopped_at, expected, 2e-4);  // within two samples
  EXPECT_NEAR(mon.q_max() / c.q_p, 1.0, 1e-6);
  EXPECT_TRUE(peak_clearly_passed(c.history(), rule));

  // A dip that recovers before the sustain strain does not stop the test.
  PeakPassedMonitor dip(rule);
  bool passed = false;
  for (double e = 0.0; e <= 0.1; e += 1e-3) passed |= dip.update(e, (e > 0.05 && e < 0.06) ? 0.5 : 1.0);
  EXPECT_FALSE(passed);
}

TEST(TriaxialAnalysis, BadHistoriesAndOptionsNameTheField) {
  TriaxialHistory h = PeakCurve{}.history();
  h.eps_a[3] = h.eps_a[2];
  try {
    analyse_triaxial(h);
    FAIL() << "accepted a non-increasing strain";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("history.eps_a[3]"), std::string::npos) << e.what();
  }
  TriaxialAnalysisOptions opt;
  opt.initial_fraction = 1.5;
  try {
    analyse_triaxial(PeakCurve{}.history(), opt);
    FAIL() << "accepted initial_fraction 1.5";
  } catch (const CalibInputError& e) {
    EXPECT_EQ(e.field(), "analysis.initial_fraction");
  }
}

}  // namespace
}  // namespace voidspan::calib
