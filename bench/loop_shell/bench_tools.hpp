#pragma once
// Small helpers the shell speed benchmarks share: medians, clocks, a sink that drops blocks.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include <tendril/sink.hpp>

namespace shell_bench {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the process or of the calling thread.
inline double cpu_seconds(clockid_t clock = CLOCK_PROCESS_CPUTIME_ID) {
  timespec t;
  clock_gettime(clock, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Receives blocks and drops them: times the element alone, without the kernel's scatter.
class NullSink : public tendril::LocalSink {
 public:
  NullSink() { request_ = {true, true, true}; }
  void add(int, const double* f, const double* K) override {
    if (f && K) sink_ += f[0] + K[0];
  }
  void add_energy(int, double v) override { sink_ += v; }
  double sink_ = 0;
};

}  // namespace shell_bench
