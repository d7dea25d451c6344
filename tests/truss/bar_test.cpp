// The bar's mechanics against the St. Venant–Kirchhoff closed form and against finite
// differences of its own energy.
#include <cmath>

#include <gtest/gtest.h>

#include "bar.hpp"

namespace {

using tendril::truss::evaluate_bar;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// Uniaxial SVK: for stretch λ = l/L the Green–Lagrange strain is (λ²-1)/2, the second
// Piola–Kirchhoff stress E_mod(λ²-1)/2, and the force the bar transmits
// N = A·λ·S = E_mod A λ (λ²-1)/2 (first Piola–Kirchhoff stress times the reference area).
double svk_axial_force(double EA, double stretch) {
  return EA * stretch * (stretch * stretch - 1.0) / 2.0;
}

TEST(Bar, AxialForceMatchesClosedFormForStretch) {
  const double EA = 2.0e11 * 1.0e-4, L = 1.7;
  const Eigen::Vector3d xa(0.3, -0.2, 1.0), dir = Eigen::Vector3d(1, 2, -2).normalized();
  for (double stretch : {0.5, 0.9, 1.0, 1.001, 1.3, 2.0}) {
    const Eigen::Vector3d xb = xa + stretch * L * dir;
    const auto bar = evaluate_bar(xa, xb, EA, L * L, true, false);
    const double N = svk_axial_force(EA, stretch);
    EXPECT_NEAR(bar.strain, (stretch * stretch - 1) / 2, 1e-14);
    EXPECT_NEAR(bar.axial_force, N, 1e-12 * EA);
    // The nodal gradient at b is the transmitted force along the bar; at a it is opposite.
    const Eigen::Vector3d gb = bar.gradient.tail<3>(), ga = bar.gradient.head<3>();
    EXPECT_NEAR((gb - N * dir).norm(), 0.0, 1e-12 * EA);
    EXPECT_NEAR((ga + gb).norm(), 0.0, 1e-12 * EA);
    EXPECT_NEAR(bar.energy, 0.5 * EA * L * std::pow((stretch * stretch - 1) / 2, 2), 1e-12 * EA * L);
  }
}

TEST(Bar, GradientAndTangentMatchFiniteDifferences) {
  const double EA = 3.0e5, L = 0.8;
  const Eigen::Vector3d xa(0.1, 0.2, -0.1), xb(0.7, 0.5, 0.25);
  const auto bar = evaluate_bar(xa, xb, EA, L * L, true, true);
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    Vec6 q;
    q << xa, xb;
    Vec6 qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const auto bp = evaluate_bar(qp.head<3>(), qp.tail<3>(), EA, L * L, true, false);
    const auto bm = evaluate_bar(qm.head<3>(), qm.tail<3>(), EA, L * L, true, false);
    // Central differences are exact to O(h²); scales: |g| ~ EA·E, |K| ~ EA/L.
    EXPECT_NEAR((bp.energy - bm.energy) / (2 * h), bar.gradient[i], 1e-6 * EA);
    const Vec6 column = (bp.gradient - bm.gradient) / (2 * h);
    EXPECT_LT((column - bar.tangent.col(i)).norm(), 1e-6 * EA / L) << "column " << i;
  }
  EXPECT_LT((bar.tangent - bar.tangent.transpose()).norm(), 1e-12 * EA / L);
}

TEST(Bar, UnstressedBarHasOnlyAxialStiffness) {
  // At zero strain the geometric part vanishes: K_bb = (EA/L) e eᵀ (the linear bar).
  const double EA = 1.0, L = 2.0;
  const Eigen::Vector3d xa(0, 0, 0), xb(0, 0, 2.0);
  const auto bar = evaluate_bar(xa, xb, EA, L * L, true, true);
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected(2, 2) = EA / L;
  EXPECT_LT((bar.tangent.bottomRightCorner<3, 3>() - expected).norm(), 1e-15);
  EXPECT_EQ(bar.gradient.norm(), 0.0);
}

TEST(Bar, UndeformedObliqueBarIsExactlyStressFree) {
  // The reference length is passed squared, so no rounding error turns into a strain.
  const Eigen::Vector3d xa(0.1, 0.7, -0.3), xb(-0.45, 0.123, 0.9);
  const auto bar = evaluate_bar(xa, xb, 1e9, (xb - xa).squaredNorm(), true, false);
  EXPECT_EQ(bar.strain, 0.0);
  EXPECT_EQ(bar.energy, 0.0);
  EXPECT_EQ(bar.gradient.norm(), 0.0);
}

}  // namespace
