// Rotations (core/src/so3.cpp) against closed forms: exp/log inverse pairs, orthonormal
// matrices, quaternion/matrix consistency and the Baker-Campbell-Hausdorff series of SO(3).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tendril/so3.hpp"

namespace so3 = tendril::so3;
using so3::Quat;
using so3::Vec3;

namespace {

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double dist(const Vec3& a, const Vec3& b) { return norm(add(a, scale(-1, b))); }
double qnorm(const Quat& q) { return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]); }
double qdist(const Quat& a, const Quat& b) {
  double s = 0;
  for (int i = 0; i < 4; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}
// Distance between rotations: q and -q are the same rotation.
double rot_dist(const Quat& a, const Quat& b) { return std::min(qdist(a, b), qdist(a, {-b[0], -b[1], -b[2], -b[3]})); }

Vec3 random_vector(std::mt19937_64& rng, double max_norm) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3 v{n(rng), n(rng), n(rng)};
  return scale(max_norm * u(rng) / norm(v), v);
}

Quat random_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quat q{n(rng), n(rng), n(rng), n(rng)};
  const double s = qnorm(q);
  return {q[0] / s, q[1] / s, q[2] / s, q[3] / s};
}

// exp in long double straight from the definition: [cos(a/2), sin(a/2) theta/a].
Quat exp_reference(const Vec3& t) {
  const long double a = std::sqrt((long double)t[0] * t[0] + (long double)t[1] * t[1] + (long double)t[2] * t[2]);
  const long double s = std::sin(a / 2) / a;
  return {double(std::cos(a / 2)), double(s * t[0]), double(s * t[1]), double(s * t[2])};
}

}  // namespace

TEST(So3, ExpAndLogAreInverseForRandomVectors) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 t = random_vector(rng, M_PI * 0.999);
    const Quat q = so3::exp(t);
    EXPECT_NEAR(qnorm(q), 1.0, 1e-15);
    EXPECT_LT(dist(so3::log(q), t), 1e-13) << "|theta| = " << norm(t);
  }
}

TEST(So3, ExpMatchesClosedFormAcrossTheSeriesSwitch) {
  // so3::exp switches to a Taylor series for small angles; both sides must agree with the
  // closed form to rounding.
  for (double a : {1e-12, 1e-8, 5e-5, 0.99e-4, 1.0e-4, 1.01e-4, 2e-4, 1e-2, 1.0, 3.0}) {
    const Vec3 t = scale(a / std::sqrt(3.0), {1.0, -1.0, 1.0});
    const Quat q = so3::exp(t), r = exp_reference(t);
    // Rounding of the angle itself moves cos(a/2) by ~eps a, hence the min(a, 1) floor.
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(q[k], r[k], 1e-15 * std::max(std::fabs(r[k]), std::min(a, 1.0))) << "a = " << a << " k = " << k;
    EXPECT_NEAR(qnorm(q), 1.0, 1e-15);
  }
}

TEST(So3, LogIsAccurateNearZero) {
  for (double a : {0.0, 1e-300, 1e-14, 1e-10, 0.99e-8, 1.01e-8, 1e-6, 1e-3}) {
    const Vec3 t = scale(a / std::sqrt(14.0), {1.0, 2.0, -3.0});
    const Vec3 l = so3::log(so3::exp(t));
    if (a == 0) {
      EXPECT_EQ(norm(l), 0.0);
    } else {
      EXPECT_LT(dist(l, t), 1e-15 * a) << "a = " << a;
    }
  }
}

TEST(So3, LogIsAccurateNearPi) {
  const Vec3 axis = scale(1 / std::sqrt(6.0), {1.0, -2.0, 1.0});
  for (double gap : {1e-3, 1e-6, 1e-9}) {
    const Vec3 t = scale(M_PI - gap, axis);
    EXPECT_LT(dist(so3::log(so3::exp(t)), t), 1e-12) << "gap = " << gap;
  }
  // Exactly pi: theta and -theta are the same rotation; log returns one of them.
  const Vec3 t = scale(M_PI, axis);
  const Vec3 l = so3::log(so3::exp(t));
  EXPECT_NEAR(norm(l), M_PI, 1e-12);
  EXPECT_LT(std::min(dist(l, t), dist(l, scale(-1, t))), 1e-12);
}

TEST(So3, LogOfQAndMinusQAgree) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 500; ++i) {
    const Quat q = random_quat(rng);
    const Vec3 a = so3::log(q), b = so3::log({-q[0], -q[1], -q[2], -q[3]});
    EXPECT_LT(dist(a, b), 1e-14);
    EXPECT_LE(norm(a), M_PI + 1e-14);
  }
}

TEST(So3, MatrixIsOrthonormalWithDeterminantOne) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 500; ++i) {
    const auto R = so3::to_matrix(random_quat(rng));
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        double s = 0;
        for (int k = 0; k < 3; ++k) s += R[3 * k + a] * R[3 * k + b];  // (R^T R)_ab
        EXPECT_NEAR(s, a == b ? 1.0 : 0.0, 1e-14);
      }
    const double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) + R[2] * (R[3] * R[7] - R[4] * R[6]);
    EXPECT_NEAR(det, 1.0, 1e-14);
  }
}

TEST(So3, MatrixOfExpIsRodriguesFormula) {
  // R = I + sin(a) K + (1 - cos(a)) K^2 for the unit axis' cross-product matrix K.
  const Vec3 t{0.3, -0.7, 1.1};
  const double a = norm(t);
  const Vec3 n = scale(1 / a, t);
  const double K[9] = {0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0};
  const auto R = so3::to_matrix(so3::exp(t));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double K2 = 0;
      for (int k = 0; k < 3; ++k) K2 += K[3 * i + k] * K[3 * k + j];
      EXPECT_NEAR(R[3 * i + j], (i == j) + std::sin(a) * K[3 * i + j] + (1 - std::cos(a)) * K2, 1e-15);
    }
}

TEST(So3, RotateEqualsMatrixProduct) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 500; ++i) {
    const Quat q = random_quat(rng);
    const Vec3 v = random_vector(rng, 10.0);
    const auto R = so3::to_matrix(q);
    const Vec3 r = so3::rotate(q, v);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r[k], R[3 * k] * v[0] + R[3 * k + 1] * v[1] + R[3 * k + 2] * v[2], 1e-13);
    // and the product convention: rotate(a*b, v) = rotate(a, rotate(b, v))
    const Quat p = random_quat(rng);
    EXPECT_LT(dist(so3::rotate(so3::multiply(p, q), v), so3::rotate(p, so3::rotate(q, v))), 1e-13);
  }
}

TEST(So3, FromMatrixInvertsToMatrixUpToSign) {
  std::mt19937_64 rng(9);
  std::vector<Quat> qs;
  for (int i = 0; i < 500; ++i) qs.push_back(random_quat(rng));
  // Rotations by nearly pi about each axis drive every branch of the trace/diagonal pivot.
  for (const Vec3 axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}, Vec3{1, 1, 1}})
    for (double a : {M_PI, M_PI - 1e-7, 2.5, 1e-9}) qs.push_back(so3::exp(scale(a / norm(axis), axis)));
  for (const Quat& q : qs) {
    const Quat r = so3::from_matrix(so3::to_matrix(q));
    EXPECT_NEAR(qnorm(r), 1.0, 1e-15);
    EXPECT_LT(rot_dist(r, q), 1e-14);
  }
}

TEST(So3, SpatialUpdateIsLeftMultiplication) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 200; ++i) {
    const Quat q = random_quat(rng);
    const Vec3 d = random_vector(rng, 2.0), v = random_vector(rng, 1.0);
    const Quat u = so3::spatial_update(q, d);
    EXPECT_NEAR(qnorm(u), 1.0, 1e-15);
    // The increment acts in the spatial frame: first q, then exp(d).
    EXPECT_LT(dist(so3::rotate(u, v), so3::rotate(so3::exp(d), so3::rotate(q, v))), 1e-14);
  }
}

// Baker-Campbell-Hausdorff on so(3), where the Lie bracket is the cross product:
//   log(exp(a) exp(b)) = a + b + 1/2 a x b + 1/12 (a x (a x b) + b x (b x a)) + O(eps^4).
// The truncation errors must fall with the predicted orders when a and b shrink together.
TEST(So3, ComposedIncrementsFollowBakerCampbellHausdorff) {
  const Vec3 a0{0.3, -0.2, 0.5}, b0{-0.4, 0.6, 0.1};
  auto errors = [&](double eps, double& e1, double& e2, double& e3) {
    const Vec3 a = scale(eps, a0), b = scale(eps, b0);
    const Vec3 z = so3::log(so3::spatial_update(so3::exp(b), a));  // exp(a) exp(b)
    const Vec3 first = add(a, b);
    const Vec3 second = add(first, scale(0.5, cross(a, b)));
    const Vec3 third = add(second, scale(1.0 / 12, add(cross(a, cross(a, b)), cross(b, cross(b, a)))));
    e1 = dist(z, first);
    e2 = dist(z, second);
    e3 = dist(z, third);
  };
  double p1, p2, p3, q1, q2, q3;
  errors(0.01, p1, p2, p3);
  errors(0.005, q1, q2, q3);
  // Halving eps divides the remainder by 2^2, 2^3 and 2^4 (to within a few percent).
  EXPECT_NEAR(std::log2(p1 / q1), 2.0, 0.05);
  EXPECT_NEAR(std::log2(p2 / q2), 3.0, 0.05);
  EXPECT_NEAR(std::log2(p3 / q3), 4.0, 0.05);
  // And the second-order formula is already accurate at small angles.
  EXPECT_LT(q2, 1e-7);
}

TEST(So3, IdentityConjugateAndNormalize) {
  const Quat q = so3::exp({0.2, 0.4, -0.1});
  EXPECT_LT(qdist(so3::multiply(q, so3::conjugate(q)), so3::identity()), 1e-15);
  const Quat iq = so3::multiply(so3::identity(), q);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(iq[k], q[k]);
  const Quat n = so3::normalized({2.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(n[0], 1.0);
  EXPECT_EQ(norm(so3::log(so3::identity())), 0.0);
}
