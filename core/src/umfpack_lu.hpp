#pragma once
// The LU backend of LinearSolver (Factorization::LU): UMFPACK's unsymmetric-pattern
// multifrontal LU with partial pivoting, for tangents that are not symmetric (linear_solver.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "tendril/linear_solver.hpp"

namespace tendril::detail {

class UmfpackLu {
 public:
  UmfpackLu();
  ~UmfpackLu();
  UmfpackLu(const UmfpackLu&) = delete;
  UmfpackLu& operator=(const UmfpackLu&) = delete;

  // A in either storage (an upper triangle stands for its symmetric matrix).
  FactorResult factorize(const SparseMatrix& A);
  void solve(const double* b, double* x) const;  // x may alias b
  void apply_inverse(const double* b, double* x) const;  // no refinement, no residual check
  int analyses() const { return analyses_; }
  void clear();  // drops analysis and factor
  static std::string version();

 private:
  FactorResult fail(std::string message);
  // x_work_ = A^-1 b, with UMFPACK's iterative refinement or without; false when n = 0.
  bool substitute(const char* caller, const double* b, bool refine) const;
  void free_numeric();

  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  bool valid_ = false;
  std::string last_failure_ = "no factorization has been computed";
  // The matrix of the factor, both triangles: UMFPACK's solve reads it again for iterative
  // refinement, and an upper-triangle input is expanded into it.
  int n_ = 0;
  std::vector<int> Ap_, Ai_;
  std::vector<double> Ax_;
  std::vector<int> mirror_;  // upper input: full position -> input position
  // The pattern the analysis belongs to (as in the Cholesky path: id and a copy).
  std::uint64_t pattern_id_ = 0;
  SparseMatrix::Storage storage_ = SparseMatrix::Storage::Upper;
  std::vector<int> col_ptr_, row_;
  int analyses_ = 0;
  double rcond_ = 0.0;  // UMFPACK's pivot ratio of the factor, for messages
  mutable std::vector<double> x_work_, r_work_;
};

}  // namespace tendril::detail
