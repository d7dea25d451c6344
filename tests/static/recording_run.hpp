#pragma once
// Test harness: loads a scene text through the kernel (plugins from the build tree) and runs
// its integrator with a Run that records every accepted step instead of calling observers,
// so tests can compare the whole equilibrium path with a closed form.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>

namespace tendril::testing {

class RecordingRun final : public Run {
 public:
  // Called after every accepted step (and the initial state) with the model at that step.
  using Probe = std::function<void(const Model&, const StepInfo&)>;
  RecordingRun(Model& model, Probe probe) : system_(model, timers_), probe_(std::move(probe)) {}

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

  std::vector<StepInfo> steps;
  std::vector<std::string> log_lines;
  double progress = 0.0;

 private:
  Timers timers_;
  System system_;
  RunStats stats_;
  std::string dir_;
  Probe probe_;
};

// Registry and loader that live as long as the scene (plugins stay loaded).
struct SceneFixture {
  Registry registry;
  PluginLoader loader{registry};
  std::unique_ptr<LoadedScene> scene;

  explicit SceneFixture(const std::string& yaml, const std::string& name = "test.yaml") {
    scene = load_scene_text(yaml, name, SceneOptions{}, loader);
  }
  // A Run on the scene's model; the probe sees every accepted step. Drive it with
  // scene->integrator->run(*run) (which may throw).
  std::unique_ptr<RecordingRun> make_run(RecordingRun::Probe probe = {}) {
    return std::make_unique<RecordingRun>(scene->model, std::move(probe));
  }
};

}  // namespace tendril::testing
