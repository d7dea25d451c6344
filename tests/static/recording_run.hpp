#pragma once
// Scene fixture for the static-integrator tests; the recording Run is the shared one.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril_test/recording_run.hpp>

namespace tendril::testing {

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
