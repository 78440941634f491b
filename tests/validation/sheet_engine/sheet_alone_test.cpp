// A scene of a sheet and no particle through the engine and the scene reader: the
// fem-dem §4.2 strip over a gap under a follower pressure must give the closed form
// (tests/validation/sheet/strip_case.h) as the sheet part alone does.
#include <cmath>

#include "validation/sheet_engine/strip_sheet.h"

namespace voidspan::test {
namespace {

// The sheet part's own test holds sag, tension and strain to 1 % of the closed form at
// 40 elements (the discretisation error, docs/sheet.md); the engine must do as well.
constexpr double kTolerance = 0.01;

Json strip_scene(std::int64_t steps) {
  return sheet_scene(strip_sheet(), {{"safety_factor", dem::test::kStripSafety}}, dem::test::kStripDamping, steps);
}

TEST(SheetEngine, SheetWithoutParticlesGivesTheStripClosedForm) {
  using namespace dem::test;
  const Json j = strip_scene(20000);
  dem::Simulation sim = build(j);
  EXPECT_EQ(sim.state().p.size(), 0u);
  const dem::RunDef run = read_scene(j).def.run;
  double sag = 0.0, previous = -1.0;
  // Relax in chunks until the mid-span sag stops changing (the sheet part's own test
  // stops on the unbalanced force; the engine's ratio counts particles only).
  for (int chunk = 0; chunk < 100 && std::fabs(sag - previous) > 1e-9 * std::fabs(sag) + 1e-15; ++chunk) {
    previous = sag;
    dem::run(sim, run);
    const dem::SheetOutput o = dem::sheets(sim);
    double zsum = 0.0;
    int nz = 0;
    for (std::size_t i = 0; i < o.position.size(); ++i)
      if (std::fabs(o.position[i][0] - o.displacement[i][0] - kStripSpan / 2) < 1e-9) zsum += o.position[i][2], ++nz;
    sag = -zsum / nz;
  }
  const StripSolution cf = strip_closed_form(kStripSpan, kStripPressure, kStripStiffness);
  const dem::SheetOutput o = dem::sheets(sim);
  double t = 0.0;
  for (std::size_t e = 0; e < o.triangles.size(); ++e) t += o.tension_N_per_m[e] / o.triangles.size();
  std::printf("[ sheet engine ] strip: sag %.5f m (closed form %.5f), tension %.1f N/m (%.1f), %lld steps\n", sag,
              cf.sag_m, t, cf.tension_N_per_m, static_cast<long long>(dem::step_count(sim)));
  EXPECT_LT(std::fabs(sag / cf.sag_m - 1.0), kTolerance);
  EXPECT_LT(std::fabs(t / cf.tension_N_per_m - 1.0), kTolerance);
  // The sheet set the step: safety x its damped limit.
  EXPECT_DOUBLE_EQ(dem::time_step_s(sim), kStripSafety * o.sheet_dt_limit_s);
}

}  // namespace
}  // namespace voidspan::test
