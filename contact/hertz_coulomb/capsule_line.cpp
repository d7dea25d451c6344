#include "capsule_line.hpp"

#include <algorithm>
#include <cmath>

#include "point_triangle.hpp"

namespace tendril::hertz_coulomb {

CapsuleSampling capsule_sampling(double length, double radius) {
  CapsuleSampling s;
  if (!(radius > 0) || !(length > 0)) return s;
  s.pieces = std::clamp(int(std::ceil(length / radius)), 2, max_capsule_pieces);
  s.beads = length / radius;
  return s;
}

ClosestPair sample_triangle(double s, const Vec3* x) {
  const Vec3 p = (1.0 - s) * x[0] + s * x[1];
  const ClosestPair q = point_triangle(p, x[2], x[3], x[4]);
  ClosestPair r = q;
  r.vertices = 5;
  r.c = {};
  r.c[0] = (1.0 - s) * q.c[0];
  r.c[1] = s * q.c[0];
  for (int k = 1; k < 4; ++k) r.c[k + 1] = q.c[k];
  for (int j = 0; j < q.free; ++j) {
    r.dc[j] = {};
    r.dc[j][0] = (1.0 - s) * q.dc[j][0];
    r.dc[j][1] = s * q.dc[j][0];
    for (int k = 1; k < 4; ++k) r.dc[j][k + 1] = q.dc[j][k];
  }
  r.local_a = {s, 0.0};
  r.feature_a = Feature::interior;
  return r;
}

}  // namespace tendril::hertz_coulomb
