// LinearSolver with Factorization::LU (UMFPACK) on matrices that are not symmetric, against
// Eigen's dense LU; the full storage of SparseMatrix (find, multiply); the symmetric upper
// triangle accepted by LU; failures reported; Cholesky refusing a full matrix.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <limits>
#include <random>
#include <vector>

#include "matrix_builders.hpp"
#include "tendril/error.hpp"
#include "tendril/linear_solver.hpp"

namespace tendril::test {
namespace {

// Convection-diffusion on an nx*ny grid, upwind: 4 + c on the diagonal, -1 to each neighbour
// and -c more to the upwind one. Non-symmetric for c > 0, an M-matrix (non-singular).
Eigen::MatrixXd convection_diffusion(int nx, int ny, double c) {
  const int n = nx * ny;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  auto id = [&](int x, int y) { return x + nx * y; };
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const int k = id(x, y);
      M(k, k) = 4.0 + c;
      if (x > 0) M(k, id(x - 1, y)) = -1.0 - c;  // upwind
      if (x + 1 < nx) M(k, id(x + 1, y)) = -1.0;
      if (y > 0) M(k, id(x, y - 1)) = -1.0;
      if (y + 1 < ny) M(k, id(x, y + 1)) = -1.0;
    }
  return M;
}

Eigen::VectorXd random_vector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

Eigen::VectorXd solve_sparse(LinearSolver& s, const Eigen::VectorXd& b) {
  Eigen::VectorXd x(b.size());
  s.solve(b.data(), x.data());
  return x;
}

TEST(SparseMatrixFull, FindAndMultiplyUseBothTriangles) {
  Eigen::MatrixXd M(3, 3);
  M << 2, 0, 5,
       1, 3, 0,
       0, 7, 4;
  const SparseMatrix A = from_dense_full(M, 1);
  ASSERT_TRUE(A.full());
  EXPECT_EQ(A.value[A.find(0, 2)], 5.0);
  EXPECT_EQ(A.value[A.find(2, 1)], 7.0);
  EXPECT_EQ(A.find(2, 0), -1);  // (0, 2) is stored, its mirror is not: no symmetric lookup
  const double x[3] = {1, -2, 3};
  double y[3];
  A.multiply(x, y);
  const Eigen::Vector3d ref = M * Eigen::Vector3d(1, -2, 3);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(y[i], ref[i]);
}

TEST(LinearSolverLu, SolvesSmallNonSymmetricSystemLikeDenseLu) {
  // A 5x5 matrix that needs row pivoting (zero leading entry) and is far from symmetric.
  Eigen::MatrixXd M(5, 5);
  M << 0, 2, 0, 1, 0,
       3, 1, 0, 0, 4,
       0, -1, 5, 0, 0,
       1, 0, 0, 2, -3,
       0, 0, 6, 0, 1;
  const SparseMatrix A = from_dense_full(M, 1);
  const Eigen::VectorXd b = random_vector(5, 3);
  LinearSolver solver(Factorization::LU);
  const FactorResult r = solver.factorize(A);
  ASSERT_TRUE(r.ok) << r.message;
  const Eigen::VectorXd x = solve_sparse(solver, b), ref = M.partialPivLu().solve(b);
  EXPECT_LT((x - ref).norm(), 1e-13 * ref.norm());
  // det M < 0 here (dense LU's determinant), reported as an odd pivot count.
  EXPECT_EQ(r.negative_pivots, M.determinant() < 0 ? 1 : 0);
}

TEST(LinearSolverLu, ReusesTheAnalysisWhileThePatternStays) {
  Eigen::MatrixXd M = convection_diffusion(12, 10, 2.5);
  LinearSolver solver(Factorization::LU);
  for (int pass = 0; pass < 3; ++pass) {
    M.diagonal().array() += 0.5 * pass;  // new values, same pattern
    const SparseMatrix A = from_dense_full(M, 7);
    ASSERT_TRUE(solver.factorize(A).ok);
    const Eigen::VectorXd b = random_vector(A.n, 10 + pass);
    const Eigen::VectorXd x = solve_sparse(solver, b), ref = M.partialPivLu().solve(b);
    EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm()) << "pass " << pass;
  }
  EXPECT_EQ(solver.symbolic_analyses(), 1);
  // A rebuilt pattern (new id) is analysed again.
  ASSERT_TRUE(solver.factorize(from_dense_full(convection_diffusion(12, 10, 1.0), 8)).ok);
  EXPECT_EQ(solver.symbolic_analyses(), 2);
}

TEST(LinearSolverLu, SolutionMayAliasTheRightHandSide) {
  // solve() and apply_inverse() (UMFPACK without its iterative refinement, for preconditioners):
  // both the solution to round-off here.
  const Eigen::MatrixXd M = convection_diffusion(5, 4, 1.0);
  LinearSolver solver(Factorization::LU);
  ASSERT_TRUE(solver.factorize(from_dense_full(M, 1)).ok);
  for (bool refined : {true, false}) {
    Eigen::VectorXd v = random_vector(int(M.rows()), 4);
    const Eigen::VectorXd ref = M.partialPivLu().solve(v);
    if (refined) solver.solve(v.data(), v.data());
    else solver.apply_inverse(v.data(), v.data());
    EXPECT_LT((v - ref).norm(), 1e-12 * ref.norm()) << (refined ? "solve" : "apply_inverse");
  }
}

TEST(LinearSolverLu, TakesASymmetricUpperTriangleAndItsDeterminantSign) {
  // Symmetric indefinite: a shifted 2D Laplacian with 3 eigenvalues below the shift.
  const int nx = 6, ny = 5;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nx * ny, nx * ny);
  for (const Entry& e : laplacian_3d(nx, ny, 1)) {
    M(e.i, e.j) += e.v;
    if (e.i != e.j) M(e.j, e.i) += e.v;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
  const double shift = 0.5 * (eig.eigenvalues()[2] + eig.eigenvalues()[3]);
  M.diagonal().array() -= shift;
  const SparseMatrix A = from_dense(M, 1);
  ASSERT_FALSE(A.full());
  LinearSolver solver(Factorization::LU);
  const FactorResult r = solver.factorize(A);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.negative_pivots, 1);  // three negative eigenvalues: det < 0
  const Eigen::VectorXd b = random_vector(A.n, 5);
  const Eigen::VectorXd x = solve_sparse(solver, b), ref = M.partialPivLu().solve(b);
  EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm());
}

TEST(LinearSolverLu, SingularMatrixIsAFailure) {
  Eigen::MatrixXd M = convection_diffusion(4, 4, 1.0);
  M.row(5) = M.row(2);  // two equal rows
  LinearSolver solver(Factorization::LU);
  const FactorResult r = solver.factorize(from_dense_full(M, 1));
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.message.empty());
  std::vector<double> b(16, 1.0), x(16);
  EXPECT_THROW(solver.solve(b.data(), x.data()), Error);
}

TEST(LinearSolverLu, NonFiniteEntryIsAFailure) {
  Eigen::MatrixXd M = convection_diffusion(3, 3, 1.0);
  M(4, 1) = std::numeric_limits<double>::quiet_NaN();
  LinearSolver solver(Factorization::LU);
  EXPECT_FALSE(solver.factorize(from_dense_full(M, 1)).ok);
}

TEST(LinearSolverCholesky, RefusesAFullMatrix) {
  Eigen::MatrixXd M = convection_diffusion(3, 3, 0.0);  // symmetric values, full storage
  for (Factorization kind : {Factorization::Cholesky, Factorization::LDLT}) {
    LinearSolver solver(kind);
    const FactorResult r = solver.factorize(from_dense_full(M, 1));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("LU"), std::string::npos) << r.message;
  }
}

TEST(LinearSolver, BackendDescriptionNamesUmfpack) {
  EXPECT_NE(LinearSolver::backend_description().find("UMFPACK "), std::string::npos);
}

}  // namespace
}  // namespace tendril::test
