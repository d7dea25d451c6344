// Euler buckling of a slender column: the consistent tangent (with its geometric terms) at the
// straight compressed equilibrium becomes singular at the critical load. Bisection on the
// load for the sign change of the tangent's smallest eigenvalue gives the discrete critical
// load, compared with Euler's pi^2 EI / (K L)^2 (K = 2 clamped-free, K = 1 pinned-pinned).
// r / L = 1/200: shear (Engesser) and axial shortening shift it by < 1e-4.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "beam_fixture.hpp"

namespace tendril::beam::testing {
namespace {

constexpr double kPi = std::numbers::pi;

BeamProperties column_section(double E, double r) {
  BeamProperties p;
  const double nu = 0.3, G = E / (2 * (1 + nu)), kappa = 6 * (1 + nu) / (7 + 6 * nu);
  const double A = kPi * r * r, I = kPi * std::pow(r, 4) / 4;
  p.stiffness = {E * A, G * 2 * I, E * I, E * I, kappa * G * A};
  return p;
}

double smallest_eigenvalue(const SparseMatrix& K) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(K.n, K.n);
  for (int j = 0; j < K.n; ++j)
    for (int p = K.col_ptr[j]; p < K.col_ptr[j + 1]; ++p) D(K.row[p], j) = D(j, K.row[p]) = K.value[p];
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(D, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

enum class Support { ClampedFree, PinnedPinned };

double critical_load(Support support, int n, double E, double r, double L) {
  BeamFixture f(straight_mesh(Vec3::Zero(), Vec3(L, 0, 0), n), column_section(E, r));
  if (support == Support::ClampedFree) {
    f.fix_all(0);
  } else {
    f.fix(0, {0, 1, 2, 3});  // pin (and no spinning about the axis)
    f.fix(n, {1, 2});        // roller
  }
  f.load(n, 0, -1.0);  // compressive P = t
  f.finalize();
  const double I = kPi * std::pow(r, 4) / 4;
  const double K = support == Support::ClampedFree ? 2.0 : 1.0;
  const double euler = kPi * kPi * E * I / (K * K * L * L);
  auto lambda_min = [&](double P) {
    f.solve(P, 1e-9 * euler);
    return smallest_eigenvalue(f.system->tangent());
  };
  double lo = 0.8 * euler, hi = 1.2 * euler;
  EXPECT_GT(lambda_min(lo), 0.0);
  EXPECT_LT(lambda_min(hi), 0.0);
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (lambda_min(mid) > 0 ? lo : hi) = mid;
  }
  const double ratio = 0.5 * (lo + hi) / euler;
  std::printf("%s, %d elements: P_cr / Euler = %.6f\n", support == Support::ClampedFree ? "clamped-free" : "pinned-pinned",
              n, ratio);
  return ratio;
}

TEST(EulerBuckling, ClampedFreeWithin05PercentAt16Elements) {
  const double ratio = critical_load(Support::ClampedFree, 16, 1e9, 0.005, 1.0);
  EXPECT_NEAR(ratio, 1.0, 0.005);
}

TEST(EulerBuckling, PinnedPinnedWithin05PercentAt16Elements) {
  const double ratio = critical_load(Support::PinnedPinned, 16, 1e9, 0.005, 1.0);
  EXPECT_NEAR(ratio, 1.0, 0.005);
}

TEST(EulerBuckling, DiscretisationErrorFallsQuadratically) {
  const double e4 = critical_load(Support::PinnedPinned, 4, 1e9, 0.005, 1.0) - 1.0;
  const double e8 = critical_load(Support::PinnedPinned, 8, 1e9, 0.005, 1.0) - 1.0;
  const double rate = std::log2(std::fabs(e4 / e8));
  EXPECT_GT(rate, 1.8);
  EXPECT_LT(rate, 2.3);
}

}  // namespace
}  // namespace tendril::beam::testing
