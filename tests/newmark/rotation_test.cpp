// Free rigid-body rotation of a straight Reissner beam (no supports, no loads): the spatial
// angular momentum L = sum_i m_i x_i x v_i + R_i J_i Omega_i must stay constant. The masses
// are computed here from the section data, independently of the integrator: lumped
// rhoA L_e / 2 per element end, and rotary inertia diag(2 rhoI, rhoI, rhoI) L_e / 2 about the
// node's directors (d1 along the beam).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "dynamics_harness.hpp"

namespace {

using tendril::dyntest::Scene;
using tendril::dyntest::test_dir;
constexpr double pi = std::numbers::pi;
constexpr double rhoA = 1.0, rhoI = 0.02, Le = 0.25;
constexpr int nodes = 5;

std::string scene(const std::string& omega, const std::string& extra) {
  return R"(
bodies:
  - name: rod
    element: reissner_beam
    mesh: {generator: line, start: [-0.5, 0, 0], end: [0.5, 0, 0], elements: 4}
    section: {type: general, EA: 1.0e4, EI1: 100, EI2: 100, GJ: 100, kGA: 1.0e4, rhoA: 1.0, rhoI: 0.02}
integrator: {type: newmark, initial: {angular_velocity: )" + omega + "}, " + extra + "}\n";
}

Eigen::Vector3d angular_momentum(const tendril::Model& m) {
  const auto& st = m.state();
  Eigen::Vector3d L = Eigen::Vector3d::Zero();
  for (int n = 0; n < nodes; ++n) {
    const double share = (n == 0 || n == nodes - 1) ? 0.5 * Le : Le;
    const int f = m.node_first_dof(n);
    const Eigen::Vector3d x(st.x[3 * n], st.x[3 * n + 1], st.x[3 * n + 2]);
    const Eigen::Vector3d v(st.v[f], st.v[f + 1], st.v[f + 2]), w(st.v[f + 3], st.v[f + 4], st.v[f + 5]);
    const double* q = st.q.data() + 4 * n;
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    const Eigen::Matrix3d J = Eigen::Vector3d(2 * rhoI, rhoI, rhoI).asDiagonal() * share;
    L += rhoA * share * x.cross(v) + R * J * R.transpose() * w;
  }
  return L;
}

// Largest |L(t) - L(0)| / |L(0)| over the first and the second half of the run.
struct Drift { double first = 0, second = 0; double max() const { return std::max(first, second); } };

Drift momentum_drift(const std::string& omega, double dt, const std::string& dir) {
  Scene s(scene(omega, "t_end: 10, adaptive: false, dt: " + tendril::format_double(dt)));
  Eigen::Vector3d L0;
  Drift d;
  s.run(test_dir(dir), [&](const tendril::Model& m, const tendril::StepInfo& info) {
    const Eigen::Vector3d L = angular_momentum(m);
    if (info.step == 0) L0 = L;
    double& slot = info.time <= 5.0 ? d.first : d.second;
    slot = std::max(slot, (L - L0).norm() / L0.norm());
  });
  return d;
}

// CAA with the Simo & Vu-Quoc update is not an exactly momentum-conserving scheme for
// nonlinear elastodynamics (Simo & Tarnow 1992): the momentum error is a discretization
// error. What must hold: it is small, falls at second order with dt, and does not grow
// over the revolutions (no secular drift).
void expect_conserved(const std::string& omega, const std::string& name) {
  const Drift coarse = momentum_drift(omega, 0.01, name + "_1"), fine = momentum_drift(omega, 0.005, name + "_2");
  const double rate = std::log2(coarse.max() / fine.max());
  std::printf("%s, 10 revolutions: max |dL|/|L| = %.2e (dt 0.01: first 5 s %.2e, last 5 s %.2e), %.2e (dt 0.005), rate %.2f\n",
              name.c_str(), coarse.max(), coarse.first, coarse.second, fine.max(), rate);
  EXPECT_LT(coarse.max(), 5e-3);
  EXPECT_GT(rate, 1.7);
  EXPECT_LT(fine.second, 1.5 * fine.first + 1e-12);  // bounded, not growing
}

TEST(NewmarkRotation, SpinAboutAPrincipalAxisKeepsAngularMomentum) {
  // About z (largest inertia, stable). The rod starts undeformed with a rigid velocity field,
  // so it stretches under the centrifugal load and breathes axially while it spins.
  expect_conserved("[0, 0, 6.283185307179586]", "principal-axis spin");
}

TEST(NewmarkRotation, PrecessingBodyKeepsAngularMomentum) {
  // Spin about the rod's own axis plus a tumble: Omega is not an eigenvector of J, the
  // gyroscopic moment Omega x J Omega drives precession.
  expect_conserved("[3, 0, 6.283185307179586]", "precessing body");
}

}  // namespace
