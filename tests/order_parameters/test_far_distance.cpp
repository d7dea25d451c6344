// far_distance (the first-self-contact measure) on curves whose value follows from geometry.
#include <gtest/gtest.h>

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
