// Growth drives the path: the von Mises truss carries a constant apex load P_c while its bars'
// stress-free length shrinks, Λ(t) = l(t) L₀ with l(t) = 1 - s t. Shrinking bars pull the apex
// down until no nearby equilibrium exists — a limit point in t, not in the load. Arc length with
// dR/dt by finite differences (growth enters through the elements, not through f_ext) follows
// the path around it.
//
// Closed form: with u = h - w, current bar length² a² + u², strain E = (a² + u² - Λ²)/(2Λ²),
// the apex equilibrium -P_c = 2 (EA E / Λ) u gives   P_c = EA (Λ² - a² - u²) u / Λ³.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "recording_run.hpp"

namespace {

constexpr double a = 1.0, h = 0.1, EA = 2.0e11 * 1.0e-4, s = 0.002;
const double L0 = std::sqrt(a * a + h * h);
const double P_max = 2 * EA * h * h * h / (3 * std::sqrt(3.0) * L0 * L0 * L0);  // at l = 1
const double P_c = 0.5 * P_max;

double P_equilibrium(double w, double t) {
  const double u = h - w, Lam = (1 - s * t) * L0;
  return EA * (Lam * Lam - a * a - u * u) * u / (Lam * Lam * Lam);
}

// stop: the apex displacement at which the run ends. At w = 0.08 the path has come back to
// t = -0.01, just below its start (t = 0 at w = 0.011); at w = 0.09, t = -0.3. Past the limit
// point the bars' unstable branch is a genuine equilibrium path below the start, so the tests
// that trace it allow it (arc_length.t_min); by default a growth-driven path stops there.
std::string scene(const std::string& load_rate, const std::string& stop = "-0.08",
                  const std::string& arc = "arc_length: {t_min: -1}, ") {
  return R"(
bodies:
  - name: truss
    element: truss
    mesh: {generator: explicit, nodes: [[-1, 0, 0], [0, 0.1, 0], [1, 0, 0]], cells: [[0, 1], [1, 2]]}
    material: {E: 2.0e11}
    section: {A: 1.0e-4}
    growth: {type: linear, value0: 1, slope: -0.002}
    boundary:
      - {nodes: [0, 2], fix: all}
      - {nodes: [1], fix: [uz]}
    loads:
      - {nodes: [1], force: [0, )" + std::to_string(-P_c) + R"(, 0]}
integrator: {type: static, method: arc_length, load_rate: )" + load_rate + R"(, steps: 40, t_end: 4, )" + arc + R"(
             tolerance: 1e-11, control: {node: 1, dof: uy}, stop: {displacement: )" + stop + R"(}}
)";
}

TEST(GrowthPath, ArcLengthPassesTheGrowthLimitPoint) {
  tendril::testing::SceneFixture f(scene("finite_difference"));
  std::vector<std::pair<double, double>> path;  // (w, t)
  auto run = f.make_run([&](const tendril::Model& m, const tendril::StepInfo& info) {
    const double w = -(m.state().x[4] - m.reference_positions()[4]);
    path.emplace_back(w, info.load_factor);
    EXPECT_LE(std::abs(P_equilibrium(w, info.load_factor) - P_c), 1e-6 * P_c)
        << "w = " << w << ", t = " << info.load_factor;
  });
  f.scene->integrator->run(*run);
  ASSERT_GE(path.size(), 5u);
  // t rose to a maximum and then fell while the apex kept descending: the limit point was passed.
  const auto peak = std::max_element(path.begin(), path.end(), [](auto& x, auto& y) { return x.second < y.second; });
  EXPECT_NE(peak, path.begin());
  EXPECT_NE(peak, path.end() - 1);
  EXPECT_LT(path.back().second, peak->second);
  for (std::size_t i = 1; i < path.size(); ++i) EXPECT_GT(path[i].first, path[i - 1].first);
  EXPECT_NEAR(path.back().first, 0.08, 0.02);  // stopped by stop.displacement
}

TEST(GrowthPath, ArcLengthStopsWhereThePathTurnsBelowItsStart) {
  // The default bound: the same path, asked to go on to w = 0.09 (t = -0.3), stops with an error
  // at the first arc below t = 0, after it passed the limit point (t = 0.9 at w = 0.055); every
  // accepted point is an equilibrium at t >= 0.
  tendril::testing::SceneFixture f(scene("finite_difference", "-0.09", ""));
  double t_peak = 0.0, t_last = 0.0;
  auto run = f.make_run([&](const tendril::Model& m, const tendril::StepInfo& info) {
    const double w = -(m.state().x[4] - m.reference_positions()[4]);
    EXPECT_LE(std::abs(P_equilibrium(w, info.load_factor) - P_c), 1e-6 * P_c);
    t_peak = std::max(t_peak, info.load_factor);
    t_last = info.load_factor;
  });
  try {
    f.scene->integrator->run(*run);
    ADD_FAILURE() << "the path ran below its start without an error";
  } catch (const tendril::Error& e) {
    EXPECT_NE(std::string(e.what()).find("turned back below its start t = 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("arc_length.t_min"), std::string::npos) << e.what();
  }
  EXPECT_GT(t_peak, 0.85);  // the limit point (t = 0.90) was passed before
  EXPECT_GE(t_last, 0.0);
}

TEST(GrowthPath, LoadRateFromLoadsAloneIsRefused) {
  // The load is constant, so d f_ext/dt = 0: without the finite difference there is no
  // direction in t, which the integrator reports instead of stalling.
  tendril::testing::SceneFixture f(scene("loads"));
  auto run = f.make_run();
  EXPECT_THROW(f.scene->integrator->run(*run), tendril::Error);
}

}  // namespace
