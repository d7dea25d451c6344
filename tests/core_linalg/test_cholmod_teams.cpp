// CHOLMOD 3's supernodal factorization opens OpenMP teams of a fixed four threads; the solver
// bounds them by what the run was given (core/src/bounded_openmp_teams.hpp). Its own program, so
// that the thread count it reads is the solver's alone: libgomp keeps a team's threads after it.
#include <dirent.h>
#include <omp.h>

#include <gtest/gtest.h>

#include "matrix_builders.hpp"
#include "tendril/linear_solver.hpp"

namespace {

int threads_now() {
  int n = 0;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d)) n += e->d_name[0] != '.';
    closedir(d);
  }
  return n;
}

// The 7-point Laplacian of a k^3 grid: 3D, so CHOLMOD goes supernodal, with separators of k^2
// columns, large enough for its parallel loops.
tendril::SparseMatrix grid_laplacian(int k, std::uint64_t pattern_id) {
  return tendril::test::from_entries(k * k * k, tendril::test::laplacian_3d(k, k, k), pattern_id);
}

TEST(CholmodTeams, TheFactorizationTakesNoMoreThreadsThanTheRunWasGiven) {
  const int before = threads_now();
  ASSERT_GT(before, 0) << "no /proc/self/task";
  // A sweep's run: OMP_NUM_THREADS=1. CHOLMOD alone would start three more threads here.
  omp_set_num_threads(1);
  tendril::LinearSolver solver(tendril::Factorization::Cholesky);
  ASSERT_TRUE(solver.factorize(grid_laplacian(24, 1)).ok);
  std::vector<double> b(24 * 24 * 24, 1.0), x(b.size());
  solver.solve(b.data(), x.data());
  EXPECT_EQ(threads_now(), before);
  // Given two: a team of at most two (fewer when the machine is loaded), one thread more at most.
  omp_set_num_threads(2);
  ASSERT_TRUE(solver.factorize(grid_laplacian(24, 2)).ok);
  EXPECT_LE(threads_now(), before + 1);
}

}  // namespace
