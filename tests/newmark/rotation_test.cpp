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

// An L-shaped body (two arms of a bent beam) has three distinct principal moments of inertia.
// Spun about the intermediate axis with a 1 % perturbation it tumbles (the axis flips, Euler's
// equations: the intermediate axis is unstable), while its angular momentum stays constant.
TEST(NewmarkRotation, IntermediateAxisTumblesWithAngularMomentumKept) {
  const std::string body = R"(
bodies:
  - name: ell
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0, 0, 0], [0.25, 0, 0], [0.5, 0, 0], [0.5, 0.125, 0], [0.5, 0.25, 0]],
           cells: [[0, 1], [1, 2], [2, 3], [3, 4]]}
    section: {type: general, EA: 1.0e5, EI1: 1000, EI2: 1000, GJ: 1000, kGA: 1.0e5, rhoA: 1.0, rhoI: 1.0e-4}
)";
  // Lumped masses (rhoA L_e / 2 per element end); the rotary inertia (rhoI L_e) is negligible
  // next to the arms' (1e-4 vs 1e-2 kg m^2) and left out of the axes (not of the momentum).
  const double le[4] = {0.25, 0.25, 0.125, 0.125};
  const Eigen::Vector3d X[5] = {{0, 0, 0}, {0.25, 0, 0}, {0.5, 0, 0}, {0.5, 0.125, 0}, {0.5, 0.25, 0}};
  double m[5] = {0, 0, 0, 0, 0};
  for (int e = 0; e < 4; ++e) m[e] += 0.5 * le[e], m[e + 1] += 0.5 * le[e];
  double M = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < 5; ++i) M += m[i], c += m[i] * X[i];
  c /= M;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d r = X[i] - c;
    I += m[i] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d e1 = eig.eigenvectors().col(0), e2 = eig.eigenvectors().col(1);
  ASSERT_GT(eig.eigenvalues()[1] - eig.eigenvalues()[0], 0.1 * eig.eigenvalues()[1]);
  ASSERT_GT(eig.eigenvalues()[2] - eig.eigenvalues()[1], 0.1 * eig.eigenvalues()[1]);
  const Eigen::Vector3d w = 2 * pi * (e2 + 0.01 * e1);
  auto v3 = [](const Eigen::Vector3d& v) {
    return "[" + tendril::format_double(v[0]) + ", " + tendril::format_double(v[1]) + ", " + tendril::format_double(v[2]) + "]";
  };
  Scene s(body + "integrator: {type: newmark, t_end: 8, dt: 0.002, adaptive: false, initial: {angular_velocity: " + v3(w) +
          ", center: " + v3(c) + "}}\n");
  Eigen::Vector3d L0;
  double drift = 0, min_along = 1e300;
  s.run(test_dir("tumble"), [&](const tendril::Model& md, const tendril::StepInfo& info) {
    const auto& st = md.state();
    Eigen::Vector3d L = Eigen::Vector3d::Zero();
    for (int n = 0; n < 5; ++n) {
      const int f = md.node_first_dof(n);
      const Eigen::Vector3d x(st.x[3 * n], st.x[3 * n + 1], st.x[3 * n + 2]), v(st.v[f], st.v[f + 1], st.v[f + 2]);
      const Eigen::Vector3d wn(st.v[f + 3], st.v[f + 4], st.v[f + 5]);
      const double* q = st.q.data() + 4 * n;
      const double* Q = md.reference_orientations().data() + 4 * n;
      const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
      const double share = (n == 0 || n == 4) ? 0.5 * le[n == 0 ? 0 : 3] : 0.5 * (le[n - 1] + le[n]);
      const Eigen::Matrix3d J = Eigen::Vector3d(2e-4, 1e-4, 1e-4).asDiagonal() * share;
      L += m[n] * x.cross(v) + R * J * R.transpose() * wn;
      if (n == 2) {  // the body's rotation ~ R Q^T at the corner node: the current e2 axis
        const Eigen::Matrix3d Rb = R * Eigen::Quaterniond(Q[0], Q[1], Q[2], Q[3]).toRotationMatrix().transpose();
        min_along = std::min(min_along, wn.dot(Rb * e2) / (2 * pi));
      }
    }
    if (info.step == 0) L0 = L;
    drift = std::max(drift, (L - L0).norm() / L0.norm());
  });
  std::printf("intermediate axis: omega along e2 reached %.3f of its start (flip: < 0); max |dL|/|L| = %.2e\n", min_along,
              drift);
  EXPECT_LT(min_along, -0.5);  // the spin axis turned over
  EXPECT_LT(drift, 5e-3);
}

}  // namespace
