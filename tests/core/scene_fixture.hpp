#pragma once
// Loads scene text with the plugins of the build tree (truss, observers, static) plus the
// test-only element "test_rod", and captures the InputError a bad scene must raise.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "tendril/plugin_loader.hpp"
#include "tendril/registry.hpp"
#include "tendril/scene.hpp"
#include "test_contributions.hpp"

namespace tendril::test {

class SceneTest : public ::testing::Test {
 protected:
  SceneTest() {
    register_test_rod(registry_);
    loader_ = std::make_unique<PluginLoader>(registry_);
  }

  enum class Mode { Validate, BuildModel, Full };

  // The InputError that loading `yaml` (as "scene.yaml") raises; fails the test if none.
  std::optional<InputError> error_of(const std::string& yaml, Mode mode = Mode::BuildModel, SceneOptions opt = {}) {
    try {
      if (mode == Mode::BuildModel && opt.overrides.empty()) build_model_text(yaml, "scene.yaml", *loader_);
      else load_scene_text(yaml, "scene.yaml", opt, *loader_, mode == Mode::Validate);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "expected an InputError for:\n" << yaml;
    return std::nullopt;
  }

  Registry registry_;
  std::unique_ptr<PluginLoader> loader_;
};

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace tendril::test
