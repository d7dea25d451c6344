// SparseMatrix::find and ::multiply against a dense reference.
#include <gtest/gtest.h>

#include <random>

#include "matrix_builders.hpp"

namespace tendril::test {
namespace {

// A random symmetric matrix with about `density` of its off-diagonal entries nonzero.
Eigen::MatrixXd random_sparse_symmetric(int n, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  std::bernoulli_distribution present(density);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i)
      if (i == j || present(rng)) M(i, j) = M(j, i) = value(rng);
  return M;
}

TEST(SparseMatrix, FindReturnsThePositionOfEveryStoredEntry) {
  const Eigen::MatrixXd M = random_sparse_symmetric(40, 0.15, 7);
  const SparseMatrix A = from_dense(M, 1);
  for (int j = 0; j < A.n; ++j)
    for (int i = 0; i < A.n; ++i) {
      const int p = A.find(i, j);
      if (i == j || M(i, j) != 0.0) {
        ASSERT_GE(p, 0) << "(" << i << ", " << j << ")";
        EXPECT_EQ(A.row[p], std::min(i, j));
        EXPECT_EQ(A.value[p], M(i, j));
        EXPECT_TRUE(p >= A.col_ptr[std::max(i, j)] && p < A.col_ptr[std::max(i, j) + 1]);
      } else {
        EXPECT_EQ(p, -1) << "(" << i << ", " << j << ") is not in the pattern";
      }
    }
}

TEST(SparseMatrix, FindRejectsIndicesOutsideTheMatrix) {
  const SparseMatrix A = from_dense(Eigen::MatrixXd::Identity(3, 3), 1);
  EXPECT_EQ(A.find(-1, 0), -1);
  EXPECT_EQ(A.find(0, 3), -1);
  EXPECT_EQ(A.find(3, 3), -1);
  EXPECT_EQ(A.find(2, 2), 2);
}

TEST(SparseMatrix, FindOnEmptyColumnReturnsMinusOne) {
  std::vector<Entry> e = {{0, 0, 1.0}, {0, 2, 3.0}, {2, 2, 4.0}};  // column 1 is empty
  const SparseMatrix A = from_entries(3, e, 1);
  EXPECT_EQ(A.find(1, 1), -1);
  EXPECT_EQ(A.find(0, 1), -1);
  EXPECT_EQ(A.value[A.find(2, 0)], 3.0);
}

TEST(SparseMatrix, MultiplyMatchesTheDenseSymmetricProduct) {
  const Eigen::MatrixXd M = random_sparse_symmetric(60, 0.1, 11);
  const SparseMatrix A = from_dense(M, 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x(A.n);
  for (int i = 0; i < A.n; ++i) x[i] = u(rng);
  const Eigen::VectorXd expected = M * x;
  std::vector<double> y(size_t(A.n), 123.0);  // stale contents must be overwritten
  A.multiply(x.data(), y.data());
  for (int i = 0; i < A.n; ++i)
    EXPECT_NEAR(y[i], expected[i], 1e-13 * (1.0 + std::abs(expected[i]))) << "row " << i;
}

TEST(SparseMatrix, SetZeroKeepsThePattern) {
  SparseMatrix A = from_dense(random_sparse_symmetric(10, 0.3, 5), 4);
  const auto rows = A.row;
  A.set_zero();
  EXPECT_EQ(A.row, rows);
  for (double v : A.value) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace tendril::test
