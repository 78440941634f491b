#include "progress.h"

#include <algorithm>
#include <cstdio>

namespace voidspan::cli {

namespace {
// Terminal redraws 5 times a second; logs every tenth of the run (at most one line per
// 2 s) and at least every 30 s.
constexpr auto kRedrawPeriod = std::chrono::milliseconds(200);
constexpr auto kLogPeriod = std::chrono::seconds(30);
constexpr auto kMinLogGap = std::chrono::seconds(2);
constexpr std::size_t kBarWidth = 30;

std::string clock_text(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}
}  // namespace

Progress::Progress(std::ostream& out, bool terminal, std::int64_t total_steps)
    : out_(out), terminal_(terminal), total_(total_steps), start_(Clock::now()), next_(start_), last_(start_) {
  next_log_step_ = total_ > 0 ? std::max<std::int64_t>(1, total_ / 10) : 0;
  if (!terminal_) next_ = start_ + kLogPeriod;
}

void Progress::update(std::int64_t steps_done, double time_s, const std::string& extra) {
  // Reading the clock costs ~20 ns: only every 16th step, so tiny scenes do not pay for it.
  const bool step_due = !terminal_ && total_ > 0 && steps_done >= next_log_step_;
  if (!step_due && (steps_done & 15) != 0) return;
  while (step_due && next_log_step_ <= steps_done) next_log_step_ += std::max<std::int64_t>(1, total_ / 10);
  const auto now = Clock::now();
  // A log line per tenth of the run, but none closer than kMinLogGap: short runs stay quiet.
  const bool log_due = step_due && now - last_ >= kMinLogGap;
  if (!log_due && now < next_) return;
  last_ = now;
  next_ = now + (terminal_ ? Clock::duration(kRedrawPeriod) : Clock::duration(kLogPeriod));
  draw(steps_done, time_s, extra, std::chrono::duration<double>(now - start_).count());
}

void Progress::draw(std::int64_t done, double time_s, const std::string& extra, double elapsed) {
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  char stats[160];
  // Without a planned total (staged runs) only the step count: "step N", not "step N0".
  if (total_ > 0)
    std::snprintf(stats, sizeof stats, "step %lld/%lld  t = %.4g s  %.0f steps/s", static_cast<long long>(done),
                  static_cast<long long>(total_), time_s, rate);
  else
    std::snprintf(stats, sizeof stats, "step %lld  t = %.4g s  %.0f steps/s", static_cast<long long>(done), time_s, rate);
  std::string eta;
  if (total_ > 0 && rate > 0) eta = clock_text(static_cast<double>(total_ - done) / rate).insert(0, "  ETA ");
  if (!terminal_) {
    out_ << "voidspan: " << stats << eta;
    if (!extra.empty()) out_ << "  " << extra;
    out_ << '\n' << std::flush;
    return;
  }
  out_ << "\r\033[K";
  if (total_ > 0) {
    const auto filled = static_cast<std::size_t>(
        kBarWidth * std::min(1.0, static_cast<double>(done) / static_cast<double>(total_)));
    out_ << '[' << std::string(filled, '#') << std::string(kBarWidth - filled, ' ') << "] ";
  }
  out_ << stats << eta;
  if (!extra.empty()) out_ << "  " << extra;
  out_ << std::flush;
  drawn_ = true;
}

void Progress::finish() {
  if (terminal_ && drawn_) out_ << '\n' << std::flush;
  drawn_ = false;
}

}  // namespace voidspan::cli
