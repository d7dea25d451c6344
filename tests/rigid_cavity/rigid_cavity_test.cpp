// A beam ring (a polygon of straight co-rotational elements) that grows inside a rigid cavity.
// By symmetry it stays a regular polygon: the elements only shorten, with axial force
// N = EA (l_cur - L)/L, and in equilibrium the wall's Hertz force on each node balances the
// two compressed neighbours. The radius follows from one scalar equation (solved here by
// bisection), which the full scene run must reproduce.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tendril/output.hpp"
#include "tendril/plugin_loader.hpp"
#include "tendril/scene.hpp"

namespace {

constexpr int n = 24;            // bars
constexpr double E = 1e7, r = 0.01, R = 1.0, k = 2e4;
const double A = M_PI * r * r;
const double a0 = R - r - 1e-3;  // the ring starts 1 mm from the wall

// Net outward force per node at ring radius a with grown reference length l: the elements'
// push minus the wall's.
double imbalance(double a, double l) {
  const double s = std::sin(M_PI / n);
  const double lcur = 2 * a * s, L = l * 2 * a0 * s;
  const double N = E * A * (lcur - L) / L;  // tension > 0
  const double delta = a + r - R;
  const double wall = delta > 0 ? k * std::pow(delta, 1.5) : 0.0;
  return -2 * N * s - wall;  // > 0: the bars push outward more than the wall pushes in
}

double equilibrium_radius(double l) {
  double lo = R - r, hi = a0 * l;  // the wall force vanishes at lo; the bars at hi
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (imbalance(mid, l) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string scene(double growth) {
  return R"(
bodies:
  - name: ring
    element: reissner_beam
    material: {E: 1.0e7}
    section: {r: 0.01}
    growth: {type: linear, value0: 1, slope: )" + tendril::format_double(growth - 1) + R"(}
    mesh: {generator: ring, radius: )" + tendril::format_double(a0) + R"(, elements: 24}
    boundary:
      - {all: true, fix: [uz, rx, ry]}
      - {nodes: [0, 12], fix: [uy]}  # tangential DOFs at 0, 90 and 180 degrees hold rigid motions;
      - {nodes: [6], fix: [ux]}      # the symmetric solution needs no reaction there
interactions:
  - {type: rigid_cavity, radius: 1.0, stiffness: 2.0e4}
integrator: {type: static, method: load, steps: 10, tolerance: 1e-12}
)";
}

TEST(RigidCavity, GrownRingPressesOnTheWallAsTheClosedFormSays) {
  for (double l : {1.01, 1.05}) {
    tendril::Registry reg;
    tendril::PluginLoader loader(reg);
    tendril::SceneOptions opt;
    opt.output_dir = (std::filesystem::temp_directory_path() / "tendril_rigid_cavity_test").string();
    auto s = tendril::load_scene_text(scene(l), "cavity scene", opt, loader);
    tendril::run_scene(*s, loader, false);
    const double a_exact = equilibrium_radius(l);
    ASSERT_GT(a_exact + r - R, 0.0) << "the test must put the ring into contact";
    const auto& x = s->model.state().x;
    for (int i = 0; i < n; ++i) {
      const double a = std::hypot(x[3 * i], x[3 * i + 1]);
      EXPECT_NEAR(a, a_exact, 1e-9 * a_exact) << "node " << i << " at l = " << l;
    }
  }
}

TEST(RigidCavity, ScenesWithoutTheCavityDoNotLoadIt) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  std::string text = scene(1.01);
  text = text.substr(0, text.find("interactions:")) + "integrator: {type: static}\n";
  auto s = tendril::load_scene_text(text, "no cavity", {}, loader, true);
  for (const auto& lib : loader.loaded()) EXPECT_EQ(lib.find("rigid_cavity"), std::string::npos) << lib;
}

}  // namespace
