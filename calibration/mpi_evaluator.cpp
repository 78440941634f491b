#include "calibration/mpi_evaluator.h"

#include <mpi.h>

#include <stdexcept>
#include <string>

#include "calibration/eval_codec.h"

namespace voidspan::calib {
namespace {

constexpr int kTagRequest = 1;
constexpr int kTagOutcome = 2;
constexpr int kTagStop = 3;

void send_text(const std::string& s, int dest, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

// Probe first: messages have any length.
std::string receive_text(int source, int tag, MPI_Status& status) {
  MPI_Status probe;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &probe);
  int count = 0;
  MPI_Get_count(&probe, MPI_CHAR, &count);
  std::string s(static_cast<std::size_t>(count), '\0');
  MPI_Recv(s.data(), count, MPI_CHAR, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, &status);
  return s;
}

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void serve_mpi_requests(const EvalFunction& fn) {
  for (;;) {
    MPI_Status status;
    const std::string text = receive_text(0, MPI_ANY_TAG, status);
    if (status.MPI_TAG == kTagStop) return;
    WireOutcome reply;
    try {
      const auto [index, request] = decode_request(text);
      reply.index = index;
      reply.outcome = evaluate_timed(fn, request);
    } catch (const std::exception& e) {
      reply.abort = "rank " + std::to_string(world_rank()) + ": " + e.what();
    }
    send_text(encode_outcome(reply), 0, kTagOutcome);
  }
}

MpiEvaluator::MpiEvaluator(EvalFunction fn) : fn_(std::move(fn)) {
  if (world_rank() != 0) throw std::logic_error("MpiEvaluator must be created on rank 0 only");
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiEvaluator::~MpiEvaluator() { stop_workers(); }

void MpiEvaluator::stop_workers() {
  if (stopped_) return;
  stopped_ = true;
  for (int w = 1; w < size_; ++w) send_text("", w, kTagStop);
}

std::vector<EvalOutcome> MpiEvaluator::run_batch(const std::vector<EvalRequest>& requests) {
  if (stopped_) throw std::logic_error("MpiEvaluator used after stop_workers()");
  std::vector<EvalOutcome> out(requests.size());
  if (size_ == 1) {
    for (std::size_t i = 0; i < requests.size(); ++i) {
      out[i] = evaluate_timed(fn_, requests[i]);
      notify_finished(i, out[i]);
    }
    return out;
  }
  std::size_t next = 0;
  int busy = 0;
  std::string abort;
  for (int w = 1; w < size_ && next < requests.size(); ++w, ++next, ++busy)
    send_text(encode_request(next, requests[next]), w, kTagRequest);
  // After an abort no new request goes out, but the runs in flight are still
  // collected so that no worker is left with an unread reply.
  while (busy > 0) {
    MPI_Status status;
    const WireOutcome reply = decode_outcome(receive_text(MPI_ANY_SOURCE, kTagOutcome, status));
    --busy;
    if (!reply.abort.empty()) {
      if (abort.empty()) abort = reply.abort;
    } else {
      out.at(reply.index) = reply.outcome;
      notify_finished(reply.index, out[reply.index]);
    }
    if (abort.empty() && next < requests.size()) {
      send_text(encode_request(next, requests[next]), status.MPI_SOURCE, kTagRequest);
      ++next;
      ++busy;
    }
  }
  if (!abort.empty()) throw std::runtime_error("triaxial run aborted on " + abort);
  return out;
}

}  // namespace voidspan::calib
