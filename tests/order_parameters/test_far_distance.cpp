// far_distance (the first-self-contact measure) on curves whose value follows from geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>

#include "shapes.hpp"

namespace order = tendril::order;
using shapes::kPi;
using shapes::Point;

TEST(FarDistance, RegularPolygonNearestFarChordEnds) {
  // 60 edges of a circle of radius a: L/8 = 7.5 edges, so the nearest counted pair has its near
  // ends 8 edges apart, and chords that far apart are closest at those ends: 2 a sin(8 pi / 60).
  const double a = 0.7;
  const auto ring = shapes::sample([&](double t) { return Point{a * std::cos(t), a * std::sin(t), 0.0}; }, 60);
  EXPECT_NEAR(order::far_distance(ring), 2 * a * std::sin(8 * kPi / 60), 1e-13);
}

TEST(FarDistance, FinePolygonNearestFarChordEnds) {
  // As above with 1004 edges (L/8 = 125.5 edges, so 126): the pair lies among many runs of
  // segments whose boxes come near it, where pruning by boxes could go wrong.
  const double a = 1.3;
  const auto ring = shapes::sample([&](double t) { return Point{a * std::cos(t), a * std::sin(t), 0.0}; }, 1004);
  EXPECT_NEAR(order::far_distance(ring), 2 * a * std::sin(126 * kPi / 1004), 1e-12);
}

TEST(FarDistance, StadiumIsItsWidth) {
  // Two straight sides of length 4, w = 0.3 apart, joined by semicircles: facing points of the
  // sides are far apart along the curve and exactly w apart; nothing far apart is closer.
  const double w = 0.3, len = 4;
  std::vector<Point> p;
  for (int i = 0; i < 40; ++i) p.push_back(shapes::place({len * i / 40, 0, 0}));
  for (int i = 0; i < 10; ++i) {
    const double t = -kPi / 2 + kPi * i / 10;
    p.push_back(shapes::place({len + 0.5 * w * std::cos(t), 0.5 * w + 0.5 * w * std::sin(t), 0}));
  }
  for (int i = 0; i < 40; ++i) p.push_back(shapes::place({len - len * i / 40, w, 0}));
  for (int i = 0; i < 10; ++i) {
    const double t = kPi / 2 + kPi * i / 10;
    p.push_back(shapes::place({0.5 * w * std::cos(t), 0.5 * w + 0.5 * w * std::sin(t), 0}));
  }
  EXPECT_NEAR(order::far_distance(p), w, 1e-12);
}

TEST(FarDistance, TwiceWoundRingIsItsTubeDiameter) {
  // A ring wound twice on a torus tube of radius delta (lift 1): the points at t and t + pi sit
  // at the same angle 2t on opposite sides of the tube's cross-section, 2 delta apart, half a
  // length apart along the curve. The chords cut inside the tube by their sagitta (~3e-5 here).
  const double delta = 0.05;
  const double d = order::far_distance(shapes::wound_ring(800, 2, delta, 1.0));
  EXPECT_GT(d, 2 * delta * (1 - 1e-3));
  EXPECT_LE(d, 2 * delta + 1e-12);
}

namespace {

// Segment-segment distance by a different route than the library's: the minimum of the four
// end-to-segment distances, and the interior critical point when both parameters lie in (0, 1).
double point_segment(const Point& p, const Point& a, const Point& b) {
  double ab2 = 0, t = 0;
  for (int k = 0; k < 3; ++k) ab2 += (b[k] - a[k]) * (b[k] - a[k]), t += (p[k] - a[k]) * (b[k] - a[k]);
  t = ab2 > 0 ? std::clamp(t / ab2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (int k = 0; k < 3; ++k) d2 += std::pow(p[k] - a[k] - t * (b[k] - a[k]), 2);
  return std::sqrt(d2);
}

double segment_segment(const Point& p1, const Point& q1, const Point& p2, const Point& q2) {
  double best = std::min({point_segment(p1, p2, q2), point_segment(q1, p2, q2), point_segment(p2, p1, q1), point_segment(q2, p1, q1)});
  Point u, v, w;
  for (int k = 0; k < 3; ++k) u[k] = q1[k] - p1[k], v[k] = q2[k] - p2[k], w[k] = p1[k] - p2[k];
  auto dot = [](const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const double a = dot(u, u), b = dot(u, v), c = dot(v, v), d = dot(u, w), e = dot(v, w), den = a * c - b * b;
  if (den > 1e-12 * a * c) {
    const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
    if (s > 0 && s < 1 && t > 0 && t < 1) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += std::pow(w[k] + s * u[k] - t * v[k], 2);
      best = std::min(best, std::sqrt(d2));
    }
  }
  return best;
}

// The definition, every pair of segments more than L/8 apart along the ring.
double far_distance_by_definition(const std::vector<Point>& p) {
  const int n = int(p.size());
  std::vector<double> s(n + 1, 0.0);
  for (int i = 0; i < n; ++i) s[i + 1] = s[i] + point_segment(p[i], p[(i + 1) % n], p[(i + 1) % n]);
  const double L = s[n];
  double best = INFINITY;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (std::min(std::max(0.0, s[j] - s[i + 1]), std::max(0.0, L - s[j + 1] + s[i])) > L / 8)
        best = std::min(best, segment_segment(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]));
  return best;
}

}  // namespace

TEST(FarDistance, CrumpledRingsMatchTheDefinitionOverEveryPair) {
  // Rings crumpled by random Fourier modes (as a packed filament is), of 50 to 1300 segments:
  // the box pruning must find the same closest far pair as all n^2 / 2 pairs, with runs of any
  // length (short runs make tight boxes, where an early stop or a wrong skip would show).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> amp(-1.0, 1.0);
  for (int n : {50, 97, 400, 1300}) {
    for (int trial = 0; trial < 3; ++trial) {
      std::array<std::array<double, 6>, 3> c;
      for (auto& row : c)
        for (double& x : row) x = amp(rng);
      const auto ring = shapes::sample([&](double t) {
        Point p{std::cos(t), std::sin(t), 0.0};
        for (int k = 0; k < 3; ++k)
          for (int m = 0; m < 3; ++m) p[k] += 0.6 * c[k][2 * m] * std::cos((m + 2) * t) + 0.6 * c[k][2 * m + 1] * std::sin((m + 2) * t);
        return p;
      }, n);
      const double expected = far_distance_by_definition(ring);
      EXPECT_NEAR(order::far_distance(ring), expected, 1e-12 * (1 + expected)) << n << " segments, trial " << trial;
      for (int run : {1, 2, 5, 13})
        EXPECT_NEAR(order::far_distance(ring, run), expected, 1e-12 * (1 + expected)) << n << " segments, trial " << trial << ", runs of " << run;
      // Wherever the numbering starts: the closest pair then spans the end and the start.
      for (int start = 1; start < 8; ++start) {
        auto renumbered = ring;
        std::rotate(renumbered.begin(), renumbered.begin() + start * n / 8, renumbered.end());
        EXPECT_NEAR(order::far_distance(renumbered, 5), expected, 1e-12 * (1 + expected)) << n << " segments, trial " << trial << ", from " << start * n / 8;
      }
    }
  }
}
