#pragma once
// Wall time by phase (assembly, factorization, solve, contact, output; newmark's krylov adds
// "krylov", its GMRES products), for the summary.
#include <chrono>
#include <map>
#include <string>

namespace tendril {

class Timers {
 public:
  void add(const std::string& phase, double seconds) { total_[phase] += seconds; }
  double get(const std::string& phase) const {
    auto it = total_.find(phase);
    return it == total_.end() ? 0.0 : it->second;
  }
  const std::map<std::string, double>& all() const { return total_; }

 private:
  std::map<std::string, double> total_;
};

// Adds the scope's wall time to one phase.
class ScopedTimer {
 public:
  ScopedTimer(Timers& t, std::string phase) : t_(t), phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { t_.add(phase_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()); }

 private:
  Timers& t_;
  std::string phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tendril
