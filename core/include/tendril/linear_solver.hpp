#pragma once
// Sparse direct solver: CHOLMOD for symmetric matrices, UMFPACK for general ones. The symbolic
// analysis is reused while the matrix's pattern_id is unchanged.
//  - Cholesky: LL^T (supernodal for mesh-like matrices, simplicial for banded ones, as
//    CHOLMOD's analysis chooses), SPD only. A matrix that is not positive definite is
//    reported (ok = false, with the failing column in the caller's numbering), never turned
//    into garbage.
//  - LDLT: simplicial LDL^T without pivoting, for symmetric indefinite tangents (past a limit
//    point); reports the number of negative pivots (the matrix inertia), which path-following
//    uses to pick the direction.
//  - LU: UMFPACK's LU with partial pivoting, for matrices that are not symmetric (a
//    non-symmetric tangent in a full pattern, SparseMatrix::Storage::Full); an upper triangle
//    is accepted too and stands for its symmetric matrix. It reports negative_pivots = 1 when
//    det A < 0, else 0 (for a symmetric A the parity of its negative eigenvalues), and
//    failed_column = -1 (UMFPACK does not say where a factorization broke down).
// Cholesky and LDLT need Storage::Upper; a full matrix is refused (ok = false), never read
// as if it were symmetric.
#include <cstdint>
#include <memory>
#include <string>

#include "tendril/sparse_matrix.hpp"

namespace tendril {

enum class Factorization { Cholesky, LDLT, LU };

struct FactorResult {
  bool ok = false;
  int failed_column = -1;  // first column where the factorization broke down
  int negative_pivots = 0; // LDLT: count of negative entries of D; LU: 1 if det < 0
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
  // x = A^-1 b by one forward and back substitution with the last successful factorization,
  // without solve()'s residual check and refinement: for a preconditioner, whose inexactness
  // the outer Krylov iteration absorbs (the check would cost a product with A, and the
  // refinement a second substitution, at every application). x may alias b.
  void apply_inverse(const double* b, double* x) const;
  int symbolic_analyses() const;  // how many times the analysis ran (tests check reuse)
  // "CHOLMOD 4.0.3 (...), UMFPACK 5.7.9, BLAS: OpenBLAS 0.3.21 (2 threads)"
  static std::string backend_description();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tendril
