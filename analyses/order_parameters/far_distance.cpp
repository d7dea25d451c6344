// The smallest distance between far-apart parts of a closed centreline (docs/order-parameters.md,
// "First self-contact"): segments more than an eighth of the ring apart along it, so that
// neighbours, always closer than 2r when elements are shorter than the diameter, never count.
#include <algorithm>
#include <cmath>

#include "order_parameters.hpp"

namespace tendril::order {
namespace {

double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// Segments [p1, q1], [p2, q2]: closest points by clamped parameters (Ericson, Real-Time
// Collision Detection, 5.1.9), exact for parallel segments too.
double segment_distance(const Point& p1, const Point& q1, const Point& p2, const Point& q2) {
  const Point d1 = sub(q1, p1), d2 = sub(q2, p2), r = sub(p1, p2);
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0, t = 0;
  if (a <= 1e-300 && e <= 1e-300) return std::sqrt(dot(r, r));
  if (a <= 1e-300) t = std::clamp(f / e, 0.0, 1.0);
  else {
    const double c = dot(d1, r);
    if (e <= 1e-300) s = std::clamp(-c / a, 0.0, 1.0);
    else {
      const double b = dot(d1, d2), denom = a * e - b * b;
      s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  Point g;
  for (int i = 0; i < 3; ++i) g[i] = p1[i] + d1[i] * s - p2[i] - d2[i] * t;
  return std::sqrt(dot(g, g));
}

}  // namespace

// Every pair of segments would be n^2 / 2 distances: 8e6 a step at the paper's 4000 elements.
// Runs of consecutive segments in a box each bound the distances between their segments from
// below, so box pairs are visited nearest first and the rest are skipped once their bound
// reaches the best distance found. The minimum is the plain double loop's (to the rounding of a
// bound that equals its distance).
double far_distance(const std::vector<Point>& points) { return far_distance(points, 32); }

double far_distance(const std::vector<Point>& points, int run) {
  const int n = int(points.size());
  run = std::max(1, run);
  if (n < 8) return INFINITY;
  // Arclength at the start of every segment, to measure separations along the ring.
  std::vector<double> s(n + 1, 0.0);
  for (int i = 0; i < n; ++i) s[i + 1] = s[i] + std::sqrt(dot(sub(points[(i + 1) % n], points[i]), sub(points[(i + 1) % n], points[i])));
  const double L = s[n];
  // Separation of the segments' nearest ends (i < j), the shorter way round.
  auto along = [&](int i, int j) { return std::min(std::max(0.0, s[j] - s[i + 1]), std::max(0.0, L - s[j + 1] + s[i])); };

  struct Box {
    int first, last;  // segments [first, last)
    Point lo, hi;
  };
  std::vector<Box> boxes;
  for (int first = 0; first < n; first += run) {
    Box b{first, std::min(n, first + run), points[first], points[first]};
    for (int i = first; i <= b.last; ++i)
      for (int k = 0; k < 3; ++k) {
        b.lo[k] = std::min(b.lo[k], points[i % n][k]);
        b.hi[k] = std::max(b.hi[k], points[i % n][k]);
      }
    boxes.push_back(b);
  }
  struct BoxPair {
    double bound;
    int a, b;
  };
  std::vector<BoxPair> pairs;
  for (int a = 0; a < int(boxes.size()); ++a)
    for (int b = a; b < int(boxes.size()); ++b) {
      const Box &A = boxes[a], &B = boxes[b];
      double gap2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double g = std::max({0.0, A.lo[k] - B.hi[k], B.lo[k] - A.hi[k]});
        gap2 += g * g;
      }
      pairs.push_back({std::sqrt(gap2), a, b});
    }
  std::sort(pairs.begin(), pairs.end(), [](const BoxPair& p, const BoxPair& q) { return p.bound < q.bound; });

  double best = INFINITY;
  for (const BoxPair& bp : pairs) {
    if (bp.bound >= best) break;
    const Box &A = boxes[bp.a], &B = boxes[bp.b];
    for (int i = A.first; i < A.last; ++i)
      for (int j = bp.a == bp.b ? i + 1 : B.first; j < B.last; ++j) {
        if (along(i, j) <= L / 8) continue;
        best = std::min(best, segment_distance(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n]));
      }
  }
  return best;
}

}  // namespace tendril::order
