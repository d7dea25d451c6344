#pragma once
// Test harness for dynamic integrators: loads a scene text through the kernel (plugins from
// the build tree) and runs its integrator with a Run that records every accepted step (the
// probe sees the model at each one) and writes into a per-test output folder.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>

namespace tendril::dyntest {

class ProbeRun final : public Run {
 public:
  using Probe = std::function<void(const Model&, const StepInfo&)>;
  ProbeRun(Model& model, std::string dir, Probe probe)
      : system_(model, timers_), dir_(std::move(dir)), probe_(std::move(probe)) {
    if (!dir_.empty()) make_directories(dir_);
  }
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
  void set_progress(double) override {}
  void log(const std::string& line) override { log_lines.push_back(line); }
  bool stop_requested() const override { return stop_after >= 0 && int(steps.size()) > stop_after; }

  std::vector<StepInfo> steps;
  std::vector<std::string> log_lines;
  int stop_after = -1;  // >= 0: request a stop once this many steps were recorded

 private:
  Timers timers_;
  System system_;
  RunStats stats_;
  std::string dir_;
  Probe probe_;
};

// Registry, loader and scene that live together (plugins stay loaded).
struct Scene {
  Registry registry;
  PluginLoader loader{registry};
  std::unique_ptr<LoadedScene> scene;
  explicit Scene(const std::string& yaml) { scene = load_scene_text(yaml, "test.yaml", SceneOptions{}, loader); }
  Model& model() { return scene->model; }
  // Runs the integrator; the run stays alive for inspection.
  std::unique_ptr<ProbeRun> run(const std::string& dir, ProbeRun::Probe probe = {}, int stop_after = -1) {
    auto r = std::make_unique<ProbeRun>(scene->model, dir, std::move(probe));
    r->stop_after = stop_after;
    scene->integrator->run(*r);
    return r;
  }
};

inline std::string test_dir(const std::string& name) { return std::string(TENDRIL_TEST_OUTPUT) + "/" + name; }

}  // namespace tendril::dyntest
