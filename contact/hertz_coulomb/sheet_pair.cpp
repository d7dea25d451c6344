#include "sheet_pair.hpp"

#include "point_triangle.hpp"

namespace tendril::hertz_coulomb {

const std::array<SheetSample, sheet_rule_points>& sheet_rule() {
  // D. A. Dunavant, Int. J. Numer. Meth. Eng. 21 (1985) 1129, degree 4.
  constexpr double a = 0.445948490915965, wa = 0.223381589678011;
  constexpr double c = 0.091576213509771, wc = 1.0 / 3.0 - wa;  // 0.109951743655322: the sum is 1
  static const std::array<SheetSample, sheet_rule_points> rule = {{
      {{1 - 2 * a, a, a}, wa},
      {{a, 1 - 2 * a, a}, wa},
      {{a, a, 1 - 2 * a}, wa},
      {{1 - 2 * c, c, c}, wc},
      {{c, 1 - 2 * c, c}, wc},
      {{c, c, 1 - 2 * c}, wc},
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

}  // namespace tendril::hertz_coulomb
