#pragma once
// `order_parameters` observer: the paper's order parameters of one filament body and the
// phase they indicate, as a CSV time series (order_parameters.csv) and the last observed
// values in a JSON file (order_parameters.json, beside summary.json). Keys and columns:
// docs/order-parameters.md.
#include <cstdint>
#include <string>
#include <vector>

#include <tendril/flush_clock.hpp>
#include <tendril/run.hpp>

#include "order_parameters.hpp"

namespace tendril::analyses {

class OrderParametersObserver : public Observer {
 public:
  explicit OrderParametersObserver(const ObserverArgs& args);
  void observe(const Run& run, const StepInfo& info) override;
  void end(const Run& run, bool success) override;
  void flush(const Run&) override { flush(false); }
  // The last observation (step, time, every column, the phase and its reason) for summary.json.
  std::vector<SummaryItem> summary_items() const override;

 private:
  struct Row {
    int step = 0;
    double time = 0;
    std::vector<double> values;  // by columns_
    order::Phase phase;
  };
  void flush(bool final);
  std::string render_json() const;
  std::string header() const;
  // A run resumed at `step` into the folder of an earlier one keeps that run's rows before it
  // (and continues its count of observations, so 1 - S is computed where it was).
  void keep_rows_before(int step);

  std::string csv_path_, json_path_;
  FlushClock clock_;
  int body_ = -1, sheet_ = -1;
  int fraction_source_ = -1;  // the interaction reporting self_contact_fraction.<sheet>, or -1
  std::string fraction_key_;
  std::string body_name_, sheet_name_;
  std::vector<int> chain_;  // global node indices in order along the filament
  bool closed_ = true;
  int chirality_every_ = 1, observations_ = 0;
  double last_chirality_ = 0;
  bool want_D_ = true, want_chirality_ = true, want_torsion_ = true, want_winding_ = true, want_loops_ = true,
       want_energies_ = true, want_phase_ = true, want_far_ = true, want_coil_ = true;
  double coil_max_tilt_ = 0;  // rad: a coil node's tangent within this of its latitude circle
  int resolution_ = 4;
  double radius_ = 0;       // tube radius for the chirality and loops
  double contact_gap_ = 0;  // loops: centrelines within 2 r (1 + gap) touch
  double EI_ = 0, GJ_ = 0;  // 0: unknown
  double Rf_ = 0, L0_ = 0;
  order::PhaseThresholds thresholds_;
  std::vector<std::string> columns_;
  std::vector<Row> rows_;
  bool started_ = false;
  std::string kept_rows_;  // CSV lines of a resumed run's predecessor, before the resume step
  int kept_count_ = 0;
  std::uint64_t chain_layout_ = 0;  // Model::layout_version() the chain was walked at
};

}  // namespace tendril::analyses
