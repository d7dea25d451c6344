// Friction at the surfaces of rotating sections (contact_law/section_slip.hpp):
//  - kinematics against the closed form of a section of radius r rolling on a plane (centre
//    moved by r theta, turned by theta about n x t): its surface point moves by
//    r (theta - sin theta) along the plane and r (1 - cos theta) off it, against r theta of the
//    centre line, so a rolling section's slip is of third order in the step's angle;
//  - the moment of a force at the surface point, (-r n) x f;
//  - the generalized force (F_k = c_k f, M_k = a_k m_k x f) against its finite differences on
//    translations and on rotation increments (m_k <- exp(e) m_k): the lagged tangent is the
//    symmetric part of the raw Jacobian, the exact one the raw Jacobian, in stick and in slip
//    with a stretched spring (so the moment's own turning term is loaded).
#include <cmath>
#include <functional>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <contact_law/friction.hpp>
#include <contact_law/hertz.hpp>
#include <contact_law/section_slip.hpp>

namespace cl = tendril::contact_law;
using cl::Mat3;
using cl::Vec3;

namespace {

Vec3 rotated(const Vec3& e, const Vec3& v) {
  const double a = e.norm();
  return a > 0 ? Vec3(Eigen::AngleAxisd(a, e / a) * v) : v;
}

TEST(SectionSlip, ARollingSectionsSurfacePointMovesAtThirdOrder) {
  const double r = 0.01;
  const Vec3 n = Vec3::UnitZ(), t = Vec3::UnitX(), axis = n.cross(t);
  for (double theta : {1e-3, 1e-2, 0.1}) {
    // The section's rotation as a quaternion [w, x, y, z] from the identity.
    const Eigen::Quaterniond q(Eigen::AngleAxisd(theta, axis)), q0 = Eigen::Quaterniond::Identity();
    const double qa[4] = {q.w(), q.x(), q.y(), q.z()}, q0a[4] = {q0.w(), q0.x(), q0.y(), q0.z()};
    cl::SectionPoint p;
    p.rotates = true;
    p.arm = -r;  // c = 1, rho = -r: the surface faces the plane
    p.m = cl::turned_normal(qa, q0a, n);
    const Vec3 centre = r * n + r * theta * t;
    const Vec3 moved = centre + cl::section_offset(&p, 1);
    EXPECT_NEAR(moved.dot(t), r * (theta - std::sin(theta)), 1e-15);
    EXPECT_NEAR(moved.dot(n), r * (1 - std::cos(theta)), 1e-15);
    EXPECT_LT(std::abs(moved.dot(t)), r * std::pow(theta, 3) / 6 * 1.0001);
  }
}

TEST(SectionSlip, TheFrictionForceAtTheSurfaceHasTheMomentMinusRNCrossF) {
  const double r = 0.02;
  cl::SectionPoint p;
  p.rotates = true;
  p.arm = -r;
  p.m = Vec3(0.3, -0.2, 0.9).normalized();
  cl::FrictionResult f;
  f.force = Vec3(1.5, -0.7, 0.2);
  const double c = 1;
  const cl::SectionTerms t = cl::section_terms(&c, &p, 1, f, true);
  const Vec3 expected = (-r * p.m).cross(f.force);
  EXPECT_NEAR((t.moment.head<3>() - expected).norm(), 0, 1e-15);
}

// A pair of two vertices on a (weights 0.35, 0.65) and two on b (-0.45, -0.55), all rotating.
struct Pair {
  double c[4] = {0.35, 0.65, -0.45, -0.55};
  double rho[4] = {-0.01, -0.01, 0.015, 0.015};
  Vec3 x[4] = {Vec3(-0.3, 0.02, 0.011), Vec3(0.4, -0.03, 0.012), Vec3(0.05, -0.4, -0.012), Vec3(-0.02, 0.5, -0.013)};
  Vec3 m0[4];
  Pair() {
    const Vec3 n = Vec3(0.05, -0.03, 1).normalized();
    const Vec3 tilt[4] = {Vec3(0.1, 0, 0.05), Vec3(-0.05, 0.08, 0), Vec3(0, -0.1, 0.03), Vec3(0.07, 0.02, -0.06)};
    for (int k = 0; k < 4; ++k) m0[k] = rotated(tilt[k], n);  // as if turned since the step began
  }
};

// q = [x_0..x_3, e_0..e_3]: the generalized force [F_k; M_k] and the tangent -d/dq of it.
struct Evaluation {
  Eigen::VectorXd force;
  Eigen::MatrixXd stiffness;
};

Evaluation evaluate(const Pair& p, const Eigen::VectorXd& q, const cl::FrictionHistory& h, bool exact) {
  const cl::FrictionCoefficients mu{0.5, 0.4};
  cl::SectionPoint s[4];
  Vec3 y = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    y += p.c[k] * q.segment<3>(3 * k);
    s[k].rotates = true;
    s[k].arm = p.c[k] * p.rho[k];
    s[k].m = rotated(q.segment<3>(12 + 3 * k), p.m0[k]);
  }
  const Vec3 xs = y + cl::section_offset(s, 4);
  cl::FrictionResult f;
  if (exact) {
    f = cl::friction_exact(mu, 2e4, h, xs, y, [](double d) {
      const cl::HertzResponse r = cl::hertz(1e4, 0.2 - d);
      return cl::NormalOfDistance{r.force, -r.stiffness};
    });
  } else {
    cl::FrictionLag lag;
    lag.normal = Vec3(0.05, -0.03, 1).normalized();
    lag.normal_force = 3.0;
    lag.stiffness = 2e4;
    f = cl::friction_lagged(mu, lag, h, xs);
  }
  const cl::SectionTerms t = cl::section_terms(p.c, s, 4, f, !exact);
  Evaluation e;
  e.force = Eigen::VectorXd::Zero(24);
  e.stiffness = Eigen::MatrixXd::Zero(24, 24);
  const Mat3 T = f.tangent + f.tangent_normal;
  for (int k = 0; k < 4; ++k) {
    e.force.segment<3>(3 * k) = p.c[k] * f.force;
    for (int l = 0; l < 4; ++l) e.stiffness.block<3, 3>(3 * k, 3 * l) = -p.c[k] * p.c[l] * T;
  }
  e.force.tail<12>() = t.moment;
  e.stiffness.block(0, 12, 12, 12) = t.K_xe;
  e.stiffness.block(12, 0, 12, 12) = t.K_ex;
  e.stiffness.block(12, 12, 12, 12) = t.K_ee;
  return e;
}

void check_tangent(bool exact, double stretch) {
  const Pair p;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(24);
  for (int k = 0; k < 4; ++k) q.segment<3>(3 * k) = p.x[k];
  // The anchor away from the slip point in the tangent plane by `stretch`.
  Evaluation e0 = evaluate(p, q, {}, exact);
  cl::SectionPoint s[4];
  Vec3 xs = Vec3::Zero();
  for (int k = 0; k < 4; ++k) xs += p.c[k] * p.x[k] + p.c[k] * p.rho[k] * p.m0[k];
  const cl::FrictionHistory h{xs - stretch * Vec3(0.8, 0.6, -0.0).normalized(), false};
  e0 = evaluate(p, q, h, exact);
  ASSERT_GT(e0.force.norm(), 0);
  Eigen::MatrixXd J(24, 24);
  for (int i = 0; i < 24; ++i) {
    const double step = 1e-7;
    Eigen::VectorXd a = q, b = q;
    a(i) += step;
    b(i) -= step;
    J.col(i) = -(evaluate(p, a, h, exact).force - evaluate(p, b, h, exact).force) / (2 * step);
  }
  const double scale = J.lpNorm<Eigen::Infinity>();
  if (exact) {
    EXPECT_LT((e0.stiffness - J).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
  } else {
    const Eigen::MatrixXd Jsym = 0.5 * (J + J.transpose());
    EXPECT_LT((e0.stiffness - Jsym).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
    EXPECT_LT((e0.stiffness - e0.stiffness.transpose()).lpNorm<Eigen::Infinity>(), 1e-12 * scale);
    // The raw Jacobian differs only by the rotation chart's skew term in the rotation blocks.
    EXPECT_LT((J - J.transpose()).topLeftCorner(12, 12).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
  }
}

TEST(SectionSlip, LaggedTangentIsTheSymmetricPartOfTheJacobianInStick) { check_tangent(false, 1e-5); }
TEST(SectionSlip, LaggedTangentIsTheSymmetricPartOfTheJacobianInSlip) { check_tangent(false, 1e-3); }
TEST(SectionSlip, ExactTangentIsTheJacobianInStick) { check_tangent(true, 1e-6); }
TEST(SectionSlip, ExactTangentIsTheJacobianInSlip) { check_tangent(true, 1e-3); }

}  // namespace
