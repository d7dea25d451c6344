#pragma once
// Rotations stored as unit quaternions q = [w, x, y, z]; increments are rotation vectors
// (the tangent space). Convention: spatial (left) increments, R <- exp(theta^) R.
// Plain arrays keep this header free of Eigen at the plugin boundary.
#include <array>

namespace tendril::so3 {

using Quat = std::array<double, 4>;  // w, x, y, z
using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;  // row-major

Quat identity();
Quat multiply(const Quat& a, const Quat& b);  // a * b: rotate by b first, then a
Quat conjugate(const Quat& q);
Quat normalized(const Quat& q);
Vec3 rotate(const Quat& q, const Vec3& v);
Mat3 to_matrix(const Quat& q);
Quat from_matrix(const Mat3& R);
// exp: rotation vector -> unit quaternion (exact for all angles; series near zero).
Quat exp(const Vec3& theta);
// log: unit quaternion -> rotation vector with |theta| <= pi (the shortest rotation).
Vec3 log(const Quat& q);
// Tangent-space update used by every Newton iteration: q <- exp(dtheta) * q.
Quat spatial_update(const Quat& q, const Vec3& dtheta);

}  // namespace tendril::so3
