#include "calibration/triaxial_runner.h"

#include <stdexcept>

#include "calibration/errors.h"

namespace voidspan::calib {

EvalFunction make_triaxial_evaluation(const ParamSpace& space, const TriaxialRunner& runner,
                                      TriaxialAnalysisOptions analysis) {
  validate_options(analysis);
  const std::size_t i_kn = space.index(kNormalStiffness);
  const std::size_t i_ratio = space.index(kStiffnessRatio);
  const std::size_t i_mu = space.index(kFriction);
  return [&runner, analysis, i_kn, i_ratio, i_mu](const EvalRequest& r) {
    const MicroParameters p{r.theta_physical.at(i_kn), r.theta_physical.at(i_ratio), r.theta_physical.at(i_mu)};
    const TriaxialHistory h = runner.run(p, r.seed);
    EvalOutcome out;
    try {
      out.outputs = to_outputs(analyse_triaxial(h, analysis));
    } catch (const std::invalid_argument& e) {
      throw RunFailure(std::string("unusable triaxial history: ") + e.what());
    }
    out.ok = true;
    return out;
  };
}

}  // namespace voidspan::calib
