#pragma once
// A stiffness-like SPD matrix with the sparsity of a hexahedral solid mesh: nodes on an
// nx*ny*nz grid, 3 DOFs per node, every node coupled to its 26 neighbours (the node-to-node
// graph of trilinear hex elements, 81 nonzeros per row in the interior).
//
// Each neighbour pair (a, b) acts as an elastic link with direction e and stiffness 1/|d|:
// block B = (e e^T + 0.1 I) / |d| added as [B -B; -B B], which is positive semi-definite.
// The 0.1 I part couples all components (like Poisson coupling) so the only zero-energy
// modes are rigid translations; an elastic support on the z = 0 face removes them.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

#include "tendril/sparse_matrix.hpp"

namespace tendril::bench {

inline SparseMatrix elastic_grid(int nx, int ny, int nz) {
  const int n = 3 * nx * ny * nz;
  auto node = [&](int x, int y, int z) { return x + nx * (y + ny * z); };
  struct Triplet {
    int col, row;
    double v;
  };
  std::vector<Triplet> t;
  t.reserve(size_t(n) * 60);
  auto add = [&](int i, int j, double v) {  // keep the upper triangle only
    if (i <= j) t.push_back({j, i, v});
    else t.push_back({i, j, v});
  };
  auto add_block = [&](int a, int b, const std::array<double, 9>& B, double sign) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (a != b || r <= c) add(3 * a + r, 3 * b + c, sign * B[3 * r + c]);
  };

  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const int a = node(x, y, z);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int X = x + dx, Y = y + dy, Z = z + dz;
              if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
              const int b = node(X, Y, Z);
              if (b <= a) continue;  // each link once
              const double len = std::sqrt(double(dx * dx + dy * dy + dz * dz));
              const double e[3] = {dx / len, dy / len, dz / len};
              std::array<double, 9> B;
              for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) B[3 * r + c] = (e[r] * e[c] + (r == c ? 0.1 : 0.0)) / len;
              add_block(a, a, B, 1.0);
              add_block(b, b, B, 1.0);
              add_block(a, b, B, -1.0);
            }
        if (z == 0)
          for (int r = 0; r < 3; ++r) add(3 * a + r, 3 * a + r, 1.0);  // elastic support
      }

  std::sort(t.begin(), t.end(),
            [](const Triplet& p, const Triplet& q) { return std::tie(p.col, p.row) < std::tie(q.col, q.row); });
  SparseMatrix A;
  A.n = n;
  A.pattern_id = 1;
  A.col_ptr.assign(size_t(n) + 1, 0);
  for (size_t k = 0; k < t.size(); ++k) {
    if (k > 0 && t[k].col == t[k - 1].col && t[k].row == t[k - 1].row) {
      A.value.back() += t[k].v;
      continue;
    }
    A.row.push_back(t[k].row);
    A.value.push_back(t[k].v);
    ++A.col_ptr[size_t(t[k].col) + 1];
  }
  for (int j = 0; j < n; ++j) A.col_ptr[size_t(j) + 1] += A.col_ptr[size_t(j)];
  return A;
}

}  // namespace tendril::bench
