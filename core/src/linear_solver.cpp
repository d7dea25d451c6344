// Sparse direct solver on top of CHOLMOD (symmetric) and UMFPACK (LU, umfpack_lu.cpp), both
// SuiteSparse.
//
// - Cholesky: LL^T, supernodal or simplicial as CHOLMOD's analysis decides (CHOLMOD_AUTO:
//   supernodal when the flop count per nonzero of L is high, i.e. for 2D/3D meshes, where the
//   dense supernode kernels run in the BLAS that libblas.so.3 resolves to, OpenBLAS on a
//   standard install; simplicial for banded, curve-like matrices such as a beam ring, where
//   supernodes are tiny and their overhead would dominate: 4x faster on a 4000-element ring).
// - LDLT: simplicial (up-looking, column by column) LDL^T without pivoting, for symmetric
//   indefinite tangents; the inertia is read off D (Sylvester's law of inertia: D and A have
//   the same number of negative eigenvalues, since A = P^T L D L^T P is a congruence).
//
// Ordering: CHOLMOD's default strategy (Common.nmethods = 0): AMD, and if AMD gives high
// fill-in, METIS nested dissection is tried as well and the one with fewer nonzeros in L is
// kept. 3D solid meshes usually end up with METIS. The permutation is part of the symbolic
// analysis and is reused with it.
//
// Failures are reported, never returned as a factor: a non-positive (Cholesky) or zero/NaN
// (LDLT) pivot gives ok = false with the column in the caller's numbering, and solve()
// refuses to run until a factorization succeeds again.
#include "tendril/linear_solver.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <cholmod.h>

#include "bounded_openmp_teams.hpp"
#include "tendril/error.hpp"
#include "tendril/format.hpp"
#include "umfpack_lu.hpp"

namespace tendril {

namespace {

// A pivot this small relative to the matrix's own diagonal entry means the matrix is
// numerically singular (condition number beyond ~1e14): the solve would be mostly roundoff.
// Relative to a_kk, so it is invariant under diagonal scaling of the unknowns (mixed units,
// e.g. translations and rotations).
constexpr double kRelativePivotTolerance = 1e-14;

// The solve's relative residual |b - A x| / |b| above which x is refused after one step of
// iterative refinement: a backward-stable solve of a regular system leaves about
// eps * cond(A) (1e-6 at cond 1e10), one of a numerically singular system, whose x carries a
// huge null-space part, about 1e-4 to 1.
constexpr double kRefineResidual = 1e-10;
constexpr double kRefuseResidual = 1e-6;

double norm2(const double* v, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += v[i] * v[i];
  return std::sqrt(s);
}

// CHOLMOD reports through FactorResult only: nothing is printed.
void quiet_error_handler(int, const char*, int, const char*) {}

const char* status_text(int status) {
  switch (status) {
    case CHOLMOD_OK: return "ok";
    case CHOLMOD_NOT_INSTALLED: return "method not installed in CHOLMOD";
    case CHOLMOD_OUT_OF_MEMORY: return "out of memory";
    case CHOLMOD_TOO_LARGE: return "problem too large (integer overflow)";
    case CHOLMOD_INVALID: return "invalid input";
    case CHOLMOD_GPU_PROBLEM: return "GPU error";
    case CHOLMOD_NOT_POSDEF: return "not positive definite";
    case CHOLMOD_DSMALL: return "tiny pivot";
    default: return "unknown CHOLMOD status";
  }
}

// A non-owning CHOLMOD view of the upper triangle. CHOLMOD's analyze/factorize do not write
// to their input matrix, so no copy is needed.
cholmod_sparse view_upper(const SparseMatrix& A) {
  cholmod_sparse s{};
  s.nrow = size_t(A.n);
  s.ncol = size_t(A.n);
  s.nzmax = size_t(A.nnz());
  s.p = const_cast<int*>(A.col_ptr.data());
  s.i = const_cast<int*>(A.row.data());
  s.nz = nullptr;
  s.x = const_cast<double*>(A.value.data());
  s.z = nullptr;
  s.stype = 1;  // symmetric, upper triangle stored
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

cholmod_dense view_vector(const double* v, int n) {
  cholmod_dense d{};
  d.nrow = size_t(n);
  d.ncol = 1;
  d.nzmax = size_t(n);
  d.d = size_t(n);
  d.x = const_cast<double*>(v);
  d.z = nullptr;
  d.xtype = CHOLMOD_REAL;
  d.dtype = CHOLMOD_DOUBLE;
  return d;
}

// Diagonal entry a_jj of the stored upper triangle (0 if not in the pattern). Rows are sorted,
// so the diagonal is the last entry of its column when present.
double diagonal_entry(const SparseMatrix& A, int j) {
  const int last = A.col_ptr[j + 1] - 1;
  if (last >= A.col_ptr[j] && A.row[last] == j) return A.value[last];
  return 0.0;
}

bool structure_is_valid(const SparseMatrix& A, std::string& why) {
  if (A.n < 0 || int(A.col_ptr.size()) != A.n + 1) {
    why = "col_ptr must have n + 1 entries";
    return false;
  }
  if (A.col_ptr[0] != 0 || A.col_ptr[A.n] != A.nnz() || A.value.size() != A.row.size()) {
    why = "col_ptr/row/value sizes are inconsistent";
    return false;
  }
  for (int j = 0; j < A.n; ++j) {
    if (A.col_ptr[j + 1] < A.col_ptr[j]) {
      why = "col_ptr is not monotone at column " + std::to_string(j);
      return false;
    }
    for (int p = A.col_ptr[j]; p < A.col_ptr[j + 1]; ++p) {
      const int i = A.row[p];
      if (i < 0 || i > j || (p > A.col_ptr[j] && A.row[p - 1] >= i)) {
        why = "rows of column " + std::to_string(j) + " are not sorted, unique and <= column";
        return false;
      }
    }
  }
  return true;
}

}  // namespace

struct LinearSolver::Impl {
  Factorization kind;
  detail::UmfpackLu lu;  // Factorization::LU
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  bool factor_valid = false;   // last factorize() succeeded
  std::string last_failure;    // why solve() is refused

  // The pattern the symbolic analysis belongs to. pattern_id is the contract; the copy of
  // the pattern guards against a matrix rebuilt without a new id, which would otherwise
  // make CHOLMOD scatter values into the wrong places.
  bool analyzed = false;
  std::uint64_t analyzed_pattern_id = 0;
  std::vector<int> analyzed_col_ptr;
  std::vector<int> analyzed_row;
  int analyses = 0;

  // Solve workspace reused between calls (cholmod_solve2). This makes solve() unsafe to
  // call concurrently on one solver; CHOLMOD's Common is per instance anyway.
  mutable cholmod_dense* x_work = nullptr;
  mutable cholmod_dense* y_work = nullptr;
  mutable cholmod_dense* e_work = nullptr;
  // The factorized matrix, for the residual check of every solve, and CHOLMOD's reciprocal
  // condition estimate of the factor (for messages).
  SparseMatrix factored;
  double rcond = 0.0;
  mutable std::vector<double> r_work, d_work;

  explicit Impl(Factorization k) : kind(k) {
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = quiet_error_handler;
    configure();
  }

  ~Impl() {
    drop_factor();
    cholmod_free_dense(&x_work, &common);
    cholmod_free_dense(&y_work, &common);
    cholmod_free_dense(&e_work, &common);
    cholmod_finish(&common);
  }

  void configure() {
    if (kind == Factorization::Cholesky) {
      common.supernodal = CHOLMOD_AUTO;
      common.final_ll = 1;
      common.final_super = 1;
    } else {
      common.supernodal = CHOLMOD_SIMPLICIAL;
      common.final_ll = 0;
      common.final_super = 0;
    }
  }

  void drop_factor() {
    if (factor) cholmod_free_factor(&factor, &common);
    factor = nullptr;
    factor_valid = false;
    analyzed = false;
    last_failure = "no factorization has been computed";
  }

  bool analysis_matches(const SparseMatrix& A) const {
    return analyzed && factor && A.pattern_id == analyzed_pattern_id &&
           size_t(A.n) == factor->n && A.col_ptr == analyzed_col_ptr && A.row == analyzed_row;
  }

  // Column k of the permuted factor, in the caller's numbering.
  int original_column(size_t k) const {
    if (!factor || k >= factor->n) return -1;
    const int* perm = static_cast<const int*>(factor->Perm);
    return perm ? perm[k] : int(k);
  }

  FactorResult fail(int column, std::string message) {
    factor_valid = false;
    last_failure = message;
    FactorResult r;
    r.ok = false;
    r.failed_column = column;
    r.message = std::move(message);
    return r;
  }

  FactorResult factorize(const SparseMatrix& A) {
    factor_valid = false;
    if (A.full())
      return fail(-1, "a full (possibly non-symmetric) matrix cannot be factorized by " +
                          std::string(kind == Factorization::Cholesky ? "Cholesky" : "LDL^T") +
                          ": it needs the LU factorization");
    std::string why;
    if (!structure_is_valid(A, why)) return fail(-1, "invalid sparse matrix: " + why);
    // Non-finite input would silently poison the factor; name the first such entry.
    for (int j = 0; j < A.n; ++j)
      for (int p = A.col_ptr[j]; p < A.col_ptr[j + 1]; ++p)
        if (!std::isfinite(A.value[p]))
          return fail(j, "matrix entry (" + std::to_string(A.row[p]) + ", " +
                             std::to_string(j) + ") is not finite");
    if (A.n == 0) {  // nothing to factor; solve() is then a no-op
      drop_factor();
      factor_valid = true;
      last_failure.clear();
      return FactorResult{true, -1, 0, ""};
    }

    cholmod_sparse a = view_upper(A);
    if (!analysis_matches(A)) {
      if (factor) cholmod_free_factor(&factor, &common);
      analyzed = false;
      configure();
      {
        const BoundedOpenMpTeams bounded;
        factor = cholmod_analyze(&a, &common);
      }
      ++analyses;
      if (!factor || common.status < CHOLMOD_OK)
        return fail(-1, std::string("CHOLMOD symbolic analysis failed: ") +
                            status_text(common.status));
      analyzed = true;
      analyzed_pattern_id = A.pattern_id;
      analyzed_col_ptr = A.col_ptr;
      analyzed_row = A.row;
    }

    configure();
    int ok;
    {
      const BoundedOpenMpTeams bounded;
      ok = cholmod_factorize(&a, factor, &common);
    }
    if (!ok || common.status < CHOLMOD_OK) {
      // E.g. out of memory: CHOLMOD may have changed the factor's type, so the analysis is
      // not trusted any more; the next call starts from scratch.
      const int status = common.status;
      drop_factor();
      return fail(-1, std::string("CHOLMOD factorization failed: ") + status_text(status));
    }
    if (common.status == CHOLMOD_NOT_POSDEF) {
      const int column = original_column(factor->minor);
      if (kind == Factorization::Cholesky)
        return fail(column, "matrix is not positive definite: non-positive pivot at column " +
                                std::to_string(column));
      return fail(column, "zero pivot in LDL^T at column " + std::to_string(column) +
                              " (matrix is singular or needs pivoting)");
    }
    return check_pivots(A);
  }

  // Scans the pivots: NaN/Inf anywhere, or a pivot that is roundoff-level relative to its
  // diagonal entry, means the factor is unusable. For LDLT also counts negative pivots.
  FactorResult check_pivots(const SparseMatrix& A) {
    const size_t n = factor->n;
    double max_abs_diag = 0.0;
    for (int j = 0; j < A.n; ++j) max_abs_diag = std::max(max_abs_diag, std::abs(diagonal_entry(A, j)));
    const int* perm = static_cast<const int*>(factor->Perm);
    const double* x = static_cast<const double*>(factor->x);

    // pivot(k): D_kk for LDL^T, L_kk^2 for LL^T (both compare with a_kk).
    auto check = [&](size_t k, double pivot, int& negatives) -> bool {
      const int j = perm ? perm[k] : int(k);
      double scale = std::abs(diagonal_entry(A, j));
      if (scale == 0.0) scale = max_abs_diag;  // zero diagonal (saddle point): global scale
      if (!std::isfinite(pivot) || std::abs(pivot) <= kRelativePivotTolerance * scale)
        return false;
      if (pivot < 0.0) ++negatives;
      return true;
    };

    int negatives = 0;
    if (factor->is_super) {
      const int* super = static_cast<const int*>(factor->super);
      const int* pi = static_cast<const int*>(factor->pi);
      const int* px = static_cast<const int*>(factor->px);
      for (size_t s = 0; s < factor->nsuper; ++s) {
        const int k1 = super[s], k2 = super[s + 1];
        const int nrows = pi[s + 1] - pi[s];
        for (int k = k1; k < k2; ++k) {
          const double lkk = x[px[s] + size_t(k - k1) * size_t(nrows) + size_t(k - k1)];
          if (!check(size_t(k), lkk * lkk, negatives) || !(lkk > 0.0))
            return fail(original_column(size_t(k)),
                        "numerically singular matrix: pivot " + std::to_string(lkk * lkk) +
                            " at column " + std::to_string(original_column(size_t(k))));
        }
      }
      negatives = 0;
    } else {
      const int* p = static_cast<const int*>(factor->p);
      for (size_t k = 0; k < n; ++k) {
        const double d = x[p[k]];  // diagonal is the first entry of each column
        double pivot = factor->is_ll ? d * d : d;
        if (!check(k, pivot, negatives))
          return fail(original_column(k), "zero or non-finite pivot " + std::to_string(pivot) +
                                              " at column " + std::to_string(original_column(k)));
      }
      if (factor->is_ll) negatives = 0;
    }
    factor_valid = true;
    last_failure.clear();
    factored = A;
    rcond = cholmod_rcond(factor, &common);
    return FactorResult{true, -1, negatives, ""};
  }

  // x = A^-1 b with the factor (x_work holds it afterwards).
  void solve_once(const double* b, int n) const {
    cholmod_dense rhs = view_vector(b, n);
    auto* c = const_cast<cholmod_common*>(&common);
    const BoundedOpenMpTeams bounded;
    if (!cholmod_solve2(CHOLMOD_A, factor, &rhs, nullptr, &x_work, nullptr, &y_work, &e_work, c))
      throw Error(std::string("LinearSolver::solve: CHOLMOD solve failed: ") + status_text(common.status));
  }

  void apply_inverse(const double* b, double* x, int n) const {
    if (!factor_valid)
      throw Error("LinearSolver::apply_inverse: no valid factorization (" + last_failure + ")");
    if (n == 0) return;
    solve_once(b, n);
    std::memcpy(x, x_work->x, sizeof(double) * std::size_t(n));  // separate storage, so x may alias b
  }

  void solve(const double* b, double* x, int n) const {
    if (!factor_valid)
      throw Error("LinearSolver::solve: no valid factorization (" + last_failure + ")");
    if (n == 0) return;
    const std::size_t N = std::size_t(n);
    const double b_norm = norm2(b, N);
    solve_once(b, n);
    d_work.assign(static_cast<const double*>(x_work->x), static_cast<const double*>(x_work->x) + N);
    // Residual check, with one step of iterative refinement when it is above round-off level.
    r_work.resize(N);
    auto residual = [&] {
      factored.multiply(d_work.data(), r_work.data());
      for (std::size_t i = 0; i < N; ++i) r_work[i] = b[i] - r_work[i];
      return norm2(r_work.data(), N);
    };
    double r_norm = b_norm > 0.0 ? residual() : 0.0;
    if (r_norm > kRefineResidual * b_norm) {
      solve_once(r_work.data(), n);
      const double* dx = static_cast<const double*>(x_work->x);
      for (std::size_t i = 0; i < N; ++i) d_work[i] += dx[i];
      r_norm = residual();
    }
    if (std::isfinite(b_norm) && !(r_norm <= kRefuseResidual * b_norm))
      throw Error("LinearSolver::solve: the matrix is numerically singular: the solution leaves a relative residual " +
                  format_number(b_norm > 0 ? r_norm / b_norm : r_norm) + " (reciprocal condition estimate " +
                  format_number(rcond) + ")");
    std::memcpy(x, d_work.data(), sizeof(double) * N);  // separate storage, so x may alias b
  }
};

LinearSolver::LinearSolver(Factorization kind) : impl_(std::make_unique<Impl>(kind)) {}
LinearSolver::~LinearSolver() = default;

Factorization LinearSolver::kind() const { return impl_->kind; }

void LinearSolver::set_kind(Factorization kind) {
  if (kind == impl_->kind) return;
  // Supernodal and simplicial factors have different symbolic structures: start over.
  impl_->drop_factor();
  impl_->lu.clear();
  impl_->kind = kind;
  impl_->configure();
}

FactorResult LinearSolver::factorize(const SparseMatrix& A) {
  if (impl_->kind == Factorization::LU) return impl_->lu.factorize(A);
  return impl_->factorize(A);
}

void LinearSolver::solve(const double* b, double* x) const {
  if (impl_->kind == Factorization::LU) return impl_->lu.solve(b, x);
  impl_->solve(b, x, impl_->factor ? int(impl_->factor->n) : 0);
}

void LinearSolver::apply_inverse(const double* b, double* x) const {
  if (impl_->kind == Factorization::LU) return impl_->lu.apply_inverse(b, x);
  impl_->apply_inverse(b, x, impl_->factor ? int(impl_->factor->n) : 0);
}

int LinearSolver::symbolic_analyses() const { return impl_->analyses + impl_->lu.analyses(); }

std::string LinearSolver::backend_description() {
  int v[3] = {CHOLMOD_MAIN_VERSION, CHOLMOD_SUB_VERSION, CHOLMOD_SUBSUB_VERSION};
  cholmod_version(v);  // the library actually loaded, not just the header we compiled with
  std::string s = "CHOLMOD " + std::to_string(v[0]) + "." + std::to_string(v[1]) + "." +
                  std::to_string(v[2]) +
                  " (Cholesky: LL^T, supernodal or simplicial by CHOLMOD's flop/nnz rule; LDLT: simplicial LDL^T; ordering AMD/METIS), " +
                  detail::UmfpackLu::version() + " (LU)";

  // Which BLAS libblas.so.3 resolved to: OpenBLAS exports its own query functions.
  using config_fn = char* (*)();
  using threads_fn = int (*)();
  auto config = reinterpret_cast<config_fn>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
  auto threads = reinterpret_cast<threads_fn>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  s += ", BLAS: ";
  if (config) {
    std::string cfg = config();
    if (cfg.rfind("OpenBLAS", 0) != 0) cfg = "OpenBLAS " + cfg;
    s += cfg;
    if (threads) {
      const int t = threads();
      s += " (" + std::to_string(t) + (t == 1 ? " thread)" : " threads)");
    }
  } else {
    s += "reference/unknown BLAS";
  }
  return s;
}

}  // namespace tendril
