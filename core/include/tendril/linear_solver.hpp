#pragma once
// Sparse symmetric direct solver (CHOLMOD). The symbolic analysis is reused while the
// matrix's pattern_id is unchanged.
//  - Cholesky: LL^T (supernodal for mesh-like matrices, simplicial for banded ones, as
//    CHOLMOD's analysis chooses), SPD only. A matrix that is not positive definite is
//    reported (ok = false, with the failing column in the caller's numbering), never turned
//    into garbage.
//  - LDLT: simplicial LDL^T without pivoting, for symmetric indefinite tangents (past a limit
//    point); reports the number of negative pivots (the matrix inertia), which path-following
//    uses to pick the direction.
#include <cstdint>
#include <memory>
#include <string>

#include "tendril/sparse_matrix.hpp"

namespace tendril {

enum class Factorization { Cholesky, LDLT };

struct FactorResult {
  bool ok = false;
  int failed_column = -1;  // first column where the factorization broke down
  int negative_pivots = 0; // LDLT: count of negative entries of D
  std::string message;
};

class LinearSolver {
 public:
  explicit LinearSolver(Factorization kind = Factorization::Cholesky);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  Factorization kind() const;
  void set_kind(Factorization kind);  // drops the current factor
  FactorResult factorize(const SparseMatrix& A);
  // Solves A x = b with the last successful factorization (x may alias b). Not for concurrent
  // calls on one instance: it reuses scratch memory.
  void solve(const double* b, double* x) const;
  int symbolic_analyses() const;  // how many times the analysis ran (tests check reuse)
  // "CHOLMOD 4.0.3 supernodal, BLAS: OpenBLAS 0.3.21 (2 threads)"
  static std::string backend_description();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tendril
