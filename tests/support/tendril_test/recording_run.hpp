#pragma once
// Test harness shared by the integrator tests: a Run that records every accepted step
// (a probe sees the model at each one) instead of calling observers, optionally writes into
// an output folder and asks for a stop after a given number of steps or rejections, plus a fixture that
// loads a scene text through the kernel (plugins from the build tree) and keeps it alive.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>

namespace tendril::testing {

class RecordingRun final : public Run {
 public:
  // Called after every accepted step (and the initial state) with the model at that step.
  using Probe = std::function<void(const Model&, const StepInfo&)>;
  RecordingRun(Model& model, std::string dir, Probe probe)
      : Run(timers_), system_(model, timers_), dir_(std::move(dir)), probe_(std::move(probe)) {
    if (!dir_.empty()) make_directories(dir_);
  }
  RecordingRun(Model& model, Probe probe) : RecordingRun(model, std::string(), std::move(probe)) {}

  System& system() override { return system_; }
  const System& system() const override { return system_; }
  RunStats& stats() override { return stats_; }
  const RunStats& stats() const override { return stats_; }
  Timers& timers() override { return timers_; }
  const std::string& output_dir() const override { return dir_; }
  const std::string& scene_file() const override { return dir_; }
  std::vector<std::string> loaded_plugins() const override { return {}; }
  void step_accepted(const StepInfo& info) override {
    steps.push_back(info);
    if (info.step > 0) stats_.steps = info.step;
    if (probe_) probe_(system_.model(), info);
  }
  void set_progress(double f) override { progress = f; }
  void log(const std::string& line) override { log_lines.push_back(line); }
  bool stop_requested() const override {
    return (stop_after >= 0 && int(steps.size()) > stop_after) ||
           (stop_after_rejections > 0 && stats_.rejected_steps >= stop_after_rejections);
  }

  std::vector<StepInfo> steps;
  std::vector<std::string> log_lines;
  double progress = 0.0;
  int stop_after = -1;  // >= 0: request a stop once this many steps were recorded
  // > 0: request a stop once this many attempts were rejected (a stop inside a run of rejections)
  int stop_after_rejections = -1;

 private:
  Timers timers_;
  System system_;
  RunStats stats_;
  std::string dir_;
  Probe probe_;
};

}  // namespace tendril::testing
