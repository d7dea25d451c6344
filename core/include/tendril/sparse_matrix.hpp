#pragma once
// Symmetric sparse matrix, upper triangle in compressed-column form (rows sorted per column).
// The pattern is built once per coupling topology; pattern_id changes when it is rebuilt so
// the solver knows when its symbolic analysis is stale.
#include <cstdint>
#include <vector>

namespace tendril {

struct SparseMatrix {
  int n = 0;
  std::vector<int> col_ptr;  // n + 1
  std::vector<int> row;      // nnz, row <= column
  std::vector<double> value; // nnz
  std::uint64_t pattern_id = 0;

  int nnz() const { return int(row.size()); }
  void set_zero() { value.assign(row.size(), 0.0); }
  // Position of (i, j) with i <= j, or -1 if not in the pattern (binary search).
  int find(int i, int j) const;
  // y = A x using the symmetric (full) matrix.
  void multiply(const double* x, double* y) const;
};

}  // namespace tendril
