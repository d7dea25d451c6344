#include "self_exclusion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "primitive_distance.hpp"

namespace tendril::hertz_coulomb {

FilamentExclusion::FilamentExclusion(std::vector<Segment> segments, std::vector<double> bodies_closed_length,
                                     double arclength)
    : segments_(std::move(segments)), closed_length_(std::move(bodies_closed_length)), arclength_(arclength) {}

bool FilamentExclusion::excluded(int i, int j) const {
  const Segment& a = segments_[i];
  const Segment& b = segments_[j];
  if (a.body != b.body) return false;
  // Gap between the arclength intervals (0 if they touch or overlap).
  double gap = std::max({0.0, b.s0 - a.s1, a.s0 - b.s1});
  const double L = a.body < int(closed_length_.size()) ? closed_length_[a.body] : 0.0;
  if (L > 0) gap = std::min(gap, std::max(0.0, L - (std::max(a.s1, b.s1) - std::min(a.s0, b.s0))));
  return gap < arclength_;
}

bool SheetExclusion::excluded(int i, int j) const {
  const Triangle& a = triangles_[i];
  const Triangle& b = triangles_[j];
  if (a.body != b.body) return false;
  for (int u : a.vertices)
    for (int v : b.vertices)
      if (u == v) return true;
  return false;
}

SheetReferenceExclusion::SheetReferenceExclusion(const std::vector<Vec3>& points,
                                                 const std::vector<std::array<int, 3>>& triangles,
                                                 const std::vector<int>& body, double distance)
    : built_(true), near_(triangles.size()) {
  if (!(distance > 0) || triangles.empty()) return;
  // Bounding spheres (centroid, radius) on a hashed grid whose cell is at least the largest
  // reach, so that every candidate lies in the 27 cells around a triangle's centroid.
  const std::size_t n = triangles.size();
  std::vector<Vec3> centre(n);
  std::vector<double> radius(n);
  double reach = distance;
  for (std::size_t t = 0; t < n; ++t) {
    centre[t] = (points[triangles[t][0]] + points[triangles[t][1]] + points[triangles[t][2]]) / 3.0;
    radius[t] = 0;
    for (int k : triangles[t]) radius[t] = std::max(radius[t], (points[k] - centre[t]).norm());
    reach = std::max(reach, distance + 2 * radius[t]);
  }
  const double cell = reach;
  auto key = [&](long i, long j, long k) { return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791); };
  auto index = [&](double v) { return long(std::floor(v / cell)); };
  std::unordered_multimap<long, int> grid;
  grid.reserve(n);
  for (std::size_t t = 0; t < n; ++t)
    grid.emplace(key(index(centre[t].x()), index(centre[t].y()), index(centre[t].z())), int(t));
  for (std::size_t t = 0; t < n; ++t) {
    const long ci = index(centre[t].x()), cj = index(centre[t].y()), ck = index(centre[t].z());
    for (long di = -1; di <= 1; ++di)
      for (long dj = -1; dj <= 1; ++dj)
        for (long dk = -1; dk <= 1; ++dk) {
          const auto range = grid.equal_range(key(ci + di, cj + dj, ck + dk));
          for (auto it = range.first; it != range.second; ++it) {
            const std::size_t u = std::size_t(it->second);
            if (u <= t || body[u] != body[t]) continue;
            if ((centre[u] - centre[t]).norm() - radius[u] - radius[t] >= distance) continue;
            const Vec3 a[3] = {points[triangles[t][0]], points[triangles[t][1]], points[triangles[t][2]]};
            const Vec3 b[3] = {points[triangles[u][0]], points[triangles[u][1]], points[triangles[u][2]]};
            if (triangle_triangle(a, b).distance < distance) near_[t].push_back(int(u)), near_[u].push_back(int(t));
          }
        }
  }
  for (auto& list : near_) std::sort(list.begin(), list.end()), list.erase(std::unique(list.begin(), list.end()), list.end());
}

bool SheetReferenceExclusion::excluded(int i, int j) const {
  if (std::size_t(i) >= near_.size()) return false;
  const auto& list = near_[std::size_t(i)];
  return std::binary_search(list.begin(), list.end(), j);
}

std::size_t SheetReferenceExclusion::pairs() const {
  std::size_t count = 0;
  for (const auto& list : near_) count += list.size();
  return count / 2;
}

}  // namespace tendril::hertz_coulomb
