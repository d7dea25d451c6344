#include "rigid_modes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include <tendril/error.hpp>
#include <tendril/format.hpp>

#include "vector_ops.hpp"

namespace tendril::statics {
namespace {

using Vec6 = std::array<double, 6>;

// Resistance of a mode q relative to the stiffness of what it moves (Jacobi-scaled, see
// below): candidates below kCandidate in the 2-norm, free below kTolerance in the max norm.
constexpr double kCandidate = 1e-3;
constexpr double kTolerance = 1e-12;

// Eigen-decomposition of a small symmetric matrix (cyclic Jacobi): a = V diag(lambda) V^T,
// eigenvectors in the columns of v.
void jacobi(std::vector<std::vector<double>> a, std::vector<double>& lambda, std::vector<std::vector<double>>& v) {
  const std::size_t k = a.size();
  v.assign(k, std::vector<double>(k, 0.0));
  for (std::size_t i = 0; i < k; ++i) v[i][i] = 1.0;
  for (int sweep = 0; sweep < 60; ++sweep) {
    double off = 0.0, total = 0.0;
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = 0; j < k; ++j) (i == j ? total : off) += a[i][j] * a[i][j];
    if (off <= 1e-30 * (total + off)) break;
    for (std::size_t p = 0; p < k; ++p)
      for (std::size_t q = p + 1; q < k; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (std::size_t r = 0; r < k; ++r) {  // columns p, q
          const double arp = a[r][p], arq = a[r][q];
          a[r][p] = c * arp - s * arq;
          a[r][q] = s * arp + c * arq;
        }
        for (std::size_t r = 0; r < k; ++r) {  // rows p, q
          const double apr = a[p][r], aqr = a[q][r];
          a[p][r] = c * apr - s * aqr;
          a[q][r] = s * apr + c * aqr;
        }
        for (std::size_t r = 0; r < k; ++r) {
          const double vrp = v[r][p], vrq = v[r][q];
          v[r][p] = c * vrp - s * vrq;
          v[r][q] = s * vrp + c * vrq;
        }
      }
  }
  lambda.resize(k);
  for (std::size_t i = 0; i < k; ++i) lambda[i] = a[i][i];
}

// Orthonormal basis (Gram-Schmidt, twice) of the given 6-vectors; those already in the span
// of the earlier ones are dropped.
std::vector<Vec6> orthonormal(const std::vector<Vec6>& in) {
  std::vector<Vec6> out;
  for (Vec6 a : in) {
    const double n0 = std::sqrt(std::inner_product(a.begin(), a.end(), a.begin(), 0.0));
    for (int pass = 0; pass < 2; ++pass)
      for (const Vec6& b : out) {
        const double d = std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
        for (int m = 0; m < 6; ++m) a[m] -= d * b[m];
      }
    const double n = std::sqrt(std::inner_product(a.begin(), a.end(), a.begin(), 0.0));
    if (!(n > 1e-8 * n0)) continue;
    for (double& x : a) x /= n;
    out.push_back(a);
  }
  return out;
}

// Distance of a 6-vector from span(basis) (orthonormal), relative to its length.
double off_span(Vec6 a, const std::vector<Vec6>& basis) {
  const double n0 = std::sqrt(std::inner_product(a.begin(), a.end(), a.begin(), 0.0));
  for (const Vec6& b : basis) {
    const double d = std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
    for (int m = 0; m < 6; ++m) a[m] -= d * b[m];
  }
  return std::sqrt(std::inner_product(a.begin(), a.end(), a.begin(), 0.0)) / n0;
}

std::string point(const double p[3], double size) {
  std::string s = "(";
  for (int k = 0; k < 3; ++k) s += (k ? ", " : "") + format_number(std::fabs(p[k]) < 1e-9 * size ? 0.0 : p[k]);
  return s + ")";
}

// Names the free motions: the coordinate translations and the rotations about axes parallel
// to x, y, z that lie in the free space F (coefficients of the six modes below: translations
// t, rotations w / size about the centroid c).
std::vector<std::string> describe(const std::vector<Vec6>& F, const double c[3], double size) {
  static const char* axis[3] = {"x", "y", "z"};
  std::vector<std::string> names;
  for (int i = 0; i < 3; ++i) {
    Vec6 t{};
    t[i] = 1.0;
    if (off_span(t, F) < 1e-6) names.push_back(std::string("translation along ") + axis[i]);
  }
  for (int i = 0; i < 3; ++i) {
    // The member of F whose rotation part is e_i, if any: least squares on the rotation rows.
    // F is orthonormal, so project e_i's rotation onto the rotation parts and test the fit.
    const std::size_t k = F.size();
    std::vector<std::vector<double>> N(k, std::vector<double>(k, 0.0));
    std::vector<double> rhs(k, 0.0);
    for (std::size_t a = 0; a < k; ++a) {
      rhs[a] = F[a][3 + i];
      for (std::size_t b = 0; b < k; ++b)
        for (int m = 3; m < 6; ++m) N[a][b] += F[a][m] * F[b][m];
    }
    std::vector<double> lambda;
    std::vector<std::vector<double>> V;
    jacobi(N, lambda, V);
    const double lmax = lambda.empty() ? 0.0 : *std::max_element(lambda.begin(), lambda.end());
    std::vector<double> coef(k, 0.0);  // pseudo-inverse solution
    for (std::size_t e = 0; e < k; ++e) {
      if (!(lambda[e] > 1e-12 * lmax)) continue;
      double d = 0.0;
      for (std::size_t a = 0; a < k; ++a) d += V[a][e] * rhs[a];
      for (std::size_t a = 0; a < k; ++a) coef[a] += V[a][e] * d / lambda[e];
    }
    Vec6 f{};
    for (std::size_t a = 0; a < k; ++a)
      for (int m = 0; m < 6; ++m) f[m] += coef[a] * F[a][m];
    double misfit = 0.0;
    for (int m = 3; m < 6; ++m) misfit += std::pow(f[m] - (m - 3 == i ? 1.0 : 0.0), 2);
    if (!(std::sqrt(misfit) < 1e-6)) continue;
    // u(x) = t + w x (x - c) with w = e_i / size: the axis passes through c + w x t / |w|^2;
    // the point of the axis nearest the origin is named.
    const double w[3] = {i == 0 ? 1.0 / size : 0.0, i == 1 ? 1.0 / size : 0.0, i == 2 ? 1.0 / size : 0.0};
    const double ww = 1.0 / (size * size);
    const double t[3] = {f[0], f[1], f[2]};
    double p[3] = {c[0] + (w[1] * t[2] - w[2] * t[1]) / ww, c[1] + (w[2] * t[0] - w[0] * t[2]) / ww,
                   c[2] + (w[0] * t[1] - w[1] * t[0]) / ww};
    p[i] = 0.0;
    names.push_back(std::string("rotation about the axis along ") + axis[i] + " through " + point(p, size));
  }
  if (names.size() < F.size()) names.push_back("a rigid motion combining translation and rotation");
  return names;
}

}  // namespace

std::vector<std::string> free_rigid_motions(const System& sys) {
  const Model& model = sys.model();
  const int n_eq = sys.num_equations();
  const SparseMatrix& K = sys.tangent();
  if (n_eq == 0 || K.n != n_eq || K.value.empty()) return {};
  const std::vector<double>& x = model.state().x;
  const int nodes = model.num_nodes();
  if (nodes == 0) return {};
  double c[3] = {0, 0, 0}, lo[3] = {x[0], x[1], x[2]}, hi[3] = {x[0], x[1], x[2]};
  for (int n = 0; n < nodes; ++n)
    for (int k = 0; k < 3; ++k) {
      c[k] += x[3 * n + k] / nodes;
      lo[k] = std::min(lo[k], x[3 * n + k]);
      hi[k] = std::max(hi[k], x[3 * n + k]);
    }
  double size = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  if (!(size > 0.0) || !std::isfinite(size)) size = 1.0;

  // The six modes over the free equations: z_m[eq] = r_m[dof]. Rotations are scaled by 1/size
  // so every column has entries of order 1.
  std::vector<std::vector<double>> Z(6, std::vector<double>(std::size_t(n_eq), 0.0));
  for (int e = 0; e < n_eq; ++e) {
    const int dof = model.equation_dof(e);
    const int node = model.dof_node(dof);
    const int local = dof - model.node_first_dof(node);
    const double d[3] = {(x[3 * node] - c[0]) / size, (x[3 * node + 1] - c[1]) / size, (x[3 * node + 2] - c[2]) / size};
    if (local < 3) {
      Z[std::size_t(local)][std::size_t(e)] = 1.0;
      // (e_i x d)_local for the rotation modes, with a, b the next two axes cyclically
      const int a = (local + 1) % 3, b = (local + 2) % 3;
      Z[std::size_t(3 + a)][std::size_t(e)] = d[b];   // (e_a x d)_local = d_b
      Z[std::size_t(3 + b)][std::size_t(e)] = -d[a];  // (e_b x d)_local = -d_a
    } else if (local < 6) {
      Z[std::size_t(local)][std::size_t(e)] = 1.0 / size;
    }
  }
  // Jacobi scaling D = diag(K): a mode is judged against the stiffness of the DOFs it moves,
  // not the stiffest one (a slender beam's bending stiffness is 1e-8 of its axial one).
  double kmax = 0.0;
  std::vector<double> D(std::size_t(n_eq), 0.0);
  for (int j = 0; j < K.n; ++j) {
    const int p = K.find(j, j);
    if (p >= 0) D[std::size_t(j)] = K.value[std::size_t(p)];
    kmax = std::max(kmax, std::fabs(D[std::size_t(j)]));
  }
  if (!(kmax > 0.0) || !std::isfinite(kmax)) return {};
  for (double& d : D)
    if (!(d > 1e-12 * kmax)) d = kmax;  // a DOF with no stiffness of its own: the global scale
  auto dot_D = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * D[i] * b[i];
    return s;
  };
  // Basis of span(Z), orthonormal in the D inner product, with each vector's coefficients in
  // the six modes (a mode that moves no free DOF, e.g. a bar's rotation about its own axis,
  // drops out).
  std::vector<std::vector<double>> Q;
  std::vector<Vec6> coef;
  for (int m = 0; m < 6; ++m) {
    std::vector<double> q = Z[std::size_t(m)];
    Vec6 a{};
    a[std::size_t(m)] = 1.0;
    const double n0 = std::sqrt(dot_D(q, q));
    if (!(n0 > 0.0)) continue;
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t j = 0; j < Q.size(); ++j) {
        const double d = dot_D(q, Q[j]);
        axpy(-d, Q[j], q);
        for (int i = 0; i < 6; ++i) a[std::size_t(i)] -= d * coef[j][std::size_t(i)];
      }
    const double nq = std::sqrt(dot_D(q, q));
    if (!(nq > 1e-8 * n0)) continue;
    for (double& v : q) v /= nq;
    for (double& v : a) v /= nq;
    Q.push_back(std::move(q));
    coef.push_back(a);
  }
  if (Q.empty()) return {};

  // H = (D^-1/2 K Q)^T (D^-1/2 K Q): its small eigenvalues are the combinations K does not resist.
  const std::size_t k = Q.size();
  std::vector<std::vector<double>> KQ(k, std::vector<double>(std::size_t(n_eq)));
  for (std::size_t j = 0; j < k; ++j) {
    K.multiply(Q[j].data(), KQ[j].data());
    for (std::size_t i = 0; i < KQ[j].size(); ++i) KQ[j][i] /= std::sqrt(D[i]);
  }
  std::vector<std::vector<double>> H(k, std::vector<double>(k));
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < k; ++b) H[a][b] = dot(KQ[a], KQ[b]);
  std::vector<double> lambda;
  std::vector<std::vector<double>> V;
  jacobi(H, lambda, V);
  // Candidates by the 2-norm (cheap, an eigenproblem of size 6), judged in the max norm: the
  // 2-norm of a resistance confined to a few DOFs (one support) shrinks like 1/sqrt(n) while
  // the max norm does not, and a support as soft as 1e-12 of the diagonal stiffness of what it holds
  // still counts. The max-norm ratio of a true rigid motion is round-off (1e-16 on beams of
  // 8 to 512 elements with EA/EI from 1e4 to 1e10; the 2-norm eigenvalue, a square, only
  // resolves 1e-8).
  std::vector<Vec6> free;
  for (std::size_t e = 0; e < k; ++e) {
    if (!(std::sqrt(std::max(lambda[e], 0.0)) <= kCandidate)) continue;
    std::vector<double> q(std::size_t(n_eq), 0.0), y(std::size_t(n_eq), 0.0);
    for (std::size_t j = 0; j < k; ++j) axpy(V[j][e], Q[j], q);
    for (std::size_t j = 0; j < k; ++j) axpy(V[j][e], KQ[j], y);
    double qmax = 0.0, ymax = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      qmax = std::max(qmax, std::fabs(q[i]) * std::sqrt(D[i]));
      ymax = std::max(ymax, std::fabs(y[i]));
    }
    if (!(qmax > 0.0) || !(ymax <= kTolerance * qmax)) continue;
    Vec6 a{};
    for (std::size_t j = 0; j < k; ++j)
      for (int m = 0; m < 6; ++m) a[std::size_t(m)] += V[j][e] * coef[j][std::size_t(m)];
    free.push_back(a);
  }
  if (free.empty()) return {};
  return describe(orthonormal(free), c, size);
}

void refuse_free_rigid_motions(const System& sys) {
  const std::vector<std::string> free = free_rigid_motions(sys);
  if (free.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < free.size(); ++i) list += (i == 0 ? "" : i + 1 == free.size() ? " and " : ", ") + free[i];
  throw Error("static: the stiffness matrix is singular: " + list + (free.size() == 1 ? " is" : " are") +
              " not constrained (no support, tie or interaction resists " + (free.size() == 1 ? "it" : "them") +
              "); fix with boundary conditions");
}

}  // namespace tendril::statics
