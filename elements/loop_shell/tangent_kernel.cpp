// The tangent contraction of tangent_kernel.hpp, compiled once per instruction set: the build
// defines TANGENT_KERNEL_NS (the namespace of this copy). Everything here has internal
// linkage or lives in that namespace, so the copies cannot be mixed up by the linker.
#include <vector>

#include "tangent_kernel.hpp"

namespace tendril::loop_shell::TANGENT_KERNEL_NS {
namespace {

// NN: the node count at compile time (12 on regular patches), or 0 for the runtime p.n.
// Work arrays: A (2 nq x n), B (2 nq x 9n), S (n x 9n), CT (3 x n), Q (n x n).
template <int NN>
void contract(const TangentPoints& p, double* __restrict A, double* __restrict B, double* __restrict S,
              double* __restrict CT, double* __restrict Q, double* __restrict K) {
  const int n = NN > 0 ? NN : p.n;
  const int w = 9 * n, depth = 2 * p.points;
  for (int t = 0; t < n * w; ++t) S[t] = 0.0;
  for (int q = 0; q < p.points; ++q) {
    const double* __restrict T = p.T[q];
    const double* __restrict H = p.rows[q];  // H'(r, c) = H[6 c + r]
    // B rows 2q + k: V_q(k, i, j)(b) at column (3i + j) n + b; A rows: T_q rows 1, 2.
    for (int k = 0; k < 2; ++k) {
      double* __restrict Bk = B + (2 * q + k) * w;
      for (int ij = 0; ij < 9; ++ij) {
        const int i = ij / 3, j = ij % 3;
        double* __restrict out = Bk + ij * n;
        for (int b = 0; b < n; ++b) out[b] = 0.0;
        for (int l = 0; l < 6; ++l) {
          const double h = (l == 1 || l == 2 ? 0.5 : 1.0) * H[6 * (3 * l + j) + 3 * k + i];
          const double* __restrict Tl = T + l * n;
          for (int b = 0; b < n; ++b) out[b] += h * Tl[b];
        }
      }
      for (int a = 0; a < n; ++a) A[(2 * q + k) * n + a] = T[(1 + k) * n + a];
    }
    // Normal block: Q = Tr^T c Tr (Tr: rows 3..5 of T), into S. K = S + S^T gives the (i, j)
    // block S_ij + S_ji^T and Q is symmetric, so n_i n_j Q(a, b) goes into S_ij for i < j only
    // and half of it into S_ii.
    const double* __restrict C = p.normal_block[q];
    for (int k = 0; k < 3; ++k)
      for (int b = 0; b < n; ++b)
        CT[k * n + b] = C[3 * k] * T[3 * n + b] + C[3 * k + 1] * T[4 * n + b] + C[3 * k + 2] * T[5 * n + b];
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        Q[a * n + b] = T[3 * n + a] * CT[b] + T[4 * n + a] * CT[n + b] + T[5 * n + a] * CT[2 * n + b];
    const double* nv = p.normal[q];
    for (int ij = 0; ij < 9; ++ij) {
      const int i = ij / 3, j = ij % 3;
      if (j < i) continue;
      const double c = (i == j ? 0.5 : 1.0) * nv[i] * nv[j];
      for (int a = 0; a < n; ++a) {
        double* __restrict Sa = S + a * w + ij * n;
        const double* __restrict Qa = Q + a * n;
        for (int b = 0; b < n; ++b) Sa[b] += c * Qa[b];
      }
    }
  }
  // S += A^T B, row by row, in chunks of a row that stay in registers over the depth.
  constexpr int kChunk = 36;
  for (int a = 0; a < n; ++a) {
    double* __restrict Sa = S + a * w;
    int t0 = 0;
    for (; t0 + kChunk <= w; t0 += kChunk) {
      double acc[kChunk];
      for (int t = 0; t < kChunk; ++t) acc[t] = Sa[t0 + t];
      for (int s = 0; s < depth; ++s) {
        const double c = A[s * n + a];
        const double* __restrict Bs = B + s * w + t0;
        for (int t = 0; t < kChunk; ++t) acc[t] += c * Bs[t];
      }
      for (int t = 0; t < kChunk; ++t) Sa[t0 + t] = acc[t];
    }
    for (int s = 0; s < depth; ++s) {
      const double c = A[s * n + a];
      for (int t = t0; t < w; ++t) Sa[t] += c * B[s * w + t];
    }
  }
  // K = S + S^T.
  const int m = 3 * n;
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 3; ++i) {
      double* __restrict Krow = K + (3 * a + i) * m;
      for (int b = 0; b < n; ++b)
        for (int j = 0; j < 3; ++j) Krow[3 * b + j] = S[a * w + (3 * i + j) * n + b] + S[b * w + (3 * j + i) * n + a];
    }
}

}  // namespace

void contract_tangent(const TangentPoints& p, double* K) {
  constexpr int D = 2 * TangentPoints::kMaxPoints;
  if (p.n == 12) {
    double A[D * 12], B[D * 108], S[12 * 108], CT[3 * 12], Q[12 * 12];
    contract<12>(p, A, B, S, CT, Q, K);
  } else {
    const int n = p.n;
    std::vector<double> work(std::size_t(D) * n + std::size_t(D) * 9 * n + std::size_t(9) * n * n + 3 * n + n * n);
    double* A = work.data();
    double* B = A + D * n;
    double* S = B + D * 9 * n;
    double* CT = S + 9 * n * n;
    contract<0>(p, A, B, S, CT, CT + 3 * n, K);
  }
}

}  // namespace tendril::loop_shell::TANGENT_KERNEL_NS
