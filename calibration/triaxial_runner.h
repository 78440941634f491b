// The seam between the calibrator and the DEM triaxial test: the driver implements
// TriaxialRunner (prepare a sample from the seed, shear it, return the history);
// make_triaxial_evaluation turns it into the EvalFunction every evaluator runs.
// Nothing here depends on the engine, so the calibrator is tested without it.
#pragma once

#include <cstdint>

#include "calibration/evaluator.h"
#include "calibration/param_space.h"
#include "calibration/triaxial_analysis.h"

namespace voidspan::calib {

/// Contact micro-parameters of one run (SI).
struct MicroParameters {
  double k_n = 0.0;         ///< normal stiffness [N/m]
  double kt_over_kn = 0.0;  ///< tangential / normal stiffness [-]
  double mu = 0.0;          ///< friction coefficient during shear [-]
};

class TriaxialRunner {
 public:
  virtual ~TriaxialRunner() = default;
  /// One drained triaxial test: sample from `seed` (same seed, same packing), brought
  /// to the protocol's porosity and confinement, then sheared; returns the shear
  /// history in the conventions of triaxial_analysis.h. Called concurrently from
  /// several threads (each call builds its own simulation) and deterministic in
  /// (params, seed). Throw RunFailure for a failed run (diverged, porosity missed).
  virtual TriaxialHistory run(const MicroParameters& params, std::uint64_t seed) const = 0;
};

/// EvalFunction over `runner` (which must outlive it): theta_physical is read by the
/// canonical names k_n, kt_over_kn and mu of `space` (all three must exist, fitted or
/// fixed), the history is analysed with `analysis`, and an unusable history counts as
/// a failed run.
EvalFunction make_triaxial_evaluation(const ParamSpace& space, const TriaxialRunner& runner,
                                      TriaxialAnalysisOptions analysis = {});

}  // namespace voidspan::calib
