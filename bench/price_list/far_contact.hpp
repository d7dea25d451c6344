#pragma once
// The first self-contact test of tests/reissner_beam/self_contact.hpp (the smallest distance
// between centreline segments more than n/8 apart along the ring) in O(n) instead of O(n^2):
// segments are binned by midpoint in a grid of cells as wide as the cutoff plus the longest
// segment, so every pair closer than the cutoff lies in neighbouring cells. Exact below the
// cutoff; above it the answer is only "farther than the cutoff" (+infinity). At 4000 elements
// the all-pairs test costs more per step than the step itself.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "self_contact.hpp"

namespace tendril::price_list {

inline double far_segment_distance_below(const std::vector<double>& x, int n, double cutoff) {
  using testing::P3;
  auto node = [&](int i) { i %= n; return P3{x[3 * i], x[3 * i + 1], x[3 * i + 2]}; };
  double longest = 0;
  for (int i = 0; i < n; ++i) {
    const P3 a = node(i), b = node(i + 1);
    longest = std::max(longest, std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]));
  }
  const double h = cutoff + longest;
  auto cell_of = [&](int i) {
    const P3 a = node(i), b = node(i + 1);
    std::array<long long, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = (long long)std::floor(0.5 * (a[k] + b[k]) / h);
    return c;
  };
  auto key = [](long long i, long long j, long long k) { return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL); };
  std::unordered_map<long long, std::vector<int>> cells;
  std::vector<std::array<long long, 3>> where(n);
  for (int i = 0; i < n; ++i) {
    where[i] = cell_of(i);
    cells[key(where[i][0], where[i][1], where[i][2])].push_back(i);
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i)
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk) {
          const auto it = cells.find(key(where[i][0] + di, where[i][1] + dj, where[i][2] + dk));
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (j <= i) continue;  // each pair once (a hash collision only adds candidates)
            const int sep = std::min(j - i, n - (j - i));
            if (8 * sep <= n) continue;
            const double d = testing::segment_distance(node(i), node(i + 1), node(j), node(j + 1));
            if (d < cutoff) best = std::min(best, d);
          }
        }
  return best;
}

}  // namespace tendril::price_list
