// The co-rotational kinematics of one element on its own: the gradient is the derivative of
// the energy and the tangent the (symmetrised) derivative of the gradient under the kernel's
// chart (x + a, exp(phi) R), checked by central differences on random states; and a rigid
// motion of any reference configuration costs no energy and no force.
#include <random>

#include <gtest/gtest.h>

#include "corotational.hpp"

namespace tendril::beam {
namespace {

struct ElementSetup {
  Vec3 X1, X2;
  Mat3 Q1, Q2, C1, C2;
  double L0;
};

Vec3 random_vector(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  return Vec3(n(rng), n(rng), n(rng));
}

// An oblique element whose reference triads are tilted away from the chord (a curved and
// twisted reference).
ElementSetup make_setup(std::mt19937_64& rng) {
  ElementSetup s;
  s.L0 = 0.8;
  s.X1 = random_vector(rng, 0.3);
  s.X2 = s.X1 + s.L0 * Vec3(0.6, 0.3, -0.2).normalized();
  Mat3 base = reference_element_frame(s.X1, s.X2, Mat3::Identity(), Mat3::Identity());
  s.Q1 = rotation_exp(random_vector(rng, 0.2)) * base;
  s.Q2 = rotation_exp(random_vector(rng, 0.2)) * base;
  const Mat3 E0 = reference_element_frame(s.X1, s.X2, s.Q1, s.Q2);
  s.C1 = s.Q1.transpose() * E0;
  s.C2 = s.Q2.transpose() * E0;
  return s;
}

double total(const CorotationalResult& r) { return r.energy[0] + r.energy[1] + r.energy[2] + r.energy[3]; }

// Thick, anisotropic section so that every term (shear, torsion, two bending planes) counts.
const SectionStiffness kSection{40.0, 0.7, 1.3, 0.9, 5.0};

void check_derivatives(double rotation_scale, double position_scale, unsigned seed) {
  std::mt19937_64 rng(seed);
  const ElementSetup s = make_setup(rng);
  const double L = 1.07 * s.L0;  // grown: the reference is not the current stress-free state
  const LocalBeam local(kSection, L);
  const Mat3 G = rotation_exp(random_vector(rng, 1.0));
  const Vec3 c = random_vector(rng, 1.0);
  const Vec3 x1 = G * s.X1 + c + random_vector(rng, position_scale);
  const Vec3 x2 = G * s.X2 + c + random_vector(rng, position_scale);
  const Mat3 R1 = rotation_exp(random_vector(rng, rotation_scale)) * G * s.Q1;
  const Mat3 R2 = rotation_exp(random_vector(rng, rotation_scale)) * G * s.Q2;

  CorotationalResult r;
  evaluate_corotational(x1, x2, R1, R2, s.C1, s.C2, local, L, true, true, r);
  auto at = [&](const Vec12& xi, CorotationalResult& o) {
    evaluate_corotational(x1 + xi.segment<3>(0), x2 + xi.segment<3>(6), rotation_exp(xi.segment<3>(3)) * R1,
                          rotation_exp(xi.segment<3>(9)) * R2, s.C1, s.C2, local, L, true, false, o);
  };
  const double h = 1e-6;
  Vec12 g_fd;
  Mat12 J;
  for (int j = 0; j < 12; ++j) {
    Vec12 xi = Vec12::Zero();
    xi(j) = h;
    CorotationalResult p, m;
    at(xi, p);
    at(-xi, m);
    g_fd(j) = (total(p) - total(m)) / (2 * h);
    J.col(j) = (p.gradient - m.gradient) / (2 * h);
  }
  const Mat12 J_sym = 0.5 * (J + J.transpose());
  EXPECT_LT((g_fd - r.gradient).norm(), 1e-7 * r.gradient.norm());
  EXPECT_LT((J_sym - r.tangent).norm(), 1e-7 * r.tangent.norm());
  EXPECT_EQ((r.tangent - r.tangent.transpose()).norm(), 0.0);
  // The translational block needs no symmetrisation: there the raw Jacobian is the Hessian.
  for (int a : {0, 6})
    for (int b : {0, 6})
      EXPECT_LT((J.block<3, 3>(a, b) - r.tangent.block<3, 3>(a, b)).norm(), 1e-7 * r.tangent.norm());
}

TEST(Corotational, DerivativesAtModerateDeformation) {
  for (unsigned seed = 1; seed <= 5; ++seed) check_derivatives(0.3, 0.05, seed);
}

TEST(Corotational, DerivativesAtLargeLocalRotations) {
  // Local rotations around 1 rad: the closed-form branch of T^{-1} and its derivative.
  for (unsigned seed = 11; seed <= 15; ++seed) check_derivatives(1.0, 0.1, seed);
}

TEST(Corotational, DerivativesAtTinyLocalRotations) {
  // Local rotations ~1e-4 rad: the series branch (the linear regime Newton starts from).
  for (unsigned seed = 21; seed <= 25; ++seed) check_derivatives(1e-4, 1e-5, seed);
}

TEST(Corotational, RigidMotionOfTheReferenceIsStressFree) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const ElementSetup s = make_setup(rng);
    const LocalBeam local(kSection, s.L0);
    const Mat3 G = rotation_exp(random_vector(rng, 2.0));
    const Vec3 c = random_vector(rng, 1.0);
    CorotationalResult r;
    evaluate_corotational(G * s.X1 + c, G * s.X2 + c, G * s.Q1, G * s.Q2, s.C1, s.C2, local, s.L0, true, true, r);
    EXPECT_LT(std::fabs(total(r)), 1e-24);
    EXPECT_LT(r.gradient.norm(), 1e-12);
    // The tangent there is positive semi-definite with exactly the 6 rigid modes in its kernel.
    Eigen::SelfAdjointEigenSolver<Mat12> eig(r.tangent);
    const double top = eig.eigenvalues().maxCoeff();
    for (int k = 0; k < 6; ++k) EXPECT_LT(std::fabs(eig.eigenvalues()(k)), 1e-10 * top);
    EXPECT_GT(eig.eigenvalues()(6), 1e-6 * top);
  }
}

TEST(RotationTools, TangentBetaBranchesAgree) {
  // The series and the closed form of beta(t) and beta'(t)/t meet continuously at t = 0.3.
  double b0, d0, b1, d1;
  tangent_beta(0.3 - 1e-12, b0, d0);
  tangent_beta(0.3 + 1e-12, b1, d1);
  EXPECT_NEAR(b0, b1, 1e-13);
  EXPECT_NEAR(d0, d1, 1e-11);
  // beta(pi) = 1/pi^2 since (t/2) cot(t/2) vanishes at t = pi.
  tangent_beta(M_PI, b0, d0);
  EXPECT_NEAR(b0, 1.0 / (M_PI * M_PI), 1e-15);
}

TEST(RotationTools, LogInvertsExp) {
  std::mt19937_64 rng(3);
  for (double scale : {1e-9, 1e-4, 0.5, 1.5}) {
    const Vec3 v = random_vector(rng, scale);
    if (v.norm() >= M_PI) continue;
    EXPECT_LT((rotation_log(rotation_exp(v)) - v).norm(), 1e-15 + 1e-13 * v.norm());
  }
}

}  // namespace
}  // namespace tendril::beam
