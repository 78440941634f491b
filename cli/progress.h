// Run progress on stderr: a redrawn bar with steps/s and ETA when stderr is a
// terminal, plain periodic log lines otherwise (CI logs, pipes), so logs stay short.
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace voidspan::cli {

class Progress {
 public:
  /// `total_steps` 0 = unknown (run to an unbalanced-force criterion): no ETA then.
  Progress(std::ostream& out, bool terminal, std::int64_t total_steps);
  /// Cheap when nothing is due: call every step.
  void update(std::int64_t steps_done, double time_s, const std::string& extra = {});
  /// Ends the bar line (terminal) so later output starts on a fresh line.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  void draw(std::int64_t steps_done, double time_s, const std::string& extra, double elapsed);

  std::ostream& out_;
  bool terminal_;
  std::int64_t total_;
  Clock::time_point start_, next_, last_;
  std::int64_t next_log_step_ = 0;
  bool drawn_ = false;
};

}  // namespace voidspan::cli
