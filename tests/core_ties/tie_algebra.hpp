#pragma once
// The reference the tie tests compare against: the same model without ties, assembled the
// plain way, and the matrix T of the ties written out densely, so that a tied System's force,
// tangent and mass must equal T^T g, T^T K T and T^T M T of the untied one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tendril/model.hpp"
#include "tendril/sparse_matrix.hpp"

namespace tie_test {

using Dense = std::vector<std::vector<double>>;

// Full symmetric matrix from the upper triangle.
inline Dense dense(const tendril::SparseMatrix& A) {
  Dense D(A.n, std::vector<double>(A.n, 0.0));
  for (int j = 0; j < A.n; ++j)
    for (int p = A.col_ptr[j]; p < A.col_ptr[j + 1]; ++p) D[A.row[p]][j] = D[j][A.row[p]] = A.value[p];
  return D;
}

// T: equations of `untied` (rows) to equations of `tied` (columns). Both models have the same
// bodies and constraints; `tied` adds ties, whose slaves are free DOFs of `untied`. T is
// written from the ties as given (chains followed here by repeated substitution), not from the
// kernel's resolved form.
inline Dense tie_matrix(const tendril::Model& untied, const tendril::Model& tied) {
  // Column of T per DOF of the tied model, as a dense row over tied equations.
  const int nd = tied.num_dofs(), ne = tied.num_equations();
  Dense col(nd, std::vector<double>(ne, 0.0));
  std::vector<int> slave_of(nd, -1);
  for (std::size_t i = 0; i < tied.ties().size(); ++i) {
    const auto& s = tied.ties()[i].slave;
    slave_of[tied.node_first_dof(s.node) + s.component] = int(i);
  }
  std::vector<char> done(nd, 0);
  // Up to nd passes: a slave is done once all its masters are.
  for (int pass = 0; pass <= nd; ++pass)
    for (int d = 0; d < nd; ++d) {
      if (done[d]) continue;
      if (slave_of[d] < 0) {
        if (tied.equation(d) >= 0) col[d][tied.equation(d)] = 1.0;
        done[d] = 1;
        continue;
      }
      bool ready = true;
      for (const auto& m : tied.ties()[slave_of[d]].masters) ready = ready && done[tied.node_first_dof(m.node) + m.component];
      if (!ready) continue;
      for (const auto& m : tied.ties()[slave_of[d]].masters) {
        const int md = tied.node_first_dof(m.node) + m.component;
        for (int e = 0; e < ne; ++e) col[d][e] += m.weight * col[md][e];
      }
      done[d] = 1;
    }
  Dense T(untied.num_equations(), std::vector<double>(ne, 0.0));
  for (int e = 0; e < untied.num_equations(); ++e) T[e] = col[untied.equation_dof(e)];
  return T;
}

inline std::vector<double> tt_times(const Dense& T, const std::vector<double>& g) {
  std::vector<double> r(T.empty() ? 0 : T[0].size(), 0.0);
  for (std::size_t i = 0; i < T.size(); ++i)
    for (std::size_t j = 0; j < r.size(); ++j) r[j] += T[i][j] * g[i];
  return r;
}

inline Dense tt_a_t(const Dense& T, const Dense& A) {
  const std::size_t n = T.size(), m = T.empty() ? 0 : T[0].size();
  Dense AT(n, std::vector<double>(m, 0.0)), R(m, std::vector<double>(m, 0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < n; ++k)
      if (A[i][k] != 0)
        for (std::size_t j = 0; j < m; ++j) AT[i][j] += A[i][k] * T[k][j];
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = 0; a < m; ++a)
      if (T[i][a] != 0)
        for (std::size_t b = 0; b < m; ++b) R[a][b] += T[i][a] * AT[i][b];
  return R;
}

inline double max_abs(const Dense& A) {
  double m = 0;
  for (const auto& r : A)
    for (double v : r) m = std::max(m, std::abs(v));
  return m;
}

inline void expect_matrix_near(const Dense& A, const Dense& B, double rel, const char* what) {
  ASSERT_EQ(A.size(), B.size()) << what;
  const double tol = rel * std::max(max_abs(A), max_abs(B));
  for (std::size_t i = 0; i < A.size(); ++i)
    for (std::size_t j = 0; j < A.size(); ++j) EXPECT_NEAR(A[i][j], B[i][j], tol) << what << " (" << i << ", " << j << ")";
}

}  // namespace tie_test
