// Pull-out with progressive mobilisation through the engine (fem-dem §4.4, its "DEM-free
// coupling version"): a strip L = 1 m between two rows of fixed spheres pressed into it
// with a known normal force, pulled at one end at a constant speed. The reference is the
// project's own anchorage model (analytical/anchorage.h, Briançon-Villard: two-face
// friction mobilised linearly up to U0), which is the continuum limit of the discrete
// contacts here: each contact is an elastic-perfectly-plastic spring k_t capped at
// mu F_n, so U0 = mu F_n / k_t, tau_max = 2 mu F_n / (s b) and k = tau_max / U0.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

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
constexpr double kSafety = 0.5;        // of the sheet's damped limit (the spheres are fixed)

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

/// One family along x by default: with y fixed the strip is then a pair of bars (its two
/// rows of nodes), which a contact on the mid-line loads equally.
/// dt_s 0: the build chooses the step.
Json pull_out_scene(double dt_s, const Json& fibres = Json::array({{{"count", 1}, {"stiffness_N_per_m", kJ}}})) {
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
      {"fibres", fibres},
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
  Json j = sheet_scene(sheet, dt_s > 0.0 ? Json{{"dt_s", dt_s}} : Json{{"safety_factor", kSafety}}, kAlpha, 1);
  j["sources"] = Json::array({{{"kind", "list"}, {"mobility", "fixed"}, {"items", items}}});
  return j;
}

/// Pull force per width: the reactions of the pulled nodes, f_int - f (they do not accelerate).
double pull_force(const dem::Simulation& sim) {
  const dem::SheetStore& st = sim.state().sheets->store;
  double p = 0.0;
  for (std::size_t i = 0; i < st.node_count(); ++i)
    if (st.x_ref[i] > kLength - 1e-9) p += st.fint_x[i] - st.fx[i];
  return p / kWidth;
}

/// The step the build chooses: every sphere is fixed, so the sheets' limits set it
/// (safety x the damped membrane limit).
double pull_out_dt() {
  const dem::Simulation sim = build(pull_out_scene(0.0));
  const double dt = dem::time_step_s(sim);
  EXPECT_DOUBLE_EQ(dt, kSafety * dem::sheets(sim).sheet_dt_limit_s);
  return dt;
}

TEST(SheetEnginePullOut, ProgressiveMobilisationAgainstTheAnchorageModel) {
  const double dt = pull_out_dt();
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

// A fibre break through the engine (the sheet part's own tests, tests/validation/sheet/
// fibre_break_test.cpp, break a sheet alone): the pulled strip of the test above with a
// strain at break of 3 %, reached at the pulled end at U ~ 9 mm (P = J 0.03 = 30 kN/m,
// below the 58 kN/m capacity). The end column breaks, the run logs it (the break list of
// the output and a run warning), the broken fibres carry nothing while their nodes keep
// moving apart, and the coupled ledger books the released energy and still closes.
TEST(SheetEngineBreak, PulledStripBreaksAtItsEndAndTheLedgerCloses) {
  constexpr double kBreakStrain = 0.03;
  const double dt = pull_out_dt();
  // Eight families (plane strain J along x, as the pull-out): a single family along x
  // gives the two rows no shear coupling, so once one row broke the other would shear
  // against it under the contacts (a zero-energy mode, u_x = f(y)) instead of loading.
  Json j = pull_out_scene(dt, Json::array({{{"count", 8}, {"stiffness_N_per_m", kJ}, {"strain_at_break", kBreakStrain}}}));
  const std::int64_t steps = std::llround(0.02 / (kPullSpeed * dt));  // to U = 20 mm
  j["run"] = {{"steps", steps}};
  dem::Simulation sim = build(j);
  const dem::RunSummary run = dem::run(sim, read_scene(j).def.run);
  const dem::SheetOutput o = dem::sheets(sim);
  const dem::SheetStore& st = sim.state().sheets->store;

  // Where and when: families of the two triangles of the last cell, each once, at
  // t = step dt, with the strain past the threshold. Per family, strain and tension are
  // the family's own: J_f = J / (3N/8) = J/3 (docs/sheet.md). Once the 0 deg family of
  // an element has gone the others take its share and follow within a few steps; the
  // 90 deg family (family 4) is not stretched (y fixed) and never breaks.
  ASSERT_FALSE(o.breaks.empty());
  EXPECT_LE(o.breaks.size(), 14u);
  EXPECT_EQ(o.breaks[0].family, 0);
  double released = 0.0;
  std::vector<int> seen;
  for (std::size_t k = 0; k < o.breaks.size(); ++k) {
    const dem::SheetBreakRecord& b = o.breaks[k];
    EXPECT_EQ(b.sheet, 0);
    EXPECT_NE(b.family, 4);
    for (int v : o.triangles[static_cast<std::size_t>(b.element)])
      EXPECT_GT(st.x_ref[static_cast<std::size_t>(v)], kLength - kLength / kElements - 1e-9) << "element " << b.element;
    const int key = 8 * b.element + b.family;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), key), 0) << "broke twice";
    seen.push_back(key);
    EXPECT_NEAR(b.time_s, static_cast<double>(b.step) * dt, 1e-12 * b.time_s);
    EXPECT_GT(b.strain, kBreakStrain);
    EXPECT_LT(b.strain, kBreakStrain * 1.1);
    EXPECT_NEAR(b.tension_N_per_m, kJ / 3 * b.strain, 1e-9 * kJ * b.strain);
    const std::string expected = "fibre family " + std::to_string(b.family) + " of element " +
                                 std::to_string(b.element) + " broke at step " + std::to_string(b.step);
    bool warned = false;
    for (const std::string& w : run.warnings) warned = warned || w.find(expected) != std::string::npos;
    EXPECT_TRUE(warned) << expected;
    released += st.breaks[k].energy_J;
    std::printf("[ break ] element %d family %d at step %lld (t = %.6f s, U = %.2f mm), strain %.5f, T %.1f N/m, "
                "released %.4f J\n",
                b.element, b.family, static_cast<long long>(b.step), b.time_s, kPullSpeed * b.time_s * 1e3, b.strain,
                b.tension_N_per_m, st.breaks[k].energy_J);
  }
  // The broken fibres carry nothing, though their nodes went on moving apart.
  for (const dem::SheetBreakRecord& b : o.breaks) {
    const std::size_t e = static_cast<std::size_t>(b.element) * o.families + static_cast<std::size_t>(b.family);
    EXPECT_EQ(o.broken[e], 1);
    EXPECT_EQ(o.tension_N_per_m[e], 0.0);
    EXPECT_GT(o.strain[e], kBreakStrain);
  }
  // The pulled nodes now feel only the friction of the spheres over the torn-off end
  // (the last pair, at x = 0.975 m, 2 mu F_n), instead of ~30 kN/m before.
  EXPECT_LE(pull_force(sim), 2.0 * mu() * normal_force() / kWidth * (1 + 1e-9));

  // Ledger: the released energy is booked with the sheet's dissipation, and the balance
  // closes. The contacts start pressed in (U_n = 1 mm); the ledger takes the sheet's
  // contacts to start unloaded (no initial term), so their constant normal energy
  // 2 n k_n U_n^2 / 2 is added back here.
  const dem::EnergyLedger e = run.energies;
  EXPECT_NEAR(st.ledger.broken_J, released, 1e-12 * released);
  EXPECT_GT(released, 0.0);
  EXPECT_GE(e.sheet_dissipation, released);
  const double initial_contacts = 2.0 * kPairs * 0.5 * normal_force() * kOverlap;
  const double residual = e.residual() + initial_contacts;
  const double moved = e.work_sheet_loads;
  std::printf("[ break ] supports' work %.4f J, sheet K %.2e, E_el %.4f, D %.4f (broken %.4f), contact E %.4f, "
              "friction %.4f J; residual %.2e of the work\n",
              e.work_sheet_loads, e.sheet_kinetic, e.sheet_elastic, e.sheet_dissipation, released,
              e.sheet_contact_elastic, e.sheet_contact_friction, residual / moved);
  // Measured 1.25e-3 (4.1e-4 at dt/2). The released energy is ~27 % of the work, so a
  // ledger that missed it fails; booking A0 W(lambda^n) at x^n instead of x^{n-1/2} gave
  // -8.2e-3 (first order, -4.0e-3 at dt/2) and fails too.
  EXPECT_LT(std::fabs(residual) / moved, 5e-3);
  EXPECT_GT(released / moved, 0.1);
}

}  // namespace
}  // namespace voidspan::test
