// Direct solver timings on a solid-mesh-like SPD matrix of about 50,000 unknowns:
// CHOLMOD (through tendril::LinearSolver, plus cholmod_analyze alone) against Eigen's
// SimplicialLDLT on the same matrix. Before timing, all solvers solve the same system and
// must agree; the program aborts otherwise.
//
//   bench_solver --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Grid size: TENDRIL_BENCH_GRID="nx ny nz" (default 24 24 29 nodes -> 50,112 unknowns).
// TENDRIL_BENCH_LDLT=1 adds CHOLMOD's simplicial LDL^T (LinearSolver's LDLT mode).
#include <benchmark/benchmark.h>
#include <cholmod.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "elastic_grid.hpp"
#include "tendril/linear_solver.hpp"

namespace {

using tendril::Factorization;
using tendril::LinearSolver;
using tendril::SparseMatrix;
using EigenLdlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper>;

const SparseMatrix& matrix() {
  static const SparseMatrix A = [] {
    int nx = 24, ny = 24, nz = 29;
    if (const char* g = std::getenv("TENDRIL_BENCH_GRID")) std::sscanf(g, "%d %d %d", &nx, &ny, &nz);
    return tendril::bench::elastic_grid(nx, ny, nz);
  }();
  return A;
}

Eigen::Map<const Eigen::SparseMatrix<double>> eigen_view(const SparseMatrix& A) {
  return {A.n, A.n, A.nnz(), A.col_ptr.data(), A.row.data(), A.value.data()};
}

const std::vector<double>& rhs() {
  static const std::vector<double> b = [] {
    std::vector<double> v(static_cast<size_t>(matrix().n));
    for (size_t i = 0; i < v.size(); ++i) v[i] = std::sin(0.37 * double(i)) + 0.5;
    return v;
  }();
  return b;
}

[[noreturn]] void die(const std::string& why) {
  std::fprintf(stderr, "bench_solver: %s\n", why.c_str());
  std::abort();
}

double relative_difference(const std::vector<double>& x, const std::vector<double>& y) {
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    num += (x[i] - y[i]) * (x[i] - y[i]);
    den += y[i] * y[i];
  }
  return std::sqrt(num / den);
}

double relative_residual(const SparseMatrix& A, const std::vector<double>& x,
                         const std::vector<double>& b) {
  std::vector<double> Ax(b.size());
  A.multiply(x.data(), Ax.data());
  return relative_difference(Ax, b);
}

// CHOLMOD's simplicial LDL^T is as slow as Eigen's on this matrix (minutes per run on a
// loaded 2-core machine), so it is measured only on request: TENDRIL_BENCH_LDLT=1.
bool with_cholmod_ldlt() {
  const char* e = std::getenv("TENDRIL_BENCH_LDLT");
  return e && std::string(e) == "1";
}

// The solvers solve A x = b; each residual must be small and the solutions must agree.
void verify_solvers_agree() {
  const SparseMatrix& A = matrix();
  const std::vector<double>& b = rhs();
  std::vector<double> x_chol(b.size()), x_eigen(b.size());

  LinearSolver chol(Factorization::Cholesky);
  auto r = chol.factorize(A);
  if (!r.ok) die("CHOLMOD Cholesky failed: " + r.message);
  chol.solve(b.data(), x_chol.data());

  EigenLdlt eigen(eigen_view(A));
  if (eigen.info() != Eigen::Success) die("Eigen SimplicialLDLT failed");
  Eigen::Map<Eigen::VectorXd>(x_eigen.data(), A.n) =
      eigen.solve(Eigen::Map<const Eigen::VectorXd>(b.data(), A.n));

  const double tol = 1e-8;
  const double res_chol = relative_residual(A, x_chol, b);
  const double res_eigen = relative_residual(A, x_eigen, b);
  const double diff_eigen = relative_difference(x_eigen, x_chol);
  std::printf("verification (n = %d, nnz(upper A) = %d):\n"
              "  relative residual: CHOLMOD LL^T %.2e, Eigen LDL^T %.2e\n"
              "  |x_eigen - x_cholmod| / |x_cholmod| = %.2e\n",
              A.n, A.nnz(), res_chol, res_eigen, diff_eigen);
  if (!(res_chol < tol && res_eigen < tol && diff_eigen < tol)) die("solutions disagree");

  if (with_cholmod_ldlt()) {
    std::vector<double> x_ldlt(b.size());
    LinearSolver ldlt(Factorization::LDLT);
    r = ldlt.factorize(A);
    if (!r.ok) die("CHOLMOD LDLT failed: " + r.message);
    if (r.negative_pivots != 0) die("CHOLMOD LDLT found negative pivots in an SPD matrix");
    ldlt.solve(b.data(), x_ldlt.data());
    const double res_ldlt = relative_residual(A, x_ldlt, b);
    const double diff_ldlt = relative_difference(x_ldlt, x_chol);
    std::printf("  CHOLMOD LDL^T: relative residual %.2e, |x - x_cholmod| / |x_cholmod| = %.2e\n",
                res_ldlt, diff_ldlt);
    if (!(res_ldlt < tol && diff_ldlt < tol)) die("CHOLMOD LDL^T solution disagrees");
  }
  std::fflush(stdout);
}

// CHOLMOD symbolic analysis alone, configured as LinearSolver's Cholesky mode (supernodal,
// default ordering strategy). Reports the resulting factor size and flop count.
void BM_CholmodAnalyze(benchmark::State& state) {
  const SparseMatrix& A = matrix();
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  c.supernodal = CHOLMOD_SUPERNODAL;
  cholmod_sparse a{};
  a.nrow = a.ncol = size_t(A.n);
  a.nzmax = size_t(A.nnz());
  a.p = const_cast<int*>(A.col_ptr.data());
  a.i = const_cast<int*>(A.row.data());
  a.x = const_cast<double*>(A.value.data());
  a.stype = 1;
  a.itype = CHOLMOD_INT;
  a.xtype = CHOLMOD_REAL;
  a.dtype = CHOLMOD_DOUBLE;
  a.sorted = a.packed = 1;
  int ordering = -1;
  for (auto _ : state) {
    cholmod_factor* L = cholmod_analyze(&a, &c);
    if (!L) die("cholmod_analyze failed");
    ordering = L->ordering;
    cholmod_free_factor(&L, &c);
  }
  const char* names[] = {"natural", "given", "AMD", "METIS", "NESDIS", "COLAMD", "postordered"};
  state.counters["nnz_L"] = c.lnz;
  state.counters["GFlop"] = c.fl * 1e-9;
  state.SetLabel(std::string("ordering ") + (ordering >= 0 && ordering <= 6 ? names[ordering] : "?"));
  cholmod_finish(&c);
}

// "OpenBLAS 0.3.21 (2 threads)" out of the full backend description (which goes into the
// benchmark context).
std::string blas_label() {
  const std::string d = LinearSolver::backend_description();
  const size_t at = d.find("BLAS: ");
  if (at == std::string::npos) return d;
  std::string blas = d.substr(at + 6);
  const size_t second_space = blas.find(' ', blas.find(' ') + 1);
  const size_t threads = blas.rfind(" (");
  if (second_space != std::string::npos && threads != std::string::npos && threads > second_space)
    blas = blas.substr(0, second_space) + blas.substr(threads);
  return blas;
}

// Numeric factorization with the symbolic analysis reused (the Newton-iteration case).
void factorize_reused(benchmark::State& state, Factorization kind) {
  LinearSolver solver(kind);
  if (!solver.factorize(matrix()).ok) die("factorization failed");
  for (auto _ : state) {
    const auto r = solver.factorize(matrix());
    if (!r.ok) die("factorization failed");
  }
  if (solver.symbolic_analyses() != 1) die("symbolic analysis was not reused");
  state.SetLabel(blas_label());
}

void BM_CholmodSupernodalFactorize(benchmark::State& s) { factorize_reused(s, Factorization::Cholesky); }
void BM_CholmodSimplicialLdltFactorize(benchmark::State& s) { factorize_reused(s, Factorization::LDLT); }

void BM_CholmodSolve(benchmark::State& state) {
  LinearSolver solver(Factorization::Cholesky);
  if (!solver.factorize(matrix()).ok) die("factorization failed");
  std::vector<double> x(rhs().size());
  for (auto _ : state) {
    solver.solve(rhs().data(), x.data());
    benchmark::DoNotOptimize(x.data());
  }
}

// Eigen's SimplicialLDLT (AMD ordering, single-threaded): factorize() with the pattern
// analysed once, and the full compute() = analyzePattern() + factorize().
void BM_EigenSimplicialLdltFactorize(benchmark::State& state) {
  const auto A = eigen_view(matrix());
  EigenLdlt ldlt;
  ldlt.analyzePattern(A);
  for (auto _ : state) {
    ldlt.factorize(A);
    if (ldlt.info() != Eigen::Success) die("Eigen factorization failed");
  }
  state.counters["nnz_L"] = double(ldlt.matrixL().nestedExpression().nonZeros());
}

void BM_EigenSimplicialLdltAnalyzePattern(benchmark::State& state) {
  const auto A = eigen_view(matrix());
  for (auto _ : state) {
    EigenLdlt ldlt;
    ldlt.analyzePattern(A);
    benchmark::DoNotOptimize(&ldlt);
  }
}

void BM_EigenSimplicialLdltCompute(benchmark::State& state) {
  const auto A = eigen_view(matrix());
  for (auto _ : state) {
    EigenLdlt ldlt;
    ldlt.compute(A);
    if (ldlt.info() != Eigen::Success) die("Eigen factorization failed");
  }
}

void BM_EigenSimplicialLdltSolve(benchmark::State& state) {
  const auto A = eigen_view(matrix());
  // Factorized once for all repetitions (each repetition calls this function again).
  static const EigenLdlt ldlt(A);
  const Eigen::Map<const Eigen::VectorXd> b(rhs().data(), A.rows());
  Eigen::VectorXd x(A.rows());
  for (auto _ : state) {
    x = ldlt.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
}

BENCHMARK(BM_CholmodAnalyze)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CholmodSupernodalFactorize)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CholmodSolve)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenSimplicialLdltFactorize)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenSimplicialLdltAnalyzePattern)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenSimplicialLdltCompute)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenSimplicialLdltSolve)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const SparseMatrix& A = matrix();
  benchmark::AddCustomContext("linear_solver_backend", LinearSolver::backend_description());
  benchmark::AddCustomContext("matrix", "elastic grid, n = " + std::to_string(A.n) +
                                            ", nnz(upper) = " + std::to_string(A.nnz()));
  if (with_cholmod_ldlt())
    benchmark::RegisterBenchmark("BM_CholmodSimplicialLdltFactorize", BM_CholmodSimplicialLdltFactorize)
        ->Unit(benchmark::kMillisecond);
  verify_solvers_agree();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
