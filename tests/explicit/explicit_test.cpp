// The explicit scheme against closed forms: the central-difference stability limit
// h < 2/omega, second-order convergence, the automatic stable step 0.8 x 2/omega_max on the
// stiff/soft chain of tests/newmark/stiff_test.cpp, and a free rotation.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "dynamics_harness.hpp"
#include <tendril_test/dynamics_scenes.hpp>

namespace {

using tendril::dyntest::Scene;
using tendril::dyntest::test_dir;
constexpr double pi = std::numbers::pi, v0 = 1e-5;
std::string str(double v) { return tendril::format_double(v); }

// The linear two-bar oscillator the newmark tests use too: k = m = omega = 1.
std::string oscillator(const std::string& settings) { return tendril::testing::two_bar_oscillator("explicit", settings); }

double max_amplitude(const std::string& integrator, const std::string& dir, double* final_error = nullptr) {
  Scene s(oscillator(integrator));
  double worst = 0, u = 0, t = 0;
  s.run(test_dir(dir), [&](const tendril::Model& m, const tendril::StepInfo& info) {
    u = m.state().x[3] - 1.0;
    t = info.time;
    worst = std::max(worst, std::abs(u));
  });
  if (final_error) *final_error = std::abs(u - v0 * std::sin(t)) / v0;
  return worst / v0;
}

TEST(Explicit, CentralDifferenceIsStableBelowTwoOverOmegaOnly) {
  const double below = max_amplitude("dt: 1.95, t_end: 390", "limit_below");
  const double above = max_amplitude("dt: 2.05, t_end: 41", "limit_above");
  std::printf("max |u|/v0 = %.3g after 200 steps at dt = 1.95, %.3g after 20 at dt = 2.05 (limit 2/omega = 2)\n", below, above);
  // Below the limit the amplitude stays bounded (the discrete amplitude is v0 h / sin(omega_h h)
  // ~ 1/sqrt(1 - (h/2)^2) ~ 4.5 at h = 1.95); above it grows like |lambda|^n with
  // lambda = 1 - h^2/2 - sqrt((1 - h^2/2)^2 - 1) = -1.56 at h = 2.05: 1.56^20 ~ 7e3 (while u stays small enough for the bars to be linear).
  EXPECT_LT(below, 10.0);
  EXPECT_GT(above, 1e3);
}

TEST(Explicit, GlobalErrorIsSecondOrder) {
  std::vector<double> err;
  for (int per_period : {20, 40, 80}) {
    double e = 0;
    max_amplitude("dt: " + str(2 * pi / per_period) + ", t_end: " + str(4 * pi), "rate", &e);
    err.push_back(e);
  }
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double rate = std::log2(err[i - 1] / err[i]);
    std::printf("explicit: error %.3e -> %.3e, rate %.3f\n", err[i - 1], err[i], rate);
    EXPECT_NEAR(rate, 2.0, 0.1);
  }
}

TEST(Explicit, StableStepEstimateMatchesTheHighestFrequency) {
  // Stiff/soft chain (stiffness ratio 1e4): omega_max^2 from the 2x2 eigenproblem.
  const double L1 = 1e-4, L2 = 1.0, k1 = 1 / L1, k2 = 1 / L2, m1 = 0.5 * (L1 + L2), m2 = 0.5 * L2;
  const double a = m1 * m2, b = -((k1 + k2) * m2 + k2 * m1), c = k1 * k2;
  const double w_max = std::sqrt((-b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
  Scene s(tendril::testing::stiff_soft_chain("explicit", "t_end: 20"));
  double E0 = 0, worst = 0, first = 0;
  auto run = s.run(test_dir("stable_step"), [&](const tendril::Model& m, const tendril::StepInfo& info) {
    const auto& x = m.state().x;
    const auto& v = m.state().v;
    auto bar = [](double L, double l) { const double E = (l * l - L * L) / (2 * L * L); return 0.5 * L * E * E; };
    const double E = 0.5 * m1 * v[3] * v[3] + 0.5 * m2 * v[6] * v[6] + bar(L1, x[3] - x[0]) + bar(L2, x[6] - x[3]);
    if (info.step == 0) E0 = E;
    worst = std::max(worst, std::abs(E - E0) / E0);
    if (info.time <= 10) first = worst;
  });
  ASSERT_GE(run->steps.size(), 3u);
  const double h = run->steps[1].dt;
  std::printf("explicit: stable step %.6g s (closed form 0.8 x 2/omega_max = %.6g s), %zu steps, max |E - E0|/E0 = %.2e\n",
              h, 0.8 * 2 / w_max, run->steps.size() - 1, worst);
  EXPECT_NEAR(h, 0.8 * 2 / w_max, 1e-4 * h);
  // Central difference conserves the modified energy (v^2 (1 - (omega h / 2)^2) + omega^2 u^2) / 2
  // of each mode; the plain energy then deviates by at most r / (1 - r), r = (omega h / 2)^2
  // = 0.64 at the stiff mode (all energy there: 1.78), and does not grow.
  EXPECT_LT(worst, 0.64 / 0.36);
  EXPECT_LE(worst, 1.01 * first);
}

TEST(Explicit, ResumedRotatingRunContinuesToTheBit) {
  // The precessing rod of tests/newmark/rotation_test.cpp (explicit material rotation update
  // with its gyroscopic fixed point, stable-step re-estimation every 100 steps): a run
  // interrupted by a stop request and resumed from its checkpoint must reach the same state.
  const std::string rod = R"(
bodies:
  - name: rod
    element: reissner_beam
    mesh: {generator: line, start: [-0.5, 0, 0], end: [0.5, 0, 0], elements: 4}
    section: {type: general, EA: 1.0e4, EI1: 100, EI2: 100, GJ: 100, kGA: 1.0e4, rhoA: 1.0, rhoI: 0.02}
integrator: {type: explicit, max_steps: 400, initial: {angular_velocity: [3, 0, 6.283185307179586]})";
  Scene a(rod + "}\n");
  auto run_a = a.run(test_dir("resume_whole"));
  ASSERT_EQ(run_a->stats().stop_reason, "max_steps reached");
  Scene b(rod + "}\n");
  auto run_b = b.run(test_dir("resume_first"), {}, 150);
  ASSERT_EQ(run_b->stats().stop_reason, "stopped on request");
  Scene c(rod + ", resume_from: " + test_dir("resume_first") + "/checkpoint.txt}\n");
  auto run_c = c.run(test_dir("resume_second"));
  EXPECT_EQ(run_c->steps.back().step, 400);
  EXPECT_EQ(a.model().state().t, c.model().state().t);
  EXPECT_EQ(a.model().state().x, c.model().state().x);
  EXPECT_EQ(a.model().state().q, c.model().state().q);
  EXPECT_EQ(a.model().state().v, c.model().state().v);
  EXPECT_EQ(a.model().state().a, c.model().state().a);
}

}  // namespace
