// Unit-quaternion rotations. exp/log are written to stay accurate near zero angle (Taylor
// series) and near pi (log picks the shortest rotation).
#include "tendril/so3.hpp"

#include <cmath>

namespace tendril::so3 {

Quat identity() { return {1.0, 0.0, 0.0, 0.0}; }

Quat multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quat conjugate(const Quat& q) { return {q[0], -q[1], -q[2], -q[3]}; }

Quat normalized(const Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

Vec3 rotate(const Quat& q, const Vec3& v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u = vector part
  const double w = q[0], ux = q[1], uy = q[2], uz = q[3];
  const double cx = uy * v[2] - uz * v[1], cy = uz * v[0] - ux * v[2], cz = ux * v[1] - uy * v[0];
  const double ccx = uy * cz - uz * cy, ccy = uz * cx - ux * cz, ccz = ux * cy - uy * cx;
  return {v[0] + 2 * (w * cx + ccx), v[1] + 2 * (w * cy + ccy), v[2] + 2 * (w * cz + ccz)};
}

Mat3 to_matrix(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

Quat from_matrix(const Mat3& R) {
  // Shepperd's method: pick the largest of w, x, y, z to divide by.
  const double tr = R[0] + R[4] + R[8];
  Quat q;
  if (tr >= R[0] && tr >= R[4] && tr >= R[8]) {
    const double s = 2 * std::sqrt(1 + tr);
    q = {0.25 * s, (R[7] - R[5]) / s, (R[2] - R[6]) / s, (R[3] - R[1]) / s};
  } else if (R[0] >= R[4] && R[0] >= R[8]) {
    const double s = 2 * std::sqrt(1 + R[0] - R[4] - R[8]);
    q = {(R[7] - R[5]) / s, 0.25 * s, (R[1] + R[3]) / s, (R[2] + R[6]) / s};
  } else if (R[4] >= R[8]) {
    const double s = 2 * std::sqrt(1 + R[4] - R[0] - R[8]);
    q = {(R[2] - R[6]) / s, (R[1] + R[3]) / s, 0.25 * s, (R[5] + R[7]) / s};
  } else {
    const double s = 2 * std::sqrt(1 + R[8] - R[0] - R[4]);
    q = {(R[3] - R[1]) / s, (R[2] + R[6]) / s, (R[5] + R[7]) / s, 0.25 * s};
  }
  if (q[0] < 0) q = {-q[0], -q[1], -q[2], -q[3]};
  return normalized(q);
}

Quat exp(const Vec3& t) {
  const double a2 = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
  const double a = std::sqrt(a2);
  double c, s;  // cos(a/2), sin(a/2)/a
  if (a < 1e-4) {
    c = 1 - a2 / 8 + a2 * a2 / 384;
    s = 0.5 - a2 / 48 + a2 * a2 / 3840;
  } else {
    c = std::cos(0.5 * a);
    s = std::sin(0.5 * a) / a;
  }
  return {c, s * t[0], s * t[1], s * t[2]};
}

Vec3 log(const Quat& qin) {
  Quat q = normalized(qin);
  if (q[0] < 0) q = {-q[0], -q[1], -q[2], -q[3]};  // shortest rotation, angle <= pi
  const double vn = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  // angle = 2 atan2(|v|, w); factor = angle / |v|, series near zero.
  double f;
  if (vn < 1e-8) {
    f = 2.0 / q[0] * (1 - vn * vn / (3 * q[0] * q[0]));
  } else {
    f = 2.0 * std::atan2(vn, q[0]) / vn;
  }
  return {f * q[1], f * q[2], f * q[3]};
}

Quat spatial_update(const Quat& q, const Vec3& dtheta) { return normalized(multiply(exp(dtheta), q)); }

}  // namespace tendril::so3
