// MPI evaluator (built when CMake finds MPI: VOIDSPAN_HAVE_MPI is then defined for
// every target linking voidspan_calibration).
//
// Rank 0 runs the calibrator, NLopt included, and is the only rank that touches the
// store; ranks 1..R-1 only execute runs. Rank 0 hands out one request at a time to
// each idle worker and files every outcome under its request index, so the outcomes,
// the store contents and therefore every optimiser decision are the same for any
// rank count R (only the wall time changes). With R = 1 rank 0 runs the batch itself.
// Use R = workers + 1: rank 0 only dispatches while a batch runs.
//
//   voidspan::calib::MpiSession mpi(argc, argv);
//   if (mpi.rank() != 0) { voidspan::calib::serve_mpi_requests(fn); return 0; }
//   voidspan::calib::MpiEvaluator evaluator(fn);   // stops the workers when destroyed
//   ... Calibrator(..., evaluator, store).run();
#pragma once

#include "calibration/evaluator.h"

namespace voidspan::calib {

/// MPI_Init_thread (FUNNELED: only the main thread calls MPI; runs may use OpenMP)
/// and MPI_Finalize.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

/// On ranks != 0: executes requests from rank 0 until it stops the workers. A run's
/// exception other than RunFailure is sent back and makes rank 0 throw.
void serve_mpi_requests(const EvalFunction& fn);

class MpiEvaluator final : public BatchEvaluator {
 public:
  /// On rank 0 of MPI_COMM_WORLD (throws std::logic_error elsewhere).
  explicit MpiEvaluator(EvalFunction fn);
  ~MpiEvaluator() override;
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;

  std::vector<EvalOutcome> run_batch(const std::vector<EvalRequest>& requests) override;
  /// Releases the workers from serve_mpi_requests; idempotent (also done on destruction).
  void stop_workers();
  int ranks() const { return size_; }

 private:
  EvalFunction fn_;
  int size_ = 1;
  bool stopped_ = false;
};

}  // namespace voidspan::calib
