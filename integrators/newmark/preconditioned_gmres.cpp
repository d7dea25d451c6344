#include "preconditioned_gmres.hpp"

#include <algorithm>
#include <cmath>

namespace tendril::newmark {
namespace {

using Vector = std::vector<double>;

double dot(const Vector& a, const Vector& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

GmresResult preconditioned_gmres(int n, const LinearOperator& A, const LinearOperator& M_inverse, const Vector& b,
                                 Vector& x, double tolerance, int max_iterations) {
  GmresResult res;
  const std::size_t N = std::size_t(n), m = std::size_t(std::max(1, max_iterations));
  x.assign(N, 0.0);
  const double b_norm = std::sqrt(dot(b, b));
  if (b_norm == 0.0) {
    res.converged = true, res.relative_residual = 0.0;
    return res;
  }
  std::vector<Vector> V{b}, Z;  // orthonormal Arnoldi basis of A M^-1, and M^-1 of it
  for (double& v : V[0]) v /= b_norm;
  std::vector<Vector> H(m, Vector(m + 1, 0.0));  // H[j][i]: column j of the Hessenberg matrix
  Vector cs(m, 0.0), sn(m, 0.0), g(m + 1, 0.0);    // Givens rotations; rotated right-hand side
  g[0] = b_norm;
  Vector w(N, 0.0);
  std::size_t k = 0;
  while (k < m) {
    Z.emplace_back(N, 0.0);
    M_inverse(V[k].data(), Z.back().data());
    A(Z.back().data(), w.data());
    ++res.iterations;
    Vector& h = H[k];
    for (std::size_t i = 0; i <= k; ++i) {  // modified Gram-Schmidt
      h[i] = dot(w, V[i]);
      for (std::size_t t = 0; t < N; ++t) w[t] -= h[i] * V[i][t];
    }
    const double w_norm = std::sqrt(dot(w, w));
    h[k + 1] = w_norm;
    for (std::size_t i = 0; i < k; ++i) {  // the earlier rotations on the new column
      const double hi = h[i], hn = h[i + 1];
      h[i] = cs[i] * hi + sn[i] * hn;
      h[i + 1] = -sn[i] * hi + cs[i] * hn;
    }
    const double r = std::hypot(h[k], h[k + 1]);
    cs[k] = r > 0 ? h[k] / r : 1.0, sn[k] = r > 0 ? h[k + 1] / r : 0.0;
    h[k] = r, h[k + 1] = 0.0;
    g[k + 1] = -sn[k] * g[k];
    g[k] = cs[k] * g[k];
    ++k;
    if (std::abs(g[k]) <= tolerance * b_norm || w_norm == 0.0) break;  // converged, or the space is invariant
    V.emplace_back(w);
    for (double& v : V.back()) v /= w_norm;
  }
  // y from the triangular system H y = g, then x = Z y.
  Vector y(k, 0.0);
  for (std::size_t i = k; i-- > 0;) {
    double s = g[i];
    for (std::size_t j = i + 1; j < k; ++j) s -= H[j][i] * y[j];
    y[i] = H[i][i] != 0.0 ? s / H[i][i] : 0.0;
  }
  for (std::size_t j = 0; j < k; ++j)
    for (std::size_t t = 0; t < N; ++t) x[t] += y[j] * Z[j][t];
  // The true residual: the recurrence's drifts when A M^-1 is ill conditioned.
  A(x.data(), w.data());
  double r2 = 0.0;
  for (std::size_t t = 0; t < N; ++t) r2 += (b[t] - w[t]) * (b[t] - w[t]);
  res.relative_residual = std::sqrt(r2) / b_norm;
  res.converged = res.relative_residual <= 10 * tolerance;  // round-off slack over the recurrence's value
  return res;
}

}  // namespace tendril::newmark
