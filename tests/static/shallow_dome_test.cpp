// A shallow spatial truss: n bars from supports on a circle of radius a to an apex at height h,
// loaded vertically at the apex, apex free in all three directions. By symmetry the apex moves
// straight down; each bar then behaves like a bar of the von Mises truss, and the n vertical
// components add up to
//     P(w) = (n/2) · EA/L³ · w (2h - w)(h - w),   L² = a² + h²,
// with the limit load at w = h(1 - 1/√3) (see von_mises_truss_test.cpp for the derivation).
// The supports are rotated off the coordinate axes so that no bar is axis-aligned.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <tendril/output.hpp>

#include "recording_run.hpp"

namespace {

constexpr double a = 1.0, h = 0.08, EA = 1.0e11 * 2.0e-4, P0 = 1.0e4;
const double L = std::sqrt(a * a + h * h);

std::string dome_scene(int n) {
  using tendril::format_double;
  std::string nodes = "[[0, 0, " + format_double(h) + "]", cells;
  for (int k = 0; k < n; ++k) {
    const double phi = 0.4 + 2 * std::numbers::pi * k / n;
    nodes += ", [" + format_double(a * std::cos(phi)) + ", " + format_double(a * std::sin(phi)) + ", 0]";
    cells += std::string(k ? ", " : "") + "[0, " + std::to_string(k + 1) + "]";
  }
  std::string supports;
  for (int k = 1; k <= n; ++k) supports += std::string(k > 1 ? ", " : "") + std::to_string(k);
  return R"(
bodies:
  - name: dome
    element: truss
    mesh: {generator: explicit, nodes: )" + nodes + R"(], cells: [)" + cells + R"(]}
    material: {E: 1.0e11}
    section: {A: 2.0e-4}
    boundary:
      - {nodes: [)" + supports + R"(], fix: all}
    loads:
      - {nodes: [0], force: [0, 0, -1.0e4], scale: {type: linear, slope: 1}}
integrator: {type: static, method: arc_length, steps: 50, t_end: 8, tolerance: 1e-11,
             control: {node: 0, dof: uz}, stop: {displacement: -0.2}}
)";
}

class ShallowDome : public ::testing::TestWithParam<int> {};

TEST_P(ShallowDome, ArcLengthTracesTheClosedFormThroughSnapThrough) {
  const int n = GetParam();
  const double c = 0.5 * n * EA / (L * L * L);
  auto P_exact = [&](double w) { return c * w * (2 * h - w) * (h - w); };
  const double P_max = c * 2 * h * h * h / (3 * std::sqrt(3.0));
  const double w_snap = h * (1 + 2 / std::sqrt(3.0));

  tendril::testing::SceneFixture f(dome_scene(n));
  double w_max = 0, lateral = 0;
  int points = 0, unstable = 0;
  auto run = f.make_run([&](const tendril::Model& m, const tendril::StepInfo& info) {
    const auto& x = m.state().x;
    const auto& X = m.reference_positions();
    const double w = -(x[2] - X[2]), P = P0 * info.load_factor;
    EXPECT_LE(std::abs(P - P_exact(w)), 1e-6 * P_max) << "at w = " << w;
    lateral = std::max(lateral, std::hypot(x[0] - X[0], x[1] - X[1]));
    w_max = std::max(w_max, w);
    if (w > h * (1 - 1 / std::sqrt(3.0)) && w < h * (1 + 1 / std::sqrt(3.0))) ++unstable;
    ++points;
  });
  f.scene->integrator->run(*run);
  EXPECT_GT(points, 10);
  EXPECT_GT(unstable, 0);        // traced the descending branch
  EXPECT_GT(w_max, w_snap);      // and passed the snap-through point
  EXPECT_LT(lateral, 1e-9 * h);  // the symmetric solution
}

INSTANTIATE_TEST_SUITE_P(Bars, ShallowDome, ::testing::Values(3, 4, 6));

}  // namespace
