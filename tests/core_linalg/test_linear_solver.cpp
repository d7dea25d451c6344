// LinearSolver (CHOLMOD): solutions against known vectors, reuse of the symbolic analysis,
// failure reporting for matrices that are not positive definite or singular, and the inertia
// reported by LDL^T against closed-form and dense eigenvalues, and the residual check that
// refuses a numerically singular solve (and its absence in apply_inverse, the preconditioner).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "matrix_builders.hpp"
#include "tendril/error.hpp"
#include "tendril/linear_solver.hpp"

namespace tendril::test {
namespace {

std::vector<double> random_vector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(static_cast<size_t>(n));
  for (double& x : v) x = u(rng);
  return v;
}

std::vector<double> times(const SparseMatrix& A, const std::vector<double>& x) {
  std::vector<double> y(x.size());
  A.multiply(x.data(), y.data());
  return y;
}

double relative_error(const std::vector<double>& x, const std::vector<double>& ref) {
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    num += (x[i] - ref[i]) * (x[i] - ref[i]);
    den += ref[i] * ref[i];
  }
  return std::sqrt(num / den);
}

// 3D Laplacian plus a random positive diagonal: SPD, condition number below ~130.
SparseMatrix spd_matrix(int nx, int ny, int nz, unsigned seed, std::uint64_t id) {
  std::vector<Entry> e = laplacian_3d(nx, ny, nz);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shift(0.1, 1.0);
  for (int k = 0; k < nx * ny * nz; ++k) e.push_back({k, k, shift(rng)});
  return from_entries(nx * ny * nz, e, id);
}

TEST(LinearSolverCholesky, SolvesSpdSystemToKnownSolution) {
  const SparseMatrix A = spd_matrix(9, 8, 7, 1, 1);
  const std::vector<double> x_exact = random_vector(A.n, 2);
  const std::vector<double> b = times(A, x_exact);
  LinearSolver solver(Factorization::Cholesky);
  const FactorResult r = solver.factorize(A);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.failed_column, -1);
  std::vector<double> x(b.size());
  solver.solve(b.data(), x.data());
  EXPECT_LT(relative_residual(A, x, b), 1e-10);
  EXPECT_LT(relative_error(x, x_exact), 1e-10);
}

TEST(LinearSolverCholesky, SolveMayOverwriteTheRightHandSide) {
  const SparseMatrix A = spd_matrix(5, 4, 3, 3, 1);
  const std::vector<double> x_exact = random_vector(A.n, 4);
  std::vector<double> bx = times(A, x_exact);
  LinearSolver solver;
  ASSERT_TRUE(solver.factorize(A).ok);
  solver.solve(bx.data(), bx.data());
  EXPECT_LT(relative_error(bx, x_exact), 1e-10);
}

TEST(LinearSolverCholesky, ReusesAnalysisWhilePatternIdIsUnchanged) {
  SparseMatrix A = spd_matrix(6, 5, 4, 5, 42);
  LinearSolver solver;
  ASSERT_TRUE(solver.factorize(A).ok);
  EXPECT_EQ(solver.symbolic_analyses(), 1);

  // New values, same pattern: numeric refactorization only, and the new values are used.
  for (double& v : A.value) v *= 3.0;
  for (int j = 0; j < A.n; ++j) A.value[A.find(j, j)] += 0.5;
  const std::vector<double> x_exact = random_vector(A.n, 6);
  const std::vector<double> b = times(A, x_exact);
  ASSERT_TRUE(solver.factorize(A).ok);
  ASSERT_TRUE(solver.factorize(A).ok);
  EXPECT_EQ(solver.symbolic_analyses(), 1);
  std::vector<double> x(b.size());
  solver.solve(b.data(), x.data());
  EXPECT_LT(relative_error(x, x_exact), 1e-10);

  // A new pattern_id means a new analysis, even when the pattern happens to be the same.
  A.pattern_id = 43;
  ASSERT_TRUE(solver.factorize(A).ok);
  EXPECT_EQ(solver.symbolic_analyses(), 2);

  // A different matrix with its own id: analysed again, and solved correctly.
  const SparseMatrix B = spd_matrix(4, 4, 4, 7, 44);
  ASSERT_TRUE(solver.factorize(B).ok);
  EXPECT_EQ(solver.symbolic_analyses(), 3);
  const std::vector<double> y_exact = random_vector(B.n, 8);
  const std::vector<double> c = times(B, y_exact);
  std::vector<double> y(c.size());
  solver.solve(c.data(), y.data());
  EXPECT_LT(relative_error(y, y_exact), 1e-10);
}

TEST(LinearSolverCholesky, PatternRebuiltWithoutNewIdIsStillAnalysedAgain) {
  // Same n and pattern_id, different sparsity: reusing the old analysis would be wrong.
  const SparseMatrix A = from_entries(3, {{0, 0, 4.0}, {1, 1, 4.0}, {2, 2, 4.0}}, 9);
  const SparseMatrix B =
      from_entries(3, {{0, 0, 4.0}, {1, 1, 4.0}, {2, 2, 4.0}, {0, 2, 1.0}}, 9);
  LinearSolver solver;
  ASSERT_TRUE(solver.factorize(A).ok);
  ASSERT_TRUE(solver.factorize(B).ok);
  EXPECT_EQ(solver.symbolic_analyses(), 2);
  const std::vector<double> x_exact = {1.0, -2.0, 3.0};
  const std::vector<double> b = times(B, x_exact);
  std::vector<double> x(3);
  solver.solve(b.data(), x.data());
  EXPECT_LT(relative_error(x, x_exact), 1e-14);
}

TEST(LinearSolverCholesky, ReportsNotPositiveDefiniteAndRefusesToSolve) {
  const SparseMatrix A = from_entries(3, {{0, 0, 1.0}, {1, 1, -1.0}, {2, 2, 1.0}}, 1);
  LinearSolver solver(Factorization::Cholesky);
  const FactorResult r = solver.factorize(A);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_column, 1);
  EXPECT_NE(r.message.find("not positive definite"), std::string::npos) << r.message;
  std::vector<double> b = {1.0, 1.0, 1.0}, x(3);
  EXPECT_THROW(solver.solve(b.data(), x.data()), Error);

  // The solver recovers with the next good matrix (same pattern, analysis reused).
  const SparseMatrix B = from_entries(3, {{0, 0, 1.0}, {1, 1, 2.0}, {2, 2, 4.0}}, 1);
  ASSERT_TRUE(solver.factorize(B).ok);
  EXPECT_EQ(solver.symbolic_analyses(), 1);
  solver.solve(b.data(), x.data());
  EXPECT_DOUBLE_EQ(x[1], 0.5);
  EXPECT_DOUBLE_EQ(x[2], 0.25);
}

TEST(LinearSolverCholesky, FailedColumnIsInTheCallersNumbering) {
  // An SPD Laplacian with one decoupled unknown of negative stiffness: whatever the
  // fill-reducing ordering, that unknown is the only place the factorization can break.
  const int nx = 7, ny = 6, nz = 5, bad = 37;
  std::vector<Entry> e;
  for (const Entry& x : laplacian_3d(nx, ny, nz))
    if ((x.i != bad && x.j != bad) || x.i == x.j) e.push_back(x);
  for (Entry& x : e)
    if (x.i == bad) x.v = -2.0;
  LinearSolver solver;
  const FactorResult r = solver.factorize(from_entries(nx * ny * nz, e, 1));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_column, bad);
}

TEST(LinearSolverCholesky, SingularSemidefiniteMatrixIsAFailure) {
  // Neumann Laplacian: positive semi-definite, singular. The last pivot is pure roundoff;
  // it must not be accepted as a factorization.
  const SparseMatrix A = from_entries(12 * 11, neumann_laplacian_2d(12, 11), 1);
  LinearSolver solver;
  const FactorResult r = solver.factorize(A);
  EXPECT_FALSE(r.ok);
  EXPECT_GE(r.failed_column, 0);
  std::vector<double> b(size_t(A.n), 1.0), x(b.size());
  EXPECT_THROW(solver.solve(b.data(), x.data()), Error);
}

TEST(LinearSolverCholesky, PivotAtRoundoffLevelIsAFailure) {
  // [[1, 1], [1, 1 + 2^-50]] is positive definite in exact arithmetic, but its second pivot
  // (2^-50 ~ 1e-15, condition number ~ 4e15) carries no significant digits in double.
  const double tiny = std::ldexp(1.0, -50);
  const SparseMatrix A = from_entries(2, {{0, 0, 1.0}, {0, 1, 1.0}, {1, 1, 1.0 + tiny}}, 1);
  for (Factorization kind : {Factorization::Cholesky, Factorization::LDLT}) {
    LinearSolver solver(kind);
    const FactorResult r = solver.factorize(A);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.failed_column == 0 || r.failed_column == 1) << r.failed_column;
  }
  // The same matrix with a healthy second pivot (1e-6) is accepted and solved.
  const SparseMatrix B = from_entries(2, {{0, 0, 1.0}, {0, 1, 1.0}, {1, 1, 1.0 + 1e-6}}, 1);
  LinearSolver solver;
  ASSERT_TRUE(solver.factorize(B).ok);
  const std::vector<double> x_exact = {1.0, 2.0};
  const std::vector<double> b = times(B, x_exact);
  std::vector<double> x(2);
  solver.solve(b.data(), x.data());
  EXPECT_LT(relative_error(x, x_exact), 1e-9);  // condition number ~ 4e6
}

TEST(LinearSolverCholesky, NonFiniteEntryIsAFailure) {
  SparseMatrix A = spd_matrix(4, 3, 3, 9, 1);
  A.value[A.find(5, 5)] = std::numeric_limits<double>::quiet_NaN();
  LinearSolver solver;
  const FactorResult r = solver.factorize(A);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_column, 5);
}

TEST(LinearSolverCholesky, SolveBeforeFactorizeThrows) {
  LinearSolver solver;
  double b = 1.0, x = 0.0;
  EXPECT_THROW(solver.solve(&b, &x), Error);
  EXPECT_THROW(solver.apply_inverse(&b, &x), Error);
}

TEST(LinearSolverCholesky, ApplyInverseIsTheSubstitutionAlone) {
  // The preconditioner's path: the same substitutions as solve(), so on a well-conditioned
  // matrix the same solution to round-off, also in place; supernodal (3D) and LDL^T alike.
  for (Factorization kind : {Factorization::Cholesky, Factorization::LDLT}) {
    const SparseMatrix A = spd_matrix(9, 8, 7, 5, 1);
    const std::vector<double> x_exact = random_vector(A.n, 6);
    std::vector<double> b = times(A, x_exact), x(b.size());
    LinearSolver solver(kind);
    ASSERT_TRUE(solver.factorize(A).ok);
    solver.apply_inverse(b.data(), x.data());
    EXPECT_LT(relative_residual(A, x, b), 1e-12);
    EXPECT_LT(relative_error(x, x_exact), 1e-12);
    solver.apply_inverse(b.data(), b.data());
    EXPECT_EQ(b, x);
  }
}

// Inertia of the shifted Laplacian L - sigma I: the number of closed-form eigenvalues of L
// below sigma. sigma sits midway between two eigenvalues, so the count is unambiguous.
struct Shifted {
  SparseMatrix A;
  int negative_eigenvalues;
};

Shifted shifted_laplacian(int nx, int ny, int nz, int below, std::uint64_t id) {
  const std::vector<double> lambda = laplacian_3d_eigenvalues(nx, ny, nz);
  // Skip past repeated eigenvalues so that exactly `count` lie below the shift.
  int count = below;
  while (lambda[count] - lambda[count - 1] < 1e-3) ++count;
  const double sigma = 0.5 * (lambda[count - 1] + lambda[count]);
  std::vector<Entry> e = laplacian_3d(nx, ny, nz);
  for (int k = 0; k < nx * ny * nz; ++k) e.push_back({k, k, -sigma});
  return {from_entries(nx * ny * nz, e, id), count};
}

TEST(LinearSolverLdlt, SolvesIndefiniteSystemAndCountsNegativePivots) {
  const Shifted s = shifted_laplacian(8, 7, 6, 25, 1);
  LinearSolver solver(Factorization::LDLT);
  EXPECT_EQ(solver.kind(), Factorization::LDLT);
  const FactorResult r = solver.factorize(s.A);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.negative_pivots, s.negative_eigenvalues);
  const std::vector<double> x_exact = random_vector(s.A.n, 10);
  const std::vector<double> b = times(s.A, x_exact);
  std::vector<double> x(b.size());
  solver.solve(b.data(), x.data());
  EXPECT_LT(relative_residual(s.A, x, b), 1e-10);
  EXPECT_LT(relative_error(x, x_exact), 1e-10);
}

TEST(LinearSolverLdlt, InertiaMatchesDenseEigenvaluesOfRandomSparseMatrix) {
  // A random sparse symmetric indefinite matrix with a dominant, mixed-sign diagonal
  // (so LDL^T without pivoting is stable); inertia from a dense eigen-decomposition.
  const int n = 80;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> off(-1.0, 1.0);
  std::bernoulli_distribution present(0.06), negative(0.3);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < j; ++i)
      if (present(rng)) M(i, j) = M(j, i) = off(rng);
  for (int j = 0; j < n; ++j) {
    const double d = 2.0 + M.col(j).cwiseAbs().sum();
    M(j, j) = negative(rng) ? -d : d;
  }
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
  const int expected = int((eig.array() < 0.0).count());
  ASSERT_GT(expected, 0);
  ASSERT_LT(expected, n);

  LinearSolver solver(Factorization::LDLT);
  const SparseMatrix A = from_dense(M, 1);
  const FactorResult r = solver.factorize(A);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.negative_pivots, expected);
  const std::vector<double> x_exact = random_vector(n, 13);
  const std::vector<double> b = times(A, x_exact);
  std::vector<double> x(b.size());
  solver.solve(b.data(), x.data());
  EXPECT_LT(relative_error(x, x_exact), 1e-10);
}

TEST(LinearSolverLdlt, PositiveDefiniteMatrixHasNoNegativePivots) {
  const SparseMatrix A = spd_matrix(5, 5, 5, 14, 1);
  LinearSolver solver(Factorization::LDLT);
  const FactorResult r = solver.factorize(A);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.negative_pivots, 0);
}

TEST(LinearSolverLdlt, ReusesAnalysisAndTracksInertiaAcrossRefactorizations) {
  // Same pattern, shift moved past more eigenvalues: one analysis, new inertia each time.
  LinearSolver solver(Factorization::LDLT);
  for (int below : {3, 10, 40}) {
    const Shifted s = shifted_laplacian(6, 6, 5, below, 77);
    const FactorResult r = solver.factorize(s.A);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.negative_pivots, s.negative_eigenvalues);
  }
  EXPECT_EQ(solver.symbolic_analyses(), 1);
}

TEST(LinearSolverLdlt, ZeroPivotIsAFailureNotGarbage) {
  // [[0 1] [1 0]] is nonsingular but needs pivoting; LDL^T without pivoting must refuse.
  const SparseMatrix A = from_entries(2, {{0, 0, 0.0}, {1, 1, 0.0}, {0, 1, 1.0}}, 1);
  LinearSolver solver(Factorization::LDLT);
  const FactorResult r = solver.factorize(A);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.failed_column == 0 || r.failed_column == 1) << r.failed_column;
  double b[2] = {1.0, 1.0}, x[2];
  EXPECT_THROW(solver.solve(b, x), Error);
}

TEST(LinearSolverLdlt, SingularMatrixIsAFailure) {
  const SparseMatrix A = from_entries(10 * 9, neumann_laplacian_2d(10, 9), 1);
  LinearSolver solver(Factorization::LDLT);
  EXPECT_FALSE(solver.factorize(A).ok);
}

TEST(LinearSolver, SetKindDropsTheFactor) {
  const SparseMatrix A = spd_matrix(4, 4, 3, 15, 5);
  LinearSolver solver(Factorization::Cholesky);
  ASSERT_TRUE(solver.factorize(A).ok);
  solver.set_kind(Factorization::LDLT);
  EXPECT_EQ(solver.kind(), Factorization::LDLT);
  std::vector<double> b(size_t(A.n), 1.0), x(b.size());
  EXPECT_THROW(solver.solve(b.data(), x.data()), Error);
  ASSERT_TRUE(solver.factorize(A).ok);
  EXPECT_EQ(solver.symbolic_analyses(), 2);  // a simplicial analysis, not the supernodal one
  solver.solve(b.data(), x.data());
  EXPECT_LT(relative_residual(A, x, b), 1e-12);
}

TEST(LinearSolver, BackendDescriptionNamesCholmodAndBlas) {
  const std::string d = LinearSolver::backend_description();
  EXPECT_EQ(d.rfind("CHOLMOD ", 0), 0u) << d;
  EXPECT_NE(d.find("BLAS: "), std::string::npos) << d;
}

}  // namespace
}  // namespace tendril::test

namespace tendril::test {
namespace {

// A free-free chain (1D Laplacian, singular: its null vector is the constant) shifted by 1e-15
// on the diagonal: every pivot passes the relative pivot test, yet the condition number is
// about 4e15, so a right-hand side with a component along the constant gives a "solution"
// that is mostly round-off. The solve's residual check refuses it; a right-hand side in the
// range (orthogonal to the constant) is still solved.
TEST(LinearSolverCholesky, NumericallySingularSolveIsRefusedByItsResidual) {
  const int n = 100;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) {
    M(i, i) += 1.0, M(i + 1, i + 1) += 1.0;
    M(i, i + 1) -= 1.0, M(i + 1, i) -= 1.0;
  }
  for (int i = 0; i < n; ++i) M(i, i) += 1e-15;
  LinearSolver solver(Factorization::LDLT);
  const SparseMatrix A = from_dense(M, 1);
  const FactorResult r = solver.factorize(A);
  ASSERT_TRUE(r.ok) << r.message;
  std::vector<double> b(n, 0.0), x(n, 0.0);
  b[0] = 1.0;  // net force 1: nothing balances it
  try {
    solver.solve(b.data(), x.data());
    FAIL() << "solved a numerically singular system: x[0] = " << x[0];
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("numerically singular: the solution leaves a relative residual"), std::string::npos) << e.what();
  }
  // As a preconditioner the same factor is applied without the check: GMRES absorbs its error.
  EXPECT_NO_THROW(solver.apply_inverse(b.data(), x.data()));
  b[n - 1] = -1.0;  // balanced: in the range of the chain; x = its (unique up to the constant) solution
  solver.solve(b.data(), x.data());
  for (int i = 0; i + 1 < n; ++i) EXPECT_NEAR(x[i] - x[i + 1], 1.0, 1e-6) << i;  // unit stretch of every link
}

}  // namespace
}  // namespace tendril::test
