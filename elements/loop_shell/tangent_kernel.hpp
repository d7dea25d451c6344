#pragma once
// Chains the point Hessians of one element to its control points:
//
//   K[3a+i][3b+j] = sum_q sum_{k,l} T_q(k,a) H_q(3k+i, 3l+j) T_q(l,b)
//
// (T_q: 6 x n shape table at quadrature point q, rows N, N_1, N_2, N_11, N_22, N_12; H_q the
// 18 x 18 point Hessian in z = [x, a1, a2, a11, a22, a12]). Every non-zero H_kl block has k or
// l in {a1, a2}, except the blocks c_kl n n^T among the second derivatives r (PointRows in
// kirchhoff_love.hpp). With H' = the a1, a2 rows, their (a_k, a_l) blocks halved,
//
//   K = S + S^T,  S[3a+i][3b+j] = sum_q sum_{k in {1,2}} T_q(k,a) V_q(k,i,j)(b)
//                                 + 1/2 sum_q n_i n_j Q_q(a,b),
//   V_q(k,i,j)(b) = sum_l H'_q(3k+i, 3l+j) T_q(l,b),   Q_q(a,b) = sum_kl T_q(3+k,a) c_kl T_q(3+l,b):
//
// per point an 18 x 6 by 6 x n product (V) and the small Q, per element one n x 2nq by
// 2nq x 9n product (S, the points stacked) -- about a third of the multiplications of
// contracting the full Hessian, in contiguous rows that vectorize.
//
// The kernel is plain C++ compiled twice (generic x86-64 and x86-64-v3: AVX2 + FMA), the
// variant chosen once at load from the CPU; the two differ only in rounding.
namespace tendril::loop_shell {

struct TangentPoints {
  static constexpr int kMaxPoints = 6;  // the largest triangle rule (quadrature.hpp)
  int n = 0;                            // control nodes of the element
  int points = 0;                       // quadrature points added
  const double* T[kMaxPoints];          // 6 x n shape tables, row-major
  double rows[kMaxPoints][6 * 18];      // a1, a2 rows of the point Hessian, column-major 6 x 18
  double normal_block[kMaxPoints][9];   // c_kl, row-major
  double normal[kMaxPoints][3];
};

// Writes the full, symmetric 3n x 3n tangent (row-major) of the points.
void contract_tangent(const TangentPoints& p, double* K);
// "x86-64-v3" or "generic": the kernel variant this CPU runs.
const char* tangent_kernel_variant();

}  // namespace tendril::loop_shell
