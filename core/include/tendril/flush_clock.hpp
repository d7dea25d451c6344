#pragma once
// Decides when a growing output file (a CSV series, a PVD collection) is rewritten. The whole file is rewritten atomically each time
// (so a reader or a crash never sees half a row), which costs O(size); rewriting after every
// step would make a long run O(steps^2). So: at most once per `min_interval` seconds of wall
// time, and never more often than keeps rewriting under ~10% of the wall time.
#include <chrono>
#include <functional>

namespace tendril {

class FlushClock {
 public:
  using clock = std::chrono::steady_clock;
  explicit FlushClock(double min_interval) : min_interval_(min_interval) {}

  // True before the first write and once the interval since the last write has passed.
  bool due() const {
    if (!written_) return true;
    double interval = min_interval_ > 10.0 * last_cost_ ? min_interval_ : 10.0 * last_cost_;
    return seconds_since(last_write_) >= interval;
  }
  // Runs `write` and remembers when and how long it took.
  void write(const std::function<void()>& write) {
    auto start = clock::now();
    write();
    last_write_ = clock::now();
    last_cost_ = std::chrono::duration<double>(last_write_ - start).count();
    written_ = true;
  }

 private:
  static double seconds_since(clock::time_point t) {
    return std::chrono::duration<double>(clock::now() - t).count();
  }
  double min_interval_;
  bool written_ = false;
  double last_cost_ = 0.0;
  clock::time_point last_write_{};
};

}  // namespace tendril
