#pragma once
// Right-preconditioned GMRES (Saad & Schultz 1986; Saad, Iterative Methods for Sparse Linear
// Systems, 2nd ed., Alg. 9.5) without restarts: solves A x = b with x = M^-1 y, minimizing
// |b - A M^-1 y| over the Krylov space of A M^-1. With M the factorization of a nearby matrix
// (the effective tangent of an earlier iterate or step) A M^-1 is close to the identity and a
// few iterations suffice; when they do not, the caller factorizes A itself.
// The residual it reports is the true one, |b - A x| / |b|, not only the recurrence's.
#include <functional>
#include <vector>

namespace tendril::newmark {

struct GmresResult {
  bool converged = false;
  int iterations = 0;               // products with A (and applications of M^-1)
  double relative_residual = 1.0;   // |b - A x| / |b|
};

// y = A x and y = M^-1 x on vectors of length n (y never aliases x).
using LinearOperator = std::function<void(const double* x, double* y)>;

// x = 0 start; stops when |b - A x| <= tolerance |b| or after max_iterations.
GmresResult preconditioned_gmres(int n, const LinearOperator& A, const LinearOperator& M_inverse,
                                 const std::vector<double>& b, std::vector<double>& x, double tolerance,
                                 int max_iterations);

}  // namespace tendril::newmark
