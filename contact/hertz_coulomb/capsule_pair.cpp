#include "capsule_pair.hpp"

#include <algorithm>
#include <cmath>

#include "segment_distance.hpp"

namespace tendril::hertz_coulomb {
namespace {

using Mat3 = Eigen::Matrix3d;

double sin2_degrees(double degrees) {
  const double s = std::sin(degrees * M_PI / 180.0);
  return s * s;
}

// beta as a function of s2 = sin^2(angle): the C² smoothstep from 1 (s2 <= lo) to 0 (s2 >= hi).
struct Step {
  double value, d1, d2;  // beta, d beta / d s2, d^2 beta / d s2^2
};
Step blend_step(double s2) {
  static const double lo = sin2_degrees(parallel_degrees), hi = sin2_degrees(crossing_degrees);
  if (s2 <= lo) return {1.0, 0.0, 0.0};
  if (s2 >= hi) return {0.0, 0.0, 0.0};
  const double w = hi - lo, t = (hi - s2) / w;
  return {t * t * t * (10.0 - 15.0 * t + 6.0 * t * t), -30.0 * t * t * (1 - t) * (1 - t) / w,
          60.0 * t * (1 - t) * (1 - 2 * t) / (w * w)};
}

bool degenerate(double A, double B) { return !(A > 0) || !(B > 0); }

}  // namespace

double capsule_blend_value(const Vec3* x) {
  const Vec3 u = x[1] - x[0], w = x[3] - x[2];
  const double A = u.squaredNorm(), B = w.squaredNorm(), p = u.dot(w);
  if (degenerate(A, B)) return 0.0;
  return blend_step(std::max(0.0, 1.0 - p * p / (A * B))).value;
}

CapsuleBlend capsule_blend(const Vec3* x, bool with_hessian) {
  CapsuleBlend b;
  const Vec3 u = x[1] - x[0], w = x[3] - x[2];
  const double A = u.squaredNorm(), B = w.squaredNorm(), p = u.dot(w);
  if (degenerate(A, B)) return b;
  // f = cos^2 = p^2 / (A B); s2 = 1 - f.
  const double f = p * p / (A * B);
  const Step st = blend_step(std::max(0.0, 1.0 - f));
  b.beta = st.value;
  if (st.d1 == 0 && st.d2 == 0) return b;
  const double k = 2 * p / (A * B);
  const Vec3 vu = w - (p / A) * u, vw = u - (p / B) * w;
  const Vec3 fu = k * vu, fw = k * vw;  // df/du, df/dw
  // Signs of the vertices in u = x1 - x0, w = x3 - x2.
  const double sign[4] = {-1, 1, -1, 1};
  const Vec3* part[4] = {&fu, &fu, &fw, &fw};
  Vec12 grad_s2;
  for (int i = 0; i < 4; ++i) grad_s2.segment<3>(3 * i) = -sign[i] * *part[i];
  b.gradient = st.d1 * grad_s2;
  if (!with_hessian) return b;
  const double c = 2 / (A * B);
  const Mat3 I = Mat3::Identity();
  const Mat3 Huu = c * vu * (w - 2 * p / A * u).transpose() + k * (-(p / A) * I - u * (w / A - 2 * p / (A * A) * u).transpose());
  const Mat3 Huw = c * vu * (u - 2 * p / B * w).transpose() + k * (I - u * u.transpose() / A);
  const Mat3 Hww = c * vw * (u - 2 * p / B * w).transpose() + k * (-(p / B) * I - w * (u / B - 2 * p / (B * B) * w).transpose());
  Mat12 hess_s2;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const bool iu = i < 2, ju = j < 2;
      const Mat3 H = iu && ju ? Huu : iu ? Huw : ju ? Mat3(Huw.transpose()) : Hww;
      hess_s2.block<3, 3>(3 * i, 3 * j) = -sign[i] * sign[j] * H;
    }
  b.hessian = st.d2 * grad_s2 * grad_s2.transpose() + st.d1 * hess_s2;
  return b;
}

double sample_radius(double r_sphere, double r_cylinder) {
  return std::sqrt(r_sphere * r_cylinder / (r_sphere + r_cylinder) * r_sphere);
}

ClosestPair sample_on_a(double s, const Vec3* x) {
  const Vec3 p = (1.0 - s) * x[0] + s * x[1];
  const ClosestPair q = point_segment(p, x[2], x[3]);  // c: p, b0, b1
  ClosestPair r = q;
  r.vertices = 4;
  r.c = {(1.0 - s) * q.c[0], s * q.c[0], q.c[1], q.c[2]};
  for (int j = 0; j < q.free; ++j) r.dc[j] = {(1.0 - s) * q.dc[j][0], s * q.dc[j][0], q.dc[j][1], q.dc[j][2]};
  r.local_a = {s, 0.0};
  r.feature_a = Feature::interior;
  return r;
}

ClosestPair sample_on_b(double s, const Vec3* x) {
  const Vec3 p = (1.0 - s) * x[2] + s * x[3];
  const ClosestPair q = point_segment(p, x[0], x[1]);  // x_q = p - point on a: negate it
  ClosestPair r;
  r.vertices = 4;
  r.c = {-q.c[1], -q.c[2], -(1.0 - s) * q.c[0], -s * q.c[0]};
  r.free = q.free;
  for (int j = 0; j < q.free; ++j) r.dc[j] = {-q.dc[j][1], -q.dc[j][2], -(1.0 - s) * q.dc[j][0], -s * q.dc[j][0]};
  r.point_a = q.point_b;
  r.point_b = p;
  r.distance = q.distance;
  r.local_a = {q.local_b[0], 0.0};
  r.local_b = {s, 0.0};
  r.feature_a = q.feature_b;
  r.feature_b = Feature::interior;
  return r;
}

}  // namespace tendril::hertz_coulomb
