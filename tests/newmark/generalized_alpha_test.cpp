// Generalized-alpha (Chung & Hulbert 1993) on the linear one-DOF oscillator of
// oscillator_test.cpp (omega = 1): second-order global error for every rho_infinity, the
// spectral radius rho_infinity on an unresolved mode (h omega = 1e4), rho_infinity = 1 as the
// constant average acceleration rule, and the scheme's keys.
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "dynamics_harness.hpp"
#include <tendril/error.hpp>
#include <tendril_test/dynamics_scenes.hpp>

namespace {

using tendril::dyntest::Scene;
using tendril::dyntest::test_dir;
constexpr double v0 = 1e-5;
constexpr double pi = std::numbers::pi;

std::string str(double v) { return tendril::format_double(v); }

std::vector<double> displacements(const std::string& settings, const std::string& dir) {
  Scene s(tendril::testing::two_bar_oscillator("newmark", settings));
  std::vector<double> u;
  s.run(test_dir(dir), [&](const tendril::Model& m, const tendril::StepInfo&) { u.push_back(m.state().x[3] - 1.0); });
  return u;
}

TEST(GeneralizedAlpha, GlobalErrorIsSecondOrderForEveryRhoInfinity) {
  for (double rho : {0.0, 0.5, 0.9}) {
    std::vector<double> err;
    for (int per_period : {80, 160, 320}) {
      const auto u = displacements("t_end: " + str(4 * pi) + ", dt: " + str(2 * pi / per_period) +
                                       ", adaptive: false, rho_infinity: " + str(rho),
                                   "ga_rate");
      err.push_back(std::abs(u.back() - v0 * std::sin(4 * pi)) / v0);
    }
    for (std::size_t i = 1; i < err.size(); ++i) {
      const double rate = std::log2(err[i - 1] / err[i]);
      std::printf("rho_infinity %.1f: dt = T/%d -> T/%d: error %.3e -> %.3e, rate %.3f\n", rho, 80 << (i - 1), 80 << i,
                  err[i - 1], err[i], rate);
      EXPECT_NEAR(rate, 2.0, 0.1) << "rho_infinity " << rho << ", refinement " << i;
    }
  }
}

// The spectral radius of the one-step map, measured from the run: the displacements of a
// linear 1-DOF system under a 3-dimensional one-step map (u, v, ah) obey
// u_n+3 = c2 u_n+2 + c1 u_n+1 + c0 u_n with the map's characteristic polynomial; fitted by
// least squares, its largest root in modulus.
double spectral_radius(const std::vector<double>& u) {
  const int rows = int(u.size()) - 3;
  Eigen::MatrixXd A(rows, 3);
  Eigen::VectorXd b(rows);
  for (int n = 0; n < rows; ++n) {
    const double s = 1.0 / std::max({std::abs(u[n]), std::abs(u[n + 1]), std::abs(u[n + 2]), std::abs(u[n + 3])});
    A.row(n) << s * u[n], s * u[n + 1], s * u[n + 2];
    b[n] = s * u[n + 3];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  Eigen::Matrix3d companion;
  companion << c[2], c[1], c[0], 1, 0, 0, 0, 1, 0;
  double r = 0;
  for (const auto& l : companion.eigenvalues()) r = std::max(r, std::abs(l));
  return r;
}

TEST(GeneralizedAlpha, UnresolvedModeIsDampedByRhoInfinityPerStep) {
  // h omega = 1e4: Chung & Hulbert's spectral radius is rho_infinity + O((h omega)^-2).
  for (double rho : {0.3, 0.6, 0.9}) {
    const double h = 1e4;
    const auto u = displacements("t_end: " + str(12 * h) + ", dt: " + str(h) + ", adaptive: false, rho_infinity: " + str(rho),
                                 "ga_radius");
    ASSERT_EQ(u.size(), 13u);
    const double r = spectral_radius(u);
    std::printf("rho_infinity %.1f: measured spectral radius at h omega = 1e4: %.5f\n", rho, r);
    EXPECT_NEAR(r, rho, 1e-2) << "rho_infinity " << rho;
  }
  // Constant average acceleration keeps the amplitude of every mode: radius 1.
  const auto u = displacements("t_end: 12.0e4, dt: 1.0e4, adaptive: false, rho_infinity: 1", "ga_radius_caa");
  EXPECT_NEAR(spectral_radius(u), 1.0, 1e-2);
}

TEST(GeneralizedAlpha, RhoInfinityOneIsTheAverageAccelerationRule) {
  const std::string common = "t_end: " + str(4 * pi) + ", dt: " + str(2 * pi / 20) + ", adaptive: false";
  const auto ga = displacements(common + ", rho_infinity: 1", "ga_one");
  const auto caa = displacements(common + ", beta: 0.25, gamma: 0.5", "ga_caa");
  ASSERT_EQ(ga.size(), caa.size());
  for (std::size_t i = 0; i < ga.size(); ++i) EXPECT_NEAR(ga[i], caa[i], 1e-12 * v0) << "step " << i;
}

TEST(GeneralizedAlpha, RhoInfinityAndBetaTogetherAreRefusedWithTheKey) {
  try {
    Scene s(tendril::testing::two_bar_oscillator("newmark", "dt: 0.1, rho_infinity: 0.5, beta: 0.3"));
    FAIL() << "accepted";
  } catch (const tendril::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rho_infinity"), std::string::npos) << e.what();
  }
}

}  // namespace
