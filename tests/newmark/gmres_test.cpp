// preconditioned_gmres (integrators/newmark): the properties that follow from its definition.
//  - An exact preconditioner (M = A) makes A M^-1 = I: one iteration.
//  - Without preconditioning, a diagonalizable A with k distinct eigenvalues has a minimal
//    polynomial of degree k, so GMRES is exact after k iterations (Saad 2003, Prop. 6.2) and,
//    for a generic right-hand side, not before.
//  - The returned residual is the true |b - A x| / |b|; an iteration cap reports failure.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "preconditioned_gmres.hpp"

using namespace tendril::newmark;

namespace {

// A = Q D Q^T with Q a Householder reflection (so A is dense, not diagonal) and D given.
struct TestMatrix {
  std::vector<double> d, u;  // Q = I - 2 u u^T / |u|^2
  void apply(const double* x, double* y) const {
    const std::size_t n = d.size();
    double uu = 0, ux = 0;
    for (std::size_t i = 0; i < n; ++i) uu += u[i] * u[i], ux += u[i] * x[i];
    std::vector<double> z(n);
    for (std::size_t i = 0; i < n; ++i) z[i] = d[i] * (x[i] - 2 * u[i] * ux / uu);  // D Q x
    double uz = 0;
    for (std::size_t i = 0; i < n; ++i) uz += u[i] * z[i];
    for (std::size_t i = 0; i < n; ++i) y[i] = z[i] - 2 * u[i] * uz / uu;  // Q D Q x
  }
};

TestMatrix matrix_with_eigenvalues(int n, int distinct) {
  TestMatrix A;
  for (int i = 0; i < n; ++i) A.d.push_back(1.0 + (i % distinct)), A.u.push_back(std::sin(1.0 + i));
  return A;
}

double true_residual(const TestMatrix& A, const std::vector<double>& b, const std::vector<double>& x) {
  std::vector<double> Ax(b.size());
  A.apply(x.data(), Ax.data());
  double r = 0, bb = 0;
  for (std::size_t i = 0; i < b.size(); ++i) r += (b[i] - Ax[i]) * (b[i] - Ax[i]), bb += b[i] * b[i];
  return std::sqrt(r / bb);
}

}  // namespace

TEST(PreconditionedGmres, ExactPreconditionerConvergesInOneIteration) {
  const TestMatrix A = matrix_with_eigenvalues(40, 40);
  // M^-1 = Q D^-1 Q.
  const LinearOperator inverse = [&](const double* x, double* y) {
    TestMatrix Ainv = A;
    for (double& v : Ainv.d) v = 1.0 / v;
    Ainv.apply(x, y);
  };
  std::vector<double> b(40), x;
  for (int i = 0; i < 40; ++i) b[std::size_t(i)] = std::cos(0.3 * i);
  const GmresResult r = preconditioned_gmres(40, [&](const double* v, double* y) { A.apply(v, y); }, inverse, b, x, 1e-12, 10);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT(true_residual(A, b, x), 1e-12);
}

TEST(PreconditionedGmres, KDistinctEigenvaluesTakeKIterations) {
  const LinearOperator identity = [](const double* x, double* y) { std::copy(x, x + 60, y); };
  std::vector<double> b(60), x;
  for (int i = 0; i < 60; ++i) b[std::size_t(i)] = 1.0 + 0.01 * i * i;
  for (int k : {3, 5}) {
    const TestMatrix A = matrix_with_eigenvalues(60, k);
    const auto op = [&](const double* v, double* y) { A.apply(v, y); };
    const GmresResult exact = preconditioned_gmres(60, op, identity, b, x, 1e-10, 30);
    EXPECT_TRUE(exact.converged) << k;
    EXPECT_EQ(exact.iterations, k);
    EXPECT_LT(true_residual(A, b, x), 1e-9);
    EXPECT_NEAR(exact.relative_residual, true_residual(A, b, x), 1e-12);
    // One iteration short of the minimal polynomial's degree: not converged, and it says so.
    const GmresResult capped = preconditioned_gmres(60, op, identity, b, x, 1e-10, k - 1);
    EXPECT_FALSE(capped.converged) << k;
    EXPECT_GT(capped.relative_residual, 1e-6);
    EXPECT_NEAR(capped.relative_residual, true_residual(A, b, x), 1e-12);
  }
}
