#pragma once
// Rate limit for the log lines of rejected steps: a run of rejections (a step size cut again
// and again) would otherwise write a line per attempt, thousands per second. The first
// rejection is logged, then at most one line per interval, which says how many were not.
#include <chrono>
#include <string>

#include <tendril/run.hpp>

namespace tendril::dynamics {

class RejectionLog {
 public:
  explicit RejectionLog(double interval_s = 1.0) : interval_(interval_s) {}
  void log(Run& run, const std::string& line) {
    const auto now = std::chrono::steady_clock::now();
    if (logged_ && std::chrono::duration<double>(now - last_).count() < interval_) {
      ++suppressed_;
      return;
    }
    run.log(suppressed_ ? line + " (" + std::to_string(suppressed_) + " more rejections not logged since the last line)" : line);
    logged_ = true, last_ = now, suppressed_ = 0;
  }

 private:
  double interval_;
  bool logged_ = false;
  std::chrono::steady_clock::time_point last_;
  long suppressed_ = 0;
};

}  // namespace tendril::dynamics
