#include "sheet_pair.hpp"

#include "point_triangle.hpp"

namespace tendril::hertz_coulomb {

const std::array<SheetSample, sheet_rule_points>& sheet_rule() {
  // The 7-point rule of degree 3 (vertices 1/20, edge midpoints 2/15, centroid 9/20; e.g.
  // Zienkiewicz & Taylor, The Finite Element Method, vol. 1, table 5.3 of triangle rules).
  constexpr double wv = 1.0 / 20, wm = 2.0 / 15, wc = 9.0 / 20, t = 1.0 / 3;
  static const std::array<SheetSample, sheet_rule_points> rule = {{
      {{1, 0, 0}, wv},
      {{0, 1, 0}, wv},
      {{0, 0, 1}, wv},
      {{0.5, 0.5, 0}, wm},
      {{0, 0.5, 0.5}, wm},
      {{0.5, 0, 0.5}, wm},
      {{t, t, t}, wc},
  }};
  return rule;
}

ClosestPair sheet_sample_on_a(const SheetSample& s, const Vec3* x) {
  const Vec3 p = s.b[0] * x[0] + s.b[1] * x[1] + s.b[2] * x[2];
  const ClosestPair q = point_triangle(p, x[3], x[4], x[5]);  // c: p, b0, b1, b2
  ClosestPair r = q;
  r.vertices = 6;
  r.c = {s.b[0] * q.c[0], s.b[1] * q.c[0], s.b[2] * q.c[0], q.c[1], q.c[2], q.c[3]};
  for (int j = 0; j < q.free; ++j)
    r.dc[j] = {s.b[0] * q.dc[j][0], s.b[1] * q.dc[j][0], s.b[2] * q.dc[j][0], q.dc[j][1], q.dc[j][2], q.dc[j][3]};
  r.local_a = {s.b[1], s.b[2]};
  r.feature_a = Feature::face;
  return r;
}

ClosestPair sheet_sample_on_b(const SheetSample& s, const Vec3* x) {
  const Vec3 p = s.b[0] * x[3] + s.b[1] * x[4] + s.b[2] * x[5];
  const ClosestPair q = point_triangle(p, x[0], x[1], x[2]);  // x_q = p - point on a: negate it
  ClosestPair r;
  r.vertices = 6;
  r.c = {-q.c[1], -q.c[2], -q.c[3], -s.b[0] * q.c[0], -s.b[1] * q.c[0], -s.b[2] * q.c[0]};
  r.free = q.free;
  for (int j = 0; j < q.free; ++j)
    r.dc[j] = {-q.dc[j][1], -q.dc[j][2], -q.dc[j][3], -s.b[0] * q.dc[j][0], -s.b[1] * q.dc[j][0], -s.b[2] * q.dc[j][0]};
  r.point_a = q.point_b;
  r.point_b = p;
  r.distance = q.distance;
  r.local_a = q.local_b;
  r.local_b = {s.b[1], s.b[2]};
  r.feature_a = q.feature_b;
  r.feature_b = Feature::face;
  return r;
}

DeepBarrier sheet_crossing_guard(double offset, double h_min) {
  // delta_0 = offset - h_min / 10; start is delta_0 over min(r, h) (deep_barrier.hpp).
  return make_deep_barrier(offset, h_min, (offset - 0.1 * h_min) / h_min, guard_strength);
}

}  // namespace tendril::hertz_coulomb
