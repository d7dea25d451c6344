#pragma once
// `quantities` observer: a CSV time series of every contribution's quantities
// (Contribution::quantities: e.g. <shell>.enclosed_volume, <shell>.area, <cavity>.contacts)
// and the integrator's numbers (StepInfo::scalars, as integrator.<name>).
//   step,time,load_factor,<body.quantity>...,<interaction.quantity>...,integrator.<name>...
// Columns are those of the first observation; a name that appears later adds a column, with
// empty cells in the rows before it.
#include <string>
#include <vector>

#include <tendril/column_table.hpp>
#include <tendril/flush_clock.hpp>
#include <tendril/run.hpp>

namespace tendril::analyses {

class QuantitiesObserver : public Observer {
 public:
  explicit QuantitiesObserver(const ObserverArgs& args);
  void observe(const Run& run, const StepInfo& info) override;
  void end(const Run& run, bool success) override;
  void flush(const Run&) override { flush(); }

 private:
  void flush();
  bool started_ = false;  // a resumed run (first step > 0) keeps the file's earlier rows

  std::string path_;
  FlushClock clock_;
  ColumnTable table_;
};

}  // namespace tendril::analyses
