// UMFPACK LU (Davis 2004, ACM TOMS 30): the symbolic analysis (column ordering, here AMD or
// COLAMD as UMFPACK's strategy chooses) is reused while the pattern stays; the numeric
// factorization runs on every call, with UMFPACK's default row scaling and threshold partial
// pivoting. Solves use its iterative refinement (at most two steps, UMFPACK's default).
#include "umfpack_lu.hpp"

#include <cmath>
#include <cstring>

#include <umfpack.h>

#include "tendril/error.hpp"
#include "tendril/format.hpp"

namespace tendril::detail {
namespace {

// UMFPACK's reciprocal condition estimate is min |U_kk| / max |U_kk| of the scaled factor: below
// this the pivots are round-off of each other and the solve would be mostly noise.
constexpr double kSmallestRcond = 1e-14;
// Relative residual |b - A x| / |b| above which a solution is refused.
constexpr double kRefuseResidual = 1e-6;

std::string status_text(int status) {
  switch (status) {
    case UMFPACK_OK: return "ok";
    case UMFPACK_WARNING_singular_matrix: return "singular matrix (a zero pivot)";
    case UMFPACK_ERROR_out_of_memory: return "out of memory";
    case UMFPACK_ERROR_invalid_matrix: return "invalid matrix";
    case UMFPACK_ERROR_different_pattern: return "pattern changed since the analysis";
    default: return "UMFPACK status " + std::to_string(status);
  }
}

}  // namespace

UmfpackLu::UmfpackLu() = default;
UmfpackLu::~UmfpackLu() { clear(); }

void UmfpackLu::free_numeric() {
  if (numeric_) umfpack_di_free_numeric(&numeric_);
  numeric_ = nullptr;
  valid_ = false;
}

void UmfpackLu::clear() {
  free_numeric();
  if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
  last_failure_ = "no factorization has been computed";
}

FactorResult UmfpackLu::fail(std::string message) {
  valid_ = false;
  last_failure_ = message;
  FactorResult r;
  r.ok = false;
  r.failed_column = -1;  // UMFPACK does not say where
  r.message = std::move(message);
  return r;
}

FactorResult UmfpackLu::factorize(const SparseMatrix& A) {
  free_numeric();
  const bool same_pattern = symbolic_ && A.pattern_id == pattern_id_ && A.storage == storage_ && A.n == n_ &&
                            A.col_ptr == col_ptr_ && A.row == row_;
  if (!same_pattern) {
    clear();
    n_ = A.n;
    pattern_id_ = A.pattern_id;
    storage_ = A.storage;
    col_ptr_ = A.col_ptr;
    row_ = A.row;
    if (A.full()) {
      Ap_ = A.col_ptr;
      Ai_ = A.row;
      mirror_.clear();
    } else {
      // Both triangles of the symmetric matrix: count per column, then fill. mirror_ maps each
      // full entry to the stored one it copies.
      std::vector<int> count(std::size_t(n_) + 1, 0);
      for (int j = 0; j < n_; ++j)
        for (int p = A.col_ptr[j]; p < A.col_ptr[j + 1]; ++p) {
          ++count[std::size_t(j) + 1];
          if (A.row[p] != j) ++count[std::size_t(A.row[p]) + 1];
        }
      for (int j = 0; j < n_; ++j) count[std::size_t(j) + 1] += count[std::size_t(j)];
      Ap_ = count;
      Ai_.assign(std::size_t(Ap_[n_]), 0);
      mirror_.assign(std::size_t(Ap_[n_]), 0);
      std::vector<int> next(Ap_.begin(), Ap_.end() - 1);
      // Column c receives its stored rows (<= c, sorted) while column c is walked, then the
      // mirrored rows j > c in increasing j from the later columns: rows come out sorted.
      for (int j = 0; j < n_; ++j)
        for (int p = A.col_ptr[j]; p < A.col_ptr[j + 1]; ++p) {
          const int i = A.row[p];
          Ai_[std::size_t(next[std::size_t(j)])] = i;  // (i, j) in column j
          mirror_[std::size_t(next[std::size_t(j)]++)] = p;
          if (i != j) {
            Ai_[std::size_t(next[std::size_t(i)])] = j;  // (j, i) in column i
            mirror_[std::size_t(next[std::size_t(i)]++)] = p;
          }
        }
    }
    Ax_.assign(Ai_.size(), 0.0);
  }
  if (A.full()) {
    Ax_ = A.value;
  } else {
    for (std::size_t k = 0; k < Ax_.size(); ++k) Ax_[k] = A.value[std::size_t(mirror_[k])];
  }
  for (int j = 0; j < n_; ++j)
    for (int p = Ap_[j]; p < Ap_[j + 1]; ++p)
      if (!std::isfinite(Ax_[std::size_t(p)]))
        return fail("matrix entry (" + std::to_string(Ai_[std::size_t(p)]) + ", " + std::to_string(j) +
                    ") is not finite");
  if (n_ == 0) {
    valid_ = true;
    last_failure_.clear();
    return FactorResult{true, -1, 0, ""};
  }
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  if (!symbolic_) {
    const int s = umfpack_di_symbolic(n_, n_, Ap_.data(), Ai_.data(), Ax_.data(), &symbolic_, control, info);
    ++analyses_;
    if (s != UMFPACK_OK) {
      symbolic_ = nullptr;
      return fail("UMFPACK symbolic analysis failed: " + status_text(s));
    }
  }
  const int s = umfpack_di_numeric(Ap_.data(), Ai_.data(), Ax_.data(), symbolic_, &numeric_, control, info);
  if (s != UMFPACK_OK) {
    const std::string why = s == UMFPACK_WARNING_singular_matrix ? "matrix is singular (a zero pivot in LU)"
                                                                : "UMFPACK factorization failed: " + status_text(s);
    free_numeric();
    if (s != UMFPACK_WARNING_singular_matrix) clear();  // e.g. out of memory: start over next time
    return fail(why);
  }
  const double rcond = info[UMFPACK_RCOND];
  if (!std::isfinite(rcond) || rcond < kSmallestRcond) {
    free_numeric();
    return fail("numerically singular matrix: pivot ratio " + std::to_string(rcond) + " in LU");
  }
  rcond_ = rcond;
  FactorResult r{true, -1, 0, ""};
  // The parity of the negative pivots is all an LU gives: 1 when det A < 0. For a symmetric
  // matrix that is the parity of its negative eigenvalues, which is what the arc-length
  // predictor's determinant rule reads.
  double mantissa = 0, exponent = 0;
  if (umfpack_di_get_determinant(&mantissa, &exponent, numeric_, nullptr) == UMFPACK_OK && mantissa < 0) r.negative_pivots = 1;
  valid_ = true;
  last_failure_.clear();
  return r;
}

bool UmfpackLu::substitute(const char* caller, const double* b, bool refine) const {
  if (!valid_) throw Error(std::string("LinearSolver::") + caller + ": no valid factorization (" + last_failure_ + ")");
  if (n_ == 0) return false;
  x_work_.resize(std::size_t(n_));
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  if (!refine) control[UMFPACK_IRSTEP] = 0;  // a preconditioner: the substitutions only
  const int s = umfpack_di_solve(UMFPACK_A, Ap_.data(), Ai_.data(), Ax_.data(), x_work_.data(), b, numeric_, control, info);
  if (s != UMFPACK_OK) throw Error(std::string("LinearSolver::") + caller + ": UMFPACK solve failed: " + status_text(s));
  return true;
}

void UmfpackLu::solve(const double* b, double* x) const {
  if (!substitute("solve", b, true)) return;
  // UMFPACK refines iteratively already; a residual still this large means the matrix is
  // numerically singular (as in the Cholesky path, linear_solver.cpp).
  double b_norm = 0.0, r_norm = 0.0;
  r_work_.assign(b, b + n_);
  for (int j = 0; j < n_; ++j)
    for (int p = Ap_[j]; p < Ap_[j + 1]; ++p) r_work_[std::size_t(Ai_[p])] -= Ax_[std::size_t(p)] * x_work_[std::size_t(j)];
  for (int i = 0; i < n_; ++i) b_norm += b[i] * b[i], r_norm += r_work_[std::size_t(i)] * r_work_[std::size_t(i)];
  b_norm = std::sqrt(b_norm), r_norm = std::sqrt(r_norm);
  if (std::isfinite(b_norm) && !(r_norm <= kRefuseResidual * b_norm))
    throw Error("LinearSolver::solve: the matrix is numerically singular: the solution leaves a relative residual " +
                format_number(b_norm > 0 ? r_norm / b_norm : r_norm) + " (LU pivot ratio " + format_number(rcond_) + ")");
  std::memcpy(x, x_work_.data(), sizeof(double) * std::size_t(n_));  // x may alias b
}

void UmfpackLu::apply_inverse(const double* b, double* x) const {
  if (!substitute("apply_inverse", b, false)) return;
  std::memcpy(x, x_work_.data(), sizeof(double) * std::size_t(n_));  // x may alias b
}

std::string UmfpackLu::version() {
  return "UMFPACK " + std::to_string(UMFPACK_MAIN_VERSION) + "." + std::to_string(UMFPACK_SUB_VERSION) + "." +
         std::to_string(UMFPACK_SUBSUB_VERSION);
}

}  // namespace tendril::detail
