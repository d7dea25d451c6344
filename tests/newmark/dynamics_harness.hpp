#pragma once
// Scene fixture for the dynamics tests; the recording Run is the shared one, here writing
// into a per-test output folder.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril_test/recording_run.hpp>

namespace tendril::dyntest {

using ProbeRun = tendril::testing::RecordingRun;

// Registry, loader and scene that live together (plugins stay loaded).
struct Scene {
  Registry registry;
  PluginLoader loader{registry};
  std::unique_ptr<LoadedScene> scene;
  explicit Scene(const std::string& yaml) { scene = load_scene_text(yaml, "test.yaml", SceneOptions{}, loader); }
  Model& model() { return scene->model; }
  // Runs the integrator; the run stays alive for inspection.
  std::unique_ptr<ProbeRun> run(const std::string& dir, ProbeRun::Probe probe = {}, int stop_after = -1,
                                int stop_after_rejections = -1) {
    auto r = std::make_unique<ProbeRun>(scene->model, dir, std::move(probe));
    r->stop_after = stop_after;
    r->stop_after_rejections = stop_after_rejections;
    scene->integrator->run(*r);
    return r;
  }
};

inline std::string test_dir(const std::string& name) { return std::string(TENDRIL_TEST_OUTPUT) + "/" + name; }

}  // namespace tendril::dyntest
