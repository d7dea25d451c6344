// Euler buckling through the static integrator's path following, as a user would run it: a
// scene with a slightly imperfect column (a lateral tip or mid-span force of 1e-4 times the
// axial one), displacement control on the lateral deflection, run by tendril::run_scene. The
// load at a lateral deflection of 2 % of L is within 0.5 % of pi^2 EI / (K L)^2: there the
// elastica's post-buckling rise (~ +0.05 %) and the imperfection's deficit (~ -0.1 %) are
// small, so the path has reached the buckling plateau.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double E = 1e9, r = 0.005, L = 1.0;

struct Outcome {
  double load;        // axial load at the end of the path (N)
  double deflection;  // lateral deflection of the control node (m)
};

Outcome run(const std::string& supports, const std::string& loads, int control_node) {
  static tendril::Registry registry;
  static tendril::PluginLoader plugins(registry);
  const std::string yaml = R"(
bodies:
  - name: column
    element: reissner_beam
    mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 16}
    material: {E: 1.0e9, nu: 0.3}
    section: {r: 0.005}
    boundary: )" + supports + R"(
    loads: )" + loads + R"(
integrator:
  type: static
  method: displacement
  control: {node: )" + std::to_string(control_node) + R"(, dof: uy}
  stop: {displacement: 0.02}
  steps: 20
  t_end: 1.0e6
)";
  tendril::SceneOptions options;
  options.output_dir = (std::filesystem::temp_directory_path() / "tendril_reissner_beam_buckling").string();
  auto scene = tendril::load_scene_text(yaml, "column", options, plugins);
  tendril::run_scene(*scene, plugins, false);
  const auto& x = scene->model.state().x;
  return {scene->model.state().t, x[3 * control_node + 1]};
}

TEST(StaticPathFollowing, ClampedFreeColumnBucklesAtEulerLoad) {
  // P = t (the reference load is 1 N along -x), lateral imperfection 1e-4 t at the tip.
  const Outcome o = run("[{nodes: [0], fix: all}]",
                        "[{nodes: [16], force: [-1.0, 1.0e-4, 0], scale: {type: linear, slope: 1}}]", 16);
  const double euler = kPi * kPi * E * (kPi * std::pow(r, 4) / 4) / (4 * L * L);
  EXPECT_NEAR(o.deflection, 0.02, 1e-9);
  EXPECT_NEAR(o.load / euler, 1.0, 0.005);
  std::printf("clamped-free path: P / Euler = %.5f at tip deflection 0.02 L\n", o.load / euler);
}

TEST(StaticPathFollowing, PinnedPinnedColumnBucklesAtEulerLoad) {
  const Outcome o = run("[{nodes: [0], fix: [ux, uy, uz, rx]}, {nodes: [16], fix: [uy, uz]}]",
                        "[{nodes: [16], force: [-1.0, 0, 0], scale: {type: linear, slope: 1}},"
                        " {nodes: [8], force: [0, 1.0e-4, 0], scale: {type: linear, slope: 1}}]",
                        8);
  const double euler = kPi * kPi * E * (kPi * std::pow(r, 4) / 4) / (L * L);
  EXPECT_NEAR(o.deflection, 0.02, 1e-9);
  EXPECT_NEAR(o.load / euler, 1.0, 0.005);
  std::printf("pinned-pinned path: P / Euler = %.5f at mid-span deflection 0.02 L\n", o.load / euler);
}

}  // namespace
