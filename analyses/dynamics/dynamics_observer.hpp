#pragma once
// `dynamics` observer: the integrator's per-step numbers (StepInfo::scalars: kinetic and
// internal energy, work of external and damping forces, their balance, the local error
// estimate) as a CSV time series, by default dynamics.csv:
//   step,t,dt,newton_iterations,<scalar>...
// A name that appears later adds a column, with empty cells in the rows before it.
#include <string>
#include <vector>

#include <tendril/column_table.hpp>
#include <tendril/flush_clock.hpp>
#include <tendril/run.hpp>

namespace tendril::analyses {

class DynamicsObserver : public Observer {
 public:
  explicit DynamicsObserver(const ObserverArgs& args);
  void observe(const Run& run, const StepInfo& info) override;
  void end(const Run& run, bool success) override;
  void flush(const Run&) override { flush(); }

 private:
  void flush();

  std::string path_;
  FlushClock clock_;
  ColumnTable table_;
  bool started_ = false;
};

}  // namespace tendril::analyses
