// Pull-out with progressive mobilisation through the engine (fem-dem §4.4, its "DEM-free
// coupling version"): a strip L = 1 m between two rows of fixed spheres pressed into it
// with a known normal force, pulled at one end at a constant speed. The reference is the
// project's own anchorage model (analytical/anchorage.h, Briançon-Villard: two-face
// friction mobilised linearly up to U0), which is the continuum limit of the discrete
// contacts here: each contact is an elastic-perfectly-plastic spring k_t capped at
// mu F_n, so U0 = mu F_n / k_t, tau_max = 2 mu F_n / (s b) and k = tau_max / U0.
#include <cmath>
#include <cstdio>

#include "analytical/anchorage.h"
#include "validation/sheet_engine/sheet_engine_helpers.h"

namespace voidspan::test {
namespace {

constexpr double kLength = 1.0;        // L [m]
constexpr double kWidth = 0.05;        // b [m], one element across
constexpr int kElements = 20;          // h = 0.05 m along the strip
constexpr double kJ = 1e6;             // J [N/m] (§4.4's example)
constexpr double kThickness = 0.005;   // e [m]
constexpr double kRadius = 0.02;       // sphere radius [m]
constexpr int kPairs = 20;             // one pair (above + below) per s = 0.05 m
constexpr double kSpacing = kLength / kPairs;
constexpr double kOverlap = 1e-3;      // U_n of every contact [m]
constexpr double kEni = 1e8;           // -> F_n = E_ni pi R^2 U_n = 125.7 N, sigma_n = 50.3 kPa
constexpr double kU0 = 0.005;          // slip displacement mu F_n / k_t [m] (the model's default)
constexpr double kDelta = 30.0;        // friction angle of both faces [deg]
constexpr double kPullSpeed = 0.2;     // [m/s]
constexpr double kAlpha = 0.7;     // Cundall damping of a quasi-static pull (0 and 0.2 give the same to 0.3 %)
constexpr double kPi = 3.14159265358979323846;

// Tolerances. The discrete contacts against the continuum model: lambda s = 0.17, an
// O((lambda s)^2 / 12) = 0.3 % difference; the sheet point under a sphere is Eulerian
// (the spring integrates the velocity of whichever material passes under it), a
// difference of order strain x slip. Measured: P 0.3-1.1 % below the model at every U,
// the plateau within 0.15 %, the mobilisation within 0.005 of mu F_n.
constexpr double kForceTolerance = 0.02;     // P(U) against the model, relative
constexpr double kCapacityTolerance = 0.01;  // the plateau against 2 sigma_n tan(delta) L
constexpr double kProfileTolerance = 0.02;   // |F_t| / (mu F_n) per contact, absolute

double normal_force() { return kEni * kPi * kRadius * kRadius * kOverlap; }
double mu() { return std::tan(kDelta * kPi / 180.0); }
double tangential_stiffness() { return mu() * normal_force() / kU0; }

analytical::AnchorageParams model() {
  analytical::AnchorageParams a;
  a.stiffness_N_per_m = kJ;
  a.tau_max_Pa = 2.0 * mu() * normal_force() / (kSpacing * kWidth);
  a.mobilisation_m = kU0;
  a.length_m = kLength;
  return a;
}

/// The model's edge tension for an edge displacement U (bisection on T_A; at or past
/// the capacity's displacement, the capacity).
double model_tension(double U) {
  const analytical::AnchorageParams a = model();
  const double cap = a.tau_max_Pa * kLength;
  if (analytical::anchorage_response(a, cap * (1.0 - 1e-12)).U <= U) return cap;
  double lo = 0.0, hi = cap;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (analytical::anchorage_response(a, mid).U < U ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Json pull_out_scene(double dt_s) {
  Json items = Json::array();
  const double z = kRadius + 0.5 * kThickness - kOverlap;
  for (int j = 0; j < kPairs; ++j) {
    // On the mid-line: in any triangle of the one-element-wide strip the weights on its
    // y = b nodes sum to y/b, so both rows of nodes take half of every contact (off the
    // mid-line the rows, which a single family along x does not couple, would share the
    // load unequally). Each sphere starts over a cell's diagonal (an edge contact) and
    // crosses faces, diagonals and element borders as the strip slides under it.
    const double x = (j + 0.5) * kSpacing;
    for (double side : {1.0, -1.0}) items.push_back({{"position_m", {x, 0.5 * kWidth, side * z}}, {"diameter_m", 2 * kRadius}});
  }
  const double E_ti = tangential_stiffness() / (kPi * kRadius * kRadius);
  Json sheet = {
      {"name", "strip"},
      {"mesh", {{"kind", "rectangle"}, {"size_m", {kLength, kWidth}}, {"counts", {kElements, 1}}}},
      {"fibres", Json::array({{{"count", 1}, {"stiffness_N_per_m", kJ}}})},
      {"areal_mass_kg_per_m2", 0.5},
      {"thickness_m", kThickness},
      {"initial_overlap_tolerance_m", 2 * kOverlap},
      // The strip slides in x only (it lies between the rows; the rows press it equally).
      {"supports", Json::array({{{"nodes", "all"}, {"dofs", {"y", "z"}}},
                                {{"nodes", "edge"},
                                 {"edge", "xmax"},
                                 {"motion", "prescribed"},
                                 {"velocity_m_per_s", {kPullSpeed, 0, 0}}}})},
      {"interface",
       {{"upper_friction_angle_deg", kDelta},
        {"lower_friction_angle_deg", kDelta},
        {"E_ni_N_per_m3", kEni},
        {"E_ti_N_per_m3", E_ti}}}};
  return Json{{"kind", "scene"},
              {"materials", Json::array({{{"name", "m"},
                                          {"density_kg_per_m3", 2000},
                                          {"normal_stiffness_N_per_m", 1e5},
                                          {"tangential_stiffness_N_per_m", 5e4},
                                          {"friction_coefficient", 0.5}}})},
              {"sources", Json::array({{{"kind", "list"}, {"mobility", "fixed"}, {"items", items}}})},
              {"sheets", Json::array({sheet})},
              {"gravity_m_per_s2", {0, 0, 0}},
              {"time_step", {{"dt_s", dt_s}}},
              {"damping", {{"local_alpha", kAlpha}}},
              {"run", {{"steps", 1}}}};
}

/// Pull force per width: the reactions of the pulled nodes, f_int - f (they do not accelerate).
double pull_force(const dem::Simulation& sim) {
  const dem::SheetStore& st = sim.state().sheets->store;
  double p = 0.0;
  for (std::size_t i = 0; i < st.node_count(); ++i)
    if (st.x_ref[i] > kLength - 1e-9) p += st.fint_x[i] - st.fx[i];
  return p / kWidth;
}

TEST(SheetEnginePullOut, ProgressiveMobilisationAgainstTheAnchorageModel) {
  // Every sphere is fixed, so the step must be given: half the sheet's damped limit.
  const double limit = dem::sheets(build(pull_out_scene(1e-9))).sheet_dt_limit_s;
  const double dt = 0.5 * limit;
  Json j = pull_out_scene(dt);
  dem::Simulation sim = build(j);
  const analytical::AnchorageParams a = model();
  const double cap = a.tau_max_Pa * kLength;
  std::printf("[ pull-out ] F_n %.2f N, mu F_n %.2f N, k_t %.0f N/m, tau_max %.0f Pa, capacity %.1f N/m, dt %.3e s\n",
              normal_force(), mu() * normal_force(), tangential_stiffness(), a.tau_max_Pa, cap, dt);
  const std::int64_t steps_per_mm = std::llround(1e-3 / (kPullSpeed * dt));
  std::int64_t done = 0;
  auto advance_to = [&](double U) {
    const std::int64_t target = std::llround(U * 1e3) * steps_per_mm;
    Json r = j;
    r["run"] = {{"steps", target - done}};
    dem::run(sim, read_scene(r).def.run);
    done = target;
  };

  for (double U : {0.002, 0.005, 0.010, 0.020, 0.030}) {
    advance_to(U);
    const double u = kPullSpeed * dt * static_cast<double>(done);
    const double p = pull_force(sim), ref = model_tension(u);
    std::printf("[ pull-out ] U = %5.1f mm: P = %8.1f N/m, model %8.1f N/m (%+.2f %%)\n", u * 1e3, p, ref,
                100 * (p / ref - 1));
    EXPECT_LT(std::fabs(p / ref - 1.0), kForceTolerance) << "U = " << u;

    if (U == 0.010) {
      // Progressive mobilisation: each contact's tangential force against the model's
      // mobilisation tau(u(X))/tau_max at its Lagrangian distance X from the pulled end.
      const analytical::AnchorageResult r = analytical::anchorage_response(a, ref);
      const dem::SimulationState& s = sim.state();
      const dem::SheetContactStore& c = s.sheets->slots;
      ASSERT_EQ(c.size(), 2u * kPairs);
      int sliding = 0;
      double worst = 0.0;
      for (std::size_t k = 0; k < c.size(); ++k) {
        const double xc = s.p.x[c.sphere[k]];
        double X = kLength - xc;  // X = L - x + u(X): the material point under the sphere
        for (int it = 0; it < 5; ++it) X = kLength - xc + analytical::anchorage_state_at(a, r, X).u;
        const double mob = std::min(analytical::anchorage_state_at(a, r, X).u / kU0, 1.0);
        const double ft = std::sqrt(c.ftx[k] * c.ftx[k] + c.fty[k] * c.fty[k] + c.ftz[k] * c.ftz[k]);
        worst = std::max(worst, std::fabs(ft / (mu() * normal_force()) - mob));
        EXPECT_NEAR(ft / (mu() * normal_force()), mob, kProfileTolerance) << "contact at x = " << xc;
        sliding += c.sliding[k];
      }
      // The slip front: the sliding contacts are those within the plastic length s_p.
      const double expected = 2.0 * r.plastic_length / kSpacing;
      std::printf("[ pull-out ] U = 10 mm: %d sliding contacts, model s_p = %.3f m (%.1f contacts); worst "
                  "mobilisation error %.3f\n",
                  sliding, r.plastic_length, expected, worst);
      EXPECT_LE(std::fabs(sliding - expected), 2.0);
      EXPECT_GT(sliding, 0);
      EXPECT_LT(sliding, 2 * kPairs);
    }
  }
  // Past the capacity's displacement the whole strip slides at 2 sigma_n tan(delta) L.
  advance_to(0.045);
  const double p = pull_force(sim);
  std::printf("[ pull-out ] U = 45 mm: P = %.1f N/m, capacity %.1f N/m (%+.2f %%), %lld steps\n", p, cap,
              100 * (p / cap - 1), static_cast<long long>(done));
  EXPECT_LT(std::fabs(p / cap - 1.0), kCapacityTolerance);
  std::size_t sliding = 0;
  for (std::uint8_t f : sim.state().sheets->slots.sliding) sliding += f;
  EXPECT_EQ(sliding, 2u * kPairs);
}

}  // namespace
}  // namespace voidspan::test
