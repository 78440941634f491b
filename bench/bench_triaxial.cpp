// The triaxial driver's speed and preparation limits (docs/triaxial.md §Performance):
//   bench_triaxial COUNT [clusters=1] [mu_g=-1: REDF target n, else compaction] [target_n] [I] [max_strain] [threads]
// prints the porosities, Love-Weber against wall stresses, phi_peak and wall time.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "calibration/triaxial_dem.h"

int main(int argc, char** argv) {
  using namespace voidspan::calib;
  auto arg = [&](int i, double def) { return argc > i ? std::atof(argv[i]) : def; };
  TriaxialProtocol p;
  p.sample.count = static_cast<std::int64_t>(arg(1, 500));
  p.sample.clusters = arg(2, 1) != 0;
  const double mu_g = arg(3, -1);
  if (mu_g >= 0) {
    p.preparation.mode = TriaxialPreparationSpec::Mode::compaction;
    p.preparation.compaction_friction = mu_g;
  }
  p.preparation.target_porosity = arg(4, 0.342);
  p.shear.inertial_number = arg(5, 1e-3);
  p.shear.max_axial_strain = arg(6, 0.08);
  p.threads = static_cast<int>(arg(7, 1));
  p.preparation.growth_steps = static_cast<std::int64_t>(arg(8, 3000));
  const MicroParameters m{arg(9, 1e6), 0.5, arg(10, 0.5)};
  const TriaxialResult r = run_triaxial(p, m, 1);
  for (const auto& n : r.notes) std::printf("%s\n", n.c_str());
  const TriaxialRow& a = r.rows.front();
  std::printf("n_prep %.4f n_cons %.4f Z %.3f Zm %.3f  s1 %.1f lw_zz %.1f  s3 %.1f lw_xx %.1f lw_yy %.1f unb %.2e\n",
              r.porosity_after_preparation, r.porosity_after_consolidation, a.coordination_raw,
              a.coordination_mechanical, a.sigma1_Pa, a.lw_sigma_zz_Pa, a.sigma3_Pa, a.lw_sigma_xx_Pa,
              a.lw_sigma_yy_Pa, a.unbalanced_force_ratio);
  const TriaxialMetrics mt = analyse_triaxial(r.history);
  std::printf("phi_peak %.2f deg at eps_a %.4f  E50 %.3g Pa  rate %.3g /s  steps %lld  wall %.1f s\n",
              mt.phi_peak * 57.29577951308232, mt.eps_a_peak, mt.E50, r.strain_rate_per_s,
              static_cast<long long>(r.steps), r.wall_time_s);
  return 0;
}
