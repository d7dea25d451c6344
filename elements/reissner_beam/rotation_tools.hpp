#pragma once
// Small SO(3) helpers in Eigen for the co-rotational beam: the rotation logarithm, the
// inverse of the (left) tangent operator of the exponential map and its derivative.
//
// Conventions (as the kernel's so3.hpp): R <- exp(phi^) R, spatial (left) increments.
// For R = exp(theta^), a left variation dR R^T = (dw)^ relates to d(theta) by
//   dw = T(theta) dtheta,   T^{-1}(theta) = I - 1/2 theta^ + beta(|theta|) theta^2,
//   beta(t) = (1 - (t/2) cot(t/2)) / t^2
// (Battini & Pacoste 2002, eq. for T_s^{-1}; Simo & Vu-Quoc 1986).
#include <cmath>

#include <Eigen/Dense>

namespace tendril::beam {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Rotation matrix of a unit quaternion stored [w, x, y, z].
inline Mat3 quat_to_matrix(const double* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

// Rotation vector with |theta| <= pi (the shortest rotation).
inline Vec3 rotation_log(const Mat3& R) {
  Eigen::Quaterniond q(R);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-8) return (2.0 / q.w()) * (1.0 - s * s / (3.0 * q.w() * q.w())) * v;
  return (2.0 * std::atan2(s, q.w()) / s) * v;
}

inline Mat3 rotation_exp(const Vec3& theta) {
  const double t = theta.norm();
  if (t < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(t, theta / t).toRotationMatrix();
}

// beta(t) and beta'(t)/t; series below t = 0.3 where the closed forms cancel badly.
// 1 - (t/2)cot(t/2) = sum_n |B_2n| t^2n / (2n)!  (Bernoulli numbers).
inline void tangent_beta(double t, double& beta, double& dbeta_over_t) {
  if (t < 0.3) {
    const double t2 = t * t;
    beta = 1.0 / 12 + t2 * (1.0 / 720 + t2 * (1.0 / 30240 + t2 * (1.0 / 1209600 + t2 * 2.08767569878681e-8)));
    dbeta_over_t = 1.0 / 360 + t2 * (1.0 / 7560 + t2 * (1.0 / 201600 + t2 * 1.67014055902945e-7));
    return;
  }
  const double h = 0.5 * t;
  const double c = h / std::tan(h);                     // (t/2) cot(t/2)
  const double dc = 0.5 / std::tan(h) - 0.25 * t / (std::sin(h) * std::sin(h));
  beta = (1.0 - c) / (t * t);
  dbeta_over_t = (-dc / (t * t) - 2.0 * (1.0 - c) / (t * t * t)) / t;
}

// T^{-1}(theta): maps a left spin variation to the variation of the rotation vector.
inline Mat3 tangent_inverse(const Vec3& theta) {
  double b, db;
  tangent_beta(theta.norm(), b, db);
  const Mat3 S = skew(theta);
  return Mat3::Identity() - 0.5 * S + b * S * S;
}

// d/dtheta [ T^{-T}(theta) m ] for fixed m, where
// T^{-T} m = m + 1/2 theta x m + beta (theta (theta.m) - |theta|^2 m).
inline Mat3 tangent_inverse_transpose_derivative(const Vec3& theta, const Vec3& m) {
  const double t = theta.norm();
  double b, db;
  tangent_beta(t, b, db);
  const double tm = theta.dot(m);
  const Vec3 w = theta * tm - (t * t) * m;
  return -0.5 * skew(m) + b * (tm * Mat3::Identity() + theta * m.transpose() - 2.0 * m * theta.transpose()) +
         db * w * theta.transpose();
}

}  // namespace tendril::beam
