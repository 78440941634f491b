// Run under mpirun with any rank count: rank 0 compares the MPI evaluator with the
// local one, run by run and over a whole calibration, and fails unless the results
// are bitwise identical (the calibration must not depend on the rank count).
#include <cstdio>
#include <vector>

#include "calibration/calibrator.h"
#include "calibration/local_evaluator.h"
#include "calibration/mpi_evaluator.h"
#include "unit/calibration/synthetic_triaxial.h"

namespace calib = voidspan::calib;

namespace {

bool same(const calib::EvalOutcome& a, const calib::EvalOutcome& b) {
  return a.ok == b.ok && a.outputs == b.outputs && a.error == b.error;
}

calib::CalibrationSummary calibrate(calib::BatchEvaluator& ev, const calib::test::SyntheticTriaxial& model) {
  std::vector<calib::ParamDef> defs = calib::default_dem_params(model.diameter_m, model.pressure_Pa);
  defs[1].fixed = 0.3;  // two fitted parameters keep the check short
  auto targets = model.targets_at(model.true_theta());
  targets.erase(targets.begin() + 1);  // phi_peak, E50, nu
  calib::CalibratorOptions opt;
  opt.budget = 60;
  opt.protocol = "mpi check";
  calib::EvalStore store;
  return calib::Calibrator(calib::ParamSpace(defs), calib::TargetSet(targets), opt, ev, store).run();
}

}  // namespace

int main(int argc, char** argv) {
  calib::MpiSession mpi(argc, argv);
  const calib::test::SyntheticTriaxial model;
  const calib::EvalFunction fn = model;
  if (mpi.rank() != 0) {
    calib::serve_mpi_requests(fn);
    return 0;
  }
  int failures = 0;
  {
    calib::MpiEvaluator remote(fn);
    calib::LocalEvaluator local(fn, 1);
    std::vector<calib::EvalRequest> batch;
    for (int k = 0; k < 11; ++k) batch.push_back({{1e5 * (1 + k), 0.1 + 0.05 * k, 0.2 + 0.03 * k}, 1000u + k});
    const auto a = remote.run_batch(batch), b = local.run_batch(batch);
    for (std::size_t k = 0; k < batch.size(); ++k) failures += !same(a[k], b[k]);

    const calib::CalibrationSummary sr = calibrate(remote, model), sl = calibrate(local, model);
    failures += sr.triaxial_runs != sl.triaxial_runs || sr.objective != sl.objective ||
                sr.history.size() != sl.history.size() || sr.status != sl.status;
    for (std::size_t p = 0; p < sr.parameters.size(); ++p) failures += sr.parameters[p].value != sl.parameters[p].value;
    for (std::size_t h = 0; h < std::min(sr.history.size(), sl.history.size()); ++h)
      failures += !(sr.history[h].means == sl.history[h].means);
    std::printf("ranks %d: %zu runs compared, calibration %s in %d runs (J = %.6g, mu = %.17g); %d mismatches\n",
                mpi.size(), batch.size(), sr.status.c_str(), sr.triaxial_runs, sr.objective,
                sr.parameters[2].value, failures);
  }  // the MPI evaluator releases the workers here
  return failures == 0 ? 0 : 1;
}
