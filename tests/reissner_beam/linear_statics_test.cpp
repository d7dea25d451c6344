// Linear statics at the stress-free reference: the tangent there is the exact Timoshenko
// stiffness (Reddy 1997), so a cantilever of any number of elements reproduces the
// closed-form tip response of shear-deformable beam theory to round-off:
//   tip load P:    w = P L^3 / (3 EI) + P L / (kGA),  rotation P L^2 / (2 EI)
//   tip moment M:  w = M L^2 / (2 EI),  rotation M L / EI
//   axial force F: u = F L / EA;  torque T: twist T L / GJ.
#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "corotational.hpp"

namespace tendril::beam {
namespace {

// Assembles the tangent of n straight elements along x at the reference (triads = identity)
// and solves for the tip response to a tip load vector (6 components) with node 0 clamped.
Eigen::Matrix<double, 6, 1> tip_response(const SectionStiffness& s, double L, int n,
                                         const Eigen::Matrix<double, 6, 1>& tip_load) {
  const int dofs = 6 * (n + 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dofs, dofs);
  const double Le = L / n;
  const LocalBeam local(s, Le);
  const Mat3 I = Mat3::Identity();
  for (int e = 0; e < n; ++e) {
    CorotationalResult r;
    evaluate_corotational(Vec3(e * Le, 0, 0), Vec3((e + 1) * Le, 0, 0), I, I, I, I, local, Le, true, true, r);
    K.block<12, 12>(6 * e, 6 * e) += r.tangent;
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs);
  f.tail<6>() = tip_load;
  const Eigen::VectorXd d = K.bottomRightCorner(dofs - 6, dofs - 6).ldlt().solve(f.tail(dofs - 6));
  return d.tail<6>();
}

class LinearCantilever : public ::testing::TestWithParam<int> {};

TEST_P(LinearCantilever, MatchesTimoshenkoTheory) {
  const int n = GetParam();
  // A thick, anisotropic beam: shear adds ~20 % to the deflection, so locking would show.
  const SectionStiffness s{.EA = 2.0e6, .GJ = 350.0, .EI1 = 500.0, .EI2 = 800.0, .kGA = 1.0e4};
  const double L = 0.9;
  using V6 = Eigen::Matrix<double, 6, 1>;
  auto near = [](double a, double b) { EXPECT_NEAR(a, b, 1e-11 * std::fabs(b)); };

  const double P = 3.0;
  V6 load = V6::Zero();
  load(1) = P;  // along y: bending about z (EI2)
  V6 d = tip_response(s, L, n, load);
  near(d(1), P * L * L * L / (3 * s.EI2) + P * L / s.kGA);
  near(d(5), P * L * L / (2 * s.EI2));
  load.setZero();
  load(2) = P;  // along z: bending about y (EI1); the rotation about y is negative
  d = tip_response(s, L, n, load);
  near(d(2), P * L * L * L / (3 * s.EI1) + P * L / s.kGA);
  near(d(4), -P * L * L / (2 * s.EI1));

  const double M = 2.0;
  load.setZero();
  load(5) = M;
  d = tip_response(s, L, n, load);
  near(d(1), M * L * L / (2 * s.EI2));
  near(d(5), M * L / s.EI2);

  load.setZero();
  load(0) = 10.0;
  load(3) = 4.0;
  d = tip_response(s, L, n, load);
  near(d(0), 10.0 * L / s.EA);
  near(d(3), 4.0 * L / s.GJ);
}

INSTANTIATE_TEST_SUITE_P(Elements, LinearCantilever, ::testing::Values(1, 4));

TEST(LocalTimoshenko, ShearParameterAndEnergySplit) {
  // One plane, pure symmetric end rotations theta1 = theta2 = t (constant shear force):
  // U = 6 EI t^2 / (L (1 + Phi)), of which shear Phi / (1 + Phi); antisymmetric rotations
  // (constant curvature) carry no shear. Phi = 12 EI / (kGA L^2).
  const SectionStiffness s{1.0, 1.0, 3.0, 3.0, 50.0};
  const double L = 0.7, phi = 12 * 3.0 / (50.0 * L * L), t = 0.01;
  const LocalBeam local(s, L);
  Vec7 d = Vec7::Zero();
  d(2) = d(5) = t;
  double e[4];
  local.energies(d, local.K * d, e);
  const double U = 6 * 3.0 * t * t / (L * (1 + phi));
  EXPECT_NEAR(e[0] + e[3], U, 1e-15);
  EXPECT_NEAR(e[3], U * phi / (1 + phi), 1e-15);
  d(5) = -t;
  local.energies(d, local.K * d, e);
  EXPECT_NEAR(e[3], 0.0, 1e-18);
  EXPECT_NEAR(e[0], 0.5 * 3.0 * (2 * t / L) * (2 * t / L) * L, 1e-15);  // EI kappa^2 L / 2
}

}  // namespace
}  // namespace tendril::beam
