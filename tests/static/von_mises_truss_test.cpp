// The shallow two-bar (von Mises) truss under a vertical apex load: the classic snap-through
// problem with a load limit point. The St. Venant–Kirchhoff bar gives its equilibrium path in
// closed form, against which every converged point of every method is checked.
//
// Geometry: supports at (∓a, 0, 0), apex at (0, h, 0), bar length L = sqrt(a² + h²). With the
// apex lowered by w (and, by symmetry, not moved sideways) each bar has length
// l² = a² + (h - w)², Green–Lagrange strain E = (l² - L²)/(2L²) = (w² - 2hw)/(2L²), and
// transmits n·d with n = EA·E/L along d = apex - support. Vertical equilibrium of the apex
// under a downward load P:  P = -2 n (h - w), i.e.
//     P(w) = EA/L³ · w (2h - w)(h - w).
// dP/dw = EA/L³ (3w² - 6hw + 2h²) = 0 gives the limit points w = h(1 ∓ 1/√3) with loads
// ±P_max, P_max = 2 EA h³ / (3√3 L³). The load P_max is reached again, on the inverted
// branch, at w₃ = h(1 + 2/√3) (the third root of P(w) = P_max, found from the double root at
// the first limit point: 2 w_lim + w₃ = 3h). A path that passes w₃ has snapped through.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <tendril/error.hpp>
#include <tendril/output.hpp>

#include "recording_run.hpp"
#include <tendril_test/von_mises_scene.hpp>

namespace {

using tendril::testing::SceneFixture;

constexpr double a = 1.0, h = 0.1;       // m
constexpr double E_mod = 2.0e11, A = 1.0e-4;
constexpr double EA = E_mod * A;
constexpr double P0 = 1.0e4;             // N, reference load: P = P0 · t
const double L = std::sqrt(a * a + h * h);
const double c3 = EA / (L * L * L);

double P_exact(double w) { return c3 * w * (2 * h - w) * (h - w); }
const double w_limit = h * (1 - 1 / std::sqrt(3.0));
const double w_limit2 = h * (1 + 1 / std::sqrt(3.0));
const double w_snap = h * (1 + 2 / std::sqrt(3.0));
const double P_max = 2 * EA * h * h * h / (3 * std::sqrt(3.0) * L * L * L);

// The scene: apex = node 1, held in the plane of the truss (uz), free in ux and uy.
std::string scene(const std::string& integrator) { return tendril::testing::von_mises_truss(integrator); }

struct PathPoint {
  double w, ux, P;
};

// Runs the scene and returns the apex deflection and applied load of every accepted step.
std::vector<PathPoint> trace(SceneFixture& f, std::unique_ptr<tendril::testing::RecordingRun>& run) {
  auto points = std::make_shared<std::vector<PathPoint>>();
  run = f.make_run([points](const tendril::Model& m, const tendril::StepInfo& info) {
    const auto& x = m.state().x;
    const auto& X = m.reference_positions();
    points->push_back({-(x[4] - X[4]), x[3] - X[3], P0 * info.load_factor});
  });
  f.scene->integrator->run(*run);
  return *points;
}

void expect_on_exact_path(const std::vector<PathPoint>& path) {
  for (const auto& p : path) {
    ASSERT_TRUE(std::isfinite(p.w) && std::isfinite(p.P));
    EXPECT_LE(std::abs(p.P - P_exact(p.w)), 1e-6 * P_max) << "at w = " << p.w;
    EXPECT_LE(std::abs(p.ux), 1e-9 * h) << "the symmetric truss moved sideways";
  }
}

TEST(VonMisesTruss, ClosedFormLimitPointIsAStationaryPoint) {
  // Guards the derivation above (not the code under test): P'(w_limit) = 0, P(w_snap) = P_max.
  const double dw = 1e-6 * h;
  EXPECT_NEAR((P_exact(w_limit + dw) - P_exact(w_limit - dw)) / (2 * dw), 0.0, 1e-6 * P_max / h);
  EXPECT_NEAR(P_exact(w_limit), P_max, 1e-9 * P_max);
  EXPECT_NEAR(P_exact(w_snap), P_max, 1e-9 * P_max);
  EXPECT_NEAR(P_exact(w_limit2), -P_max, 1e-9 * P_max);
}

class ArcLength : public ::testing::TestWithParam<const char*> {};

TEST_P(ArcLength, TracesSnapThroughOnTheExactPath) {
  SceneFixture f(scene(std::string("{type: static, method: arc_length, steps: 60, tolerance: 1e-11, t_end: 5, "
                                   "control: {node: 1, dof: uy}, stop: {displacement: -0.24}, ") +
                       GetParam() + "}"));
  std::unique_ptr<tendril::testing::RecordingRun> run;
  const auto path = trace(f, run);
  expect_on_exact_path(path);
  if (std::getenv("TENDRIL_TEST_VERBOSE"))
    for (std::size_t i = 0; i < path.size(); ++i)
      std::printf("%zu w/h=%.6f P/Pmax=%.6f err=%.3g its=%d\n", i, path[i].w / h, path[i].P / P_max,
                  (path[i].P - P_exact(path[i].w)) / P_max, run->steps[i].newton_iterations);
  ASSERT_GE(path.size(), 15u);
  // Passed the limit point, went down the unstable branch and beyond the snap-through point.
  double w_max = 0;
  bool on_unstable_branch = false, load_decreased = false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    w_max = std::max(w_max, path[i].w);
    if (path[i].w > w_limit && path[i].w < w_limit2) on_unstable_branch = true;
    if (i > 0 && path[i].P < path[i - 1].P) load_decreased = true;
    if (i > 0) {
      EXPECT_GT(path[i].w, path[i - 1].w) << "the path turned back at step " << i;
    }
  }
  EXPECT_TRUE(on_unstable_branch);
  EXPECT_TRUE(load_decreased);
  EXPECT_GT(w_max, w_snap);
  EXPECT_EQ(run->stats().stop_reason, "stop.displacement reached");
  // The limit load is not exceeded anywhere on the path (it is the path's maximum before w₃).
  for (const auto& p : path) {
    if (p.w < w_snap) {
      EXPECT_LE(p.P, P_max * (1 + 1e-6));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Predictors, ArcLength,
                         ::testing::Values("arc_length: {type: spherical, predictor: previous_increment}",
                                           "arc_length: {type: cylindrical, predictor: determinant}",
                                           "arc_length: {type: spherical, predictor: determinant}, line_search: false",
                                           // Modified Newton with automatic refresh.
                                           "arc_length: {type: spherical, predictor: previous_increment}, tangent: reuse",
                                           "arc_length: {type: cylindrical, predictor: determinant}, tangent: reuse"));

TEST(VonMisesTruss, ReusedTangentGivesTheSamePathWithFewerFactorizations) {
  // Displacement control with fixed increments: full and modified Newton (tangent: reuse)
  // solve for the same deflections, so their loads must agree point by point, and with the
  // closed form, while the modified iteration factorizes less.
  const double dw = w_limit / 4;
  auto integrator = [&](const std::string& tangent) {
    return "{type: static, method: displacement, adaptive: false, tolerance: 1e-11, t_end: 10, max_iterations: 40, "
           "increment: " + tendril::format_double(-dw) + ", control: {node: 1, dof: uy}, stop: {displacement: -0.24}, "
           "tangent: " + tangent + "}";
  };
  SceneFixture full_scene(scene(integrator("full"))), reuse_scene(scene(integrator("reuse")));
  std::unique_ptr<tendril::testing::RecordingRun> full_run, reuse_run;
  const auto full = trace(full_scene, full_run), reuse = trace(reuse_scene, reuse_run);
  expect_on_exact_path(reuse);
  ASSERT_EQ(full.size(), reuse.size());
  for (std::size_t i = 0; i < full.size(); ++i) {
    EXPECT_NEAR(reuse[i].w, full[i].w, 1e-12);
    EXPECT_NEAR(reuse[i].P, full[i].P, 1e-6 * P_max);
  }
  EXPECT_LT(reuse_run->stats().factorizations, full_run->stats().factorizations);
  if (std::getenv("TENDRIL_TEST_VERBOSE"))
    std::printf("factorizations: full %d, reuse %d; iterations: full %d, reuse %d\n", full_run->stats().factorizations,
                reuse_run->stats().factorizations, full_run->stats().newton_iterations,
                reuse_run->stats().newton_iterations);
}

TEST(VonMisesTruss, DisplacementControlHitsTheLimitLoad) {
  // Fixed increments of a quarter of the limit deflection land one step exactly on the limit
  // point, where the load must be the closed-form P_max.
  const double dw = w_limit / 4;
  SceneFixture f(scene("{type: static, method: displacement, adaptive: false, tolerance: 1e-11, t_end: 10, "
                       "increment: " + tendril::format_double(-dw) +
                       ", control: {node: 1, dof: uy}, stop: {displacement: -0.24}}"));
  std::unique_ptr<tendril::testing::RecordingRun> run;
  const auto path = trace(f, run);
  expect_on_exact_path(path);
  bool hit_limit = false;
  for (const auto& p : path)
    if (std::abs(p.w - w_limit) < 1e-9 * h) {
      hit_limit = true;
      EXPECT_NEAR(p.P, P_max, 1e-6 * P_max);
    }
  EXPECT_TRUE(hit_limit);
  EXPECT_NEAR(path.back().w, 0.24, 1e-12);
  EXPECT_GT(path.back().w, w_snap);
  // Equal increments: every step moved the apex by dw (the last one is clipped to the target).
  for (std::size_t i = 1; i + 1 < path.size(); ++i) EXPECT_NEAR(path[i].w - path[i - 1].w, dw, 1e-12);
}

// Plain load control with a final load P0 = 1e4 N above P_max ≈ 7.58e3 N: no equilibrium near
// the start exists for t > P_max/P0. What Newton then does depends on where its iterates land
// near the limit point, i.e. on the increment history, so both documented outcomes are accepted
// and each is checked:
//  - it stops cleanly: steps are cut back (the residual norm has a local minimum at the limit
//    point, where the line search holds Newton) until the increment falls below
//    min_increment, and the run raises an Error saying so, having converged close to P_max;
//  - it jumps: one Newton solve lands beyond the unstable region and converges on the inverted
//    branch (w > w₃), the only equilibrium for P > P_max, and the run completes there.
// Either way: no crash, no NaN, every accepted point an exact equilibrium, none on the
// unstable branch — load control cannot trace snap-through.
class LoadControl : public ::testing::TestWithParam<const char*> {};

TEST_P(LoadControl, FailsCleanlyOrJumpsAtTheLimitPoint) {
  SceneFixture f(scene(std::string("{type: static, method: load, steps: 10, tolerance: 1e-11, ") + GetParam() + "}"));
  auto points = std::make_shared<std::vector<PathPoint>>();
  auto run = f.make_run([points](const tendril::Model& m, const tendril::StepInfo& info) {
    points->push_back({-(m.state().x[4] - m.reference_positions()[4]), m.state().x[3] - m.reference_positions()[3],
                       P0 * info.load_factor});
  });
  std::string error;
  try {
    f.scene->integrator->run(*run);
  } catch (const tendril::Error& e) {
    error = e.what();
  }
  if (std::getenv("TENDRIL_TEST_VERBOSE")) {
    for (const auto& line : run->log_lines) std::printf("%s\n", line.c_str());
    for (const auto& p : *points) std::printf("w/h=%.6f P/Pmax=%.6f\n", p.w / h, p.P / P_max);
    std::printf("error: %s\n", error.c_str());
  }
  expect_on_exact_path(*points);
  ASSERT_GE(points->size(), 3u);
  for (const auto& p : *points)
    EXPECT_FALSE(p.w > w_limit && p.w < w_limit2) << "a load-control point on the unstable branch, w = " << p.w;
  if (!error.empty()) {
    std::printf("load control [%s]: stopped with: %s\n", GetParam(), error.c_str());
    EXPECT_NE(error.find("min_increment"), std::string::npos) << error;
    EXPECT_GT(points->back().P, 0.99 * P_max);  // got close to the limit load
    for (const auto& p : *points) EXPECT_LT(p.w, w_limit);
    EXPECT_GT(run->stats().rejected_steps, 0);
  } else {
    std::printf("load control [%s]: jumped to the inverted branch\n", GetParam());
    EXPECT_NEAR(points->back().P, P0, 1e-9 * P0);  // reached t_end = 1
    EXPECT_GT(points->back().w, w_snap);
    int jumps = 0;
    for (std::size_t i = 1; i < points->size(); ++i)
      if ((*points)[i - 1].w < w_limit && (*points)[i].w > w_snap) ++jumps;
    EXPECT_EQ(jumps, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(LineSearch, LoadControl,
                         ::testing::Values("line_search: true", "line_search: false",
                                           "line_search: true, adaptive: false",
                                           "line_search: true, tangent: reuse",
                                           "line_search: true, adaptive: false, tangent: reuse"));

}  // namespace
