#pragma once
// `energy` observer: a CSV time series of the named energy parts.
//   step,time,dt,load_factor,newton_iterations,<body.part>...,total
// Columns follow System::energy_parts(); a part that appears later (a contact pair's energy)
// adds a column, and earlier rows read 0 there (the part did not exist, so it held no energy).
// With `kinetic: true` (default), bodies with mass get a "<body>.kinetic" column once they
// move (1/2 v^T M v), and total = potential parts + kinetic energy.
// A resumed run (first observed step > 0) keeps the file's rows before that step, so the
// file holds the whole history.
#include <string>
#include <vector>

#include <tendril/run.hpp>

#include <tendril/flush_clock.hpp>

namespace tendril::analyses {

class EnergyObserver : public Observer {
 public:
  explicit EnergyObserver(const ObserverArgs& args);
  void observe(const Run& run, const StepInfo& info) override;
  void end(const Run& run, bool success) override;
  void flush(const Run&) override { flush(); }

  const std::string& path() const { return path_; }

 private:
  struct Row {
    int step = 0;
    double time = 0, dt = 0, load_factor = 0;
    int newton_iterations = 0;
    std::vector<double> parts;  // by column; shorter than columns_ means 0 for the rest
    double total = 0;
  };
  int column(const std::string& name);
  bool has_column(const std::string& name) const;
  void add_kinetic(const Model& model, Row& row);
  void render_pending();
  std::string render_row(const Row& row) const;
  void flush();
  void keep_history(int before_step);

  std::string path_;
  bool started_ = false;
  FlushClock clock_;
  std::vector<std::string> columns_;
  std::vector<Row> rows_;
  std::string body_;        // rendered rows [0, rendered_)
  std::size_t rendered_ = 0;
  bool columns_changed_ = false;
  bool kinetic_ = true;
  int kinetic_columns_ = 0;
};

}  // namespace tendril::analyses
