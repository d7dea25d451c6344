// Input the static integrator refuses, each with an error that names the key at fault.
#include <string>

#include <gtest/gtest.h>
#include <tendril/error.hpp>

#include "recording_run.hpp"
#include <tendril_test/von_mises_scene.hpp>

namespace {

using tendril::testing::SceneFixture;

std::string scene(const std::string& integrator, const std::string& scale = ", scale: {type: linear, slope: 1}") {
  return tendril::testing::von_mises_truss(integrator, scale);
}

// Loads (and, if it loads, runs) the scene; returns the InputError's text ("" if none).
std::string input_error(const std::string& yaml) {
  try {
    SceneFixture f(yaml);
    auto run = f.make_run();
    f.scene->integrator->run(*run);
  } catch (const tendril::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StaticSettings, RefusesInconsistentInputNamingTheKey) {
  struct Case {
    const char* integrator;
    const char* expected;  // a part of the message
  } cases[] = {
      {"{type: static, method: displacement, increment: -0.01}", "control.node or control.near"},
      {"{type: static, method: displacement, control: {node: 1}, increment: -0.01}", "control.dof"},
      {"{type: static, method: displacement, control: {node: 1, dof: uy}}", "increment or stop.displacement"},
      {"{type: static, method: displacement, control: {node: 1, dof: uy}, increment: 0.01, stop: {displacement: -0.2}}",
       "points away"},
      {"{type: static, tolerance: 0}", "tolerance"},
      {"{type: static, control: {node: 1, near: [0, 0, 0], dof: uy}}", "either control.node or control.near"},
      {"{type: static, min_increment: 0.5, max_increment: 0.1}", "min_increment"},
      {"{type: static, method: arc_lenght}", "method"},
      {"{type: static, tangent: reuse, tangent_reuse: {contraction: 1.0}}", "tangent_reuse.contraction"},
      {"{type: static, tangent: reused}", "tangent"},
      // Found only once the model is known: the control DOF is held by a support.
      {"{type: static, method: displacement, control: {node: 0, dof: uy}, increment: -0.01}", "constrained"},
      {"{type: static, method: displacement, control: {node: 7, dof: uy}, increment: -0.01}", "does not exist"},
  };
  for (const auto& c : cases) {
    const std::string msg = input_error(scene(c.integrator));
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.integrator << "\n  gave: '" << msg << "'";
  }
}

TEST(StaticSettings, ArcLengthNeedsTimeDependentLoads) {
  // A constant load has dF/dt = 0: there is no load factor to trace.
  SceneFixture f(scene("{type: static, method: arc_length}", ""));
  auto run = f.make_run();
  try {
    f.scene->integrator->run(*run);
    FAIL() << "arc length ran without a load factor";
  } catch (const tendril::Error& e) {
    EXPECT_NE(std::string(e.what()).find("loads that depend on t"), std::string::npos) << e.what();
  }
}

}  // namespace
