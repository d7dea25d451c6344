// A one-DOF oscillator from two collinear truss bars: node 1 between two fixed nodes, free
// only along the bars. Each St. Venant-Kirchhoff bar stores EA/(2L) s^2 (1 + s/(2L))^2 for an
// elongation s; with s = +u and -u the cubic terms cancel and the pair is linear up to a
// relative u^2/(4 L^2) (2.5e-11 at the amplitudes used here). E = 0.5, A = 1, L = 1, rho = 1:
// k = 2 EA/L = 1, m = 2 (rho A L / 2) = 1, omega = 1. From u = 0 with velocity v0:
//   undamped  u(t) = v0 sin(t)
//   damped    u(t) = v0/omega_d exp(-zeta t) sin(omega_d t), omega_d = sqrt(1 - zeta^2).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "dynamics_harness.hpp"
#include <tendril_test/dynamics_scenes.hpp>

namespace {

using tendril::dyntest::Scene;
using tendril::dyntest::test_dir;
constexpr double v0 = 1e-5;  // m/s
constexpr double pi = std::numbers::pi;

std::string scene(const std::string& settings) { return tendril::testing::two_bar_oscillator("newmark", settings); }

std::string str(double v) { return tendril::format_double(v); }

struct Sample { double t, u, v; };

std::vector<Sample> run(const std::string& integrator, const std::string& dir) {
  Scene s(scene(integrator));
  std::vector<Sample> out;
  s.run(test_dir(dir), [&](const tendril::Model& m, const tendril::StepInfo& info) {
    out.push_back({info.time, m.state().x[3] - 1.0, m.state().v[3]});
  });
  return out;
}

TEST(NewmarkOscillator, AverageAccelerationConservesEnergyToRoundoff) {
  // Two periods at 20 steps per period: far from resolved (phase error ~ 2 %), yet the
  // trapezoidal rule keeps E = (m v^2 + k u^2) / 2 of a linear system exactly.
  const auto path = run("t_end: " + str(4 * pi) + ", dt: " + str(2 * pi / 20) + ", adaptive: false, rho_infinity: 1",
                        "energy");
  ASSERT_GE(path.size(), 40u);
  const double E0 = 0.5 * v0 * v0;
  double worst = 0;
  for (const auto& p : path) worst = std::max(worst, std::abs(0.5 * p.v * p.v + 0.5 * p.u * p.u - E0) / E0);
  std::printf("max relative energy deviation over %zu steps: %.2e\n", path.size() - 1, worst);
  EXPECT_LT(worst, 1e-9);  // u carries ~1e-11 relative round-off (positions are O(1), u is 1e-5)
}

TEST(NewmarkOscillator, GlobalErrorIsSecondOrder) {
  std::vector<double> err;
  for (int per_period : {20, 40, 80, 160}) {
    const auto path = run("t_end: " + str(4 * pi) + ", dt: " + str(2 * pi / per_period) + ", adaptive: false, rho_infinity: 1",
                          "rate");
    const auto& p = path.back();
    ASSERT_NEAR(p.t, 4 * pi, 1e-9);
    err.push_back(std::abs(p.u - v0 * std::sin(p.t)) / v0);
  }
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double rate = std::log2(err[i - 1] / err[i]);
    std::printf("dt = T/%d -> T/%d: error %.3e -> %.3e, rate %.3f\n", 20 << (i - 1), 20 << i, err[i - 1], err[i], rate);
    EXPECT_NEAR(rate, 2.0, 0.1) << "refinement " << i;
  }
  // CAA's period error: the discrete frequency is (2/h) atan(h/2), so after t the phase lags
  // by t (1 - (2/h) atan(h/2)) ~ t h^2/12: the error at 20 steps per period is about 4 pi (2 pi/20)^2/12.
  const double h = 2 * pi / 20;
  const double lag = 4 * pi * (1 - 2 / h * std::atan(h / 2));
  EXPECT_NEAR(err[0], std::abs(std::sin(4 * pi - lag) - std::sin(4 * pi)), 1e-3 * err[0] + 1e-9);
}

double damped_exact(double t, double zeta) {
  const double wd = std::sqrt(1 - zeta * zeta);
  return v0 / wd * std::exp(-zeta * t) * std::sin(wd * t);
}

void expect_damped(const std::vector<Sample>& path, double zeta) {
  double worst = 0;
  for (const auto& p : path) worst = std::max(worst, std::abs(p.u - damped_exact(p.t, zeta)) / v0);
  // 400 steps per period: the phase error over 5 periods is ~ 10 pi (2 pi/400)^2/12 = 6e-4.
  EXPECT_LT(worst, 2e-3);
  // Logarithmic decrement from the amplitudes one damped period apart.
  const double Td = 2 * pi / std::sqrt(1 - zeta * zeta);
  auto amplitude_near = [&](double t) {
    double a = 0;
    for (const auto& p : path)
      if (std::abs(p.t - t) < 0.25 * Td) a = std::max(a, std::abs(p.u));
    return a;
  };
  const double delta = std::log(amplitude_near(0.25 * Td) / amplitude_near(3.25 * Td)) / 3.0;
  const double zeta_measured = delta / std::sqrt(4 * pi * pi + delta * delta);
  std::printf("damping ratio from the logarithmic decrement: %.6f (expected %.6f); max |u - u_exact|/v0 = %.2e\n",
              zeta_measured, zeta, worst);
  EXPECT_NEAR(zeta_measured, zeta, 1e-3 * zeta + 1e-5);
}

TEST(NewmarkOscillator, DampingRatioOfTheLowestModeMatchesTheDecay) {
  // damping.ratio with the frequency found by inverse iteration (omega1 = 1).
  const double zeta = 0.05;
  const auto path = run("t_end: " + str(10 * pi) + ", dt: " + str(2 * pi / 400) +
                        ", adaptive: false, damping: {ratio: 0.05}",
                        "damped_ratio");
  expect_damped(path, zeta);
}

TEST(NewmarkOscillator, StiffnessProportionalDampingMatchesTheDecay) {
  // zeta(omega) = a1 omega / 2: a1 = 0.1 gives 0.05 at omega = 1.
  const auto path = run("t_end: " + str(10 * pi) + ", dt: " + str(2 * pi / 400) +
                        ", adaptive: false, damping: {stiffness: 0.1}",
                        "damped_stiffness");
  expect_damped(path, 0.05);
}

TEST(NewmarkOscillator, DampingWorkAccountsForTheLostEnergy) {
  // dynamics.csv (the `dynamics` observer, through run_scene as the CLI runs it): kinetic +
  // internal + damping work stays at the initial energy m v0^2 / 2 (trapezoidal work of C v
  // over each step is exact for CAA on a linear system).
  const std::string dir = test_dir("damping_work");
  {
    tendril::Registry registry;
    tendril::PluginLoader loader(registry);
    tendril::SceneOptions options;
    options.output_dir = dir;
    auto s = tendril::load_scene_text(
        scene("t_end: " + str(10 * pi) + ", dt: " + str(2 * pi / 100) + ", adaptive: false, rho_infinity: 1, damping: {mass: 0.1}") +
            "observers: [{type: dynamics}]\n",
        "oscillator.yaml", options, loader);
    tendril::run_scene(*s, loader, false);
  }
  std::ifstream in(dir + "/dynamics.csv");
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "step,t,dt,newton_iterations,kinetic,internal,work_external,work_damping,balance,error_estimate");
  const double E0 = 0.5 * v0 * v0;
  double worst = 0, last_work = 0, last_energy = 0;
  while (std::getline(in, line)) {
    std::vector<double> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(std::stod(cell));
    ASSERT_EQ(c.size(), 10u);
    const double kinetic = c[4], internal = c[5], work_damping = c[7];
    worst = std::max(worst, std::abs(kinetic + internal + work_damping - E0) / E0);
    last_work = work_damping;
    last_energy = kinetic + internal;
  }
  std::printf("damping work %.4e of E0 = %.4e dissipated (energy left %.4e); max balance error %.2e\n", last_work, E0,
              last_energy, worst);
  // zeta = a0 / (2 omega) = 0.05: after 5 periods the energy is down by about exp(-2 zeta t) = 0.043.
  EXPECT_NEAR(last_energy / E0, std::exp(-2 * 0.05 * 10 * pi), 0.01);
  EXPECT_LT(worst, 1e-8);
}

TEST(NewmarkBasics, ConstantForceOnAFreeBodyIsExact) {
  // A free bar pushed by equal forces at both ends translates rigidly with a = F/m; Newmark is
  // exact for constant acceleration at any step, once a0 is taken from the equation of motion.
  // m = rho A L / 2 = 0.5 per node, F = 2 N: a = 4 m/s^2, u(t) = 2 t^2.
  Scene s(R"(
bodies:
  - name: bar
    element: truss
    mesh: {generator: explicit, nodes: [[0, 0, 0], [1, 0, 0]], cells: [[0, 1]]}
    material: {E: 100, density: 1.0}
    section: {A: 1.0}
    loads:
      - {nodes: [0, 1], force: [0, 2, 0]}
integrator: {type: newmark, dt: 0.25, t_end: 2, adaptive: false}
)");
  double worst = 0;
  s.run(test_dir("constant_force"), [&](const tendril::Model& m, const tendril::StepInfo& info) {
    const double t = info.time;
    for (int n = 0; n < 2; ++n) {
      worst = std::max(worst, std::abs(m.state().x[3 * n + 1] - 2 * t * t));
      worst = std::max(worst, std::abs(m.state().v[3 * n + 1] - 4 * t));
      worst = std::max(worst, std::abs(m.state().a[3 * n + 1] - 4));
    }
  });
  EXPECT_LT(worst, 1e-12);
}

TEST(NewmarkBasics, ModifiedNewtonFactorizesOncePerStep) {
  // On the linear oscillator one correction with the step's first factorization solves the
  // step; modified Newton must give the full-Newton trajectory with one factorization per step
  // (plus the initial acceleration's).
  const std::string common = "t_end: " + str(4 * pi) + ", dt: " + str(2 * pi / 40) + ", adaptive: false";
  Scene full(scene(common));
  auto run_full = full.run(test_dir("newton_full"));
  Scene modified(scene(common + ", newton: modified"));
  auto run_mod = modified.run(test_dir("newton_modified"));
  const int steps = run_mod->stats().steps;
  EXPECT_EQ(steps, 80);
  EXPECT_EQ(run_mod->stats().factorizations, steps + 1);
  EXPECT_GT(run_full->stats().factorizations, run_mod->stats().factorizations);
  EXPECT_NEAR(modified.model().state().x[3], full.model().state().x[3], 1e-9 * v0);
}

}  // namespace
