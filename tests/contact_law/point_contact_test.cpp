// The point law against a rigid surface: Hertz's closed form for a sphere on a flat rigid wall,
// the force as minus the energy's gradient, the tangent as minus the force's derivative (with
// the dashpot moving, on a curved surface), stick below and slip above mu_s F_n with the energy
// dissipated equal to mu_d F_n times the slip, and mu_s = 0 evaluating no friction.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <contact_law/point_contact.hpp>

namespace cl = tendril::contact_law;
using cl::Mat3;
using cl::Vec3;

namespace {

const double inf = std::numeric_limits<double>::infinity();

// The inside of a sphere of radius R about the origin (as the rigid cavity's field).
cl::SurfaceDistance sphere(const Vec3& x, double R) {
  cl::SurfaceDistance d;
  const double rho = x.norm();
  d.normal = -x / rho;
  d.distance = R - rho;
  d.hessian = -(Mat3::Identity() - d.normal * d.normal.transpose()) / rho;
  return d;
}

cl::SurfaceDistance plane(const Vec3& x) {
  cl::SurfaceDistance d;
  d.distance = x.z();
  d.normal = Vec3::UnitZ();
  return d;
}

TEST(PointContact, SphereOnARigidFlatWallFollowsHertz) {
  // Johnson (1985) eq. 4.23 with R* = r and 1/E* = (1 - nu^2)/E for a rigid wall.
  const double E = 2e7, nu = 0.3, r = 0.01;
  const cl::PointLaw law = cl::make_point_law({E, nu}, {inf, 0.25}, r, cl::no_damping(), 0, {});
  for (double delta : {1e-5, 1e-4, 1e-3}) {
    const Vec3 x(0.1, -0.2, r - delta);
    const cl::PointResult p = cl::evaluate_point(law, {}, cl::new_contact(x), x, plane(x), nullptr);
    const double expected = 4.0 / 3.0 * E / (1 - nu * nu) * std::sqrt(r) * std::pow(delta, 1.5);
    EXPECT_NEAR(p.normal_force, expected, 1e-12 * expected);
    EXPECT_NEAR(p.force.z(), expected, 1e-12 * expected);
    EXPECT_NEAR(p.energy, 0.4 * expected * delta, 1e-12 * expected * delta);
  }
}

TEST(PointContact, ElasticForceIsMinusTheEnergyGradientOnACurvedWall) {
  const cl::PointLaw law = cl::make_point_law({1e7, 0.3}, {1e8, 0.2}, 0.05, cl::no_damping(), 0, {});
  const Vec3 x(0.5, 0.6, 0.59);  // |x| = 0.9911: overlap 0.041 with R = 1
  auto energy = [&](const Vec3& y) { return cl::evaluate_point(law, {}, {}, y, sphere(y, 1.0), nullptr).energy; };
  const cl::PointResult p = cl::evaluate_point(law, {}, {}, x, sphere(x, 1.0), nullptr);
  ASSERT_TRUE(p.active);
  const double h = 1e-7;
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = Vec3::Unit(i) * h;
    const double fd = -(energy(x + e) - energy(x - e)) / (2 * h);
    EXPECT_NEAR(p.force[i], fd, 1e-6 * p.force.norm());
  }
}

TEST(PointContact, TangentIsMinusTheForceDerivativeWithDashpotAndFriction) {
  cl::PointLaw law = cl::make_point_law({1e7, 0.3}, {inf, 0.3}, 0.05, cl::damping_restitution(0.4), 0.2,
                                        cl::FrictionCoefficients::from_static(0.5));
  const Vec3 x0(0.5, 0.6, 0.59), v(0.3, -0.2, 0.5);
  const cl::PointLag lag = cl::begin_point_step(law, sphere(x0, 1.0), &v);
  ASSERT_TRUE(lag.touching);
  // Stick (anchor at x0, small trial motion) and slip (anchor far away).
  for (const Vec3& anchor : {x0, Vec3(x0 + Vec3(0.05, -0.04, 0.0))}) {
    const cl::FrictionHistory hist{anchor, false};
    const Vec3 x = x0 + Vec3(1e-5, 2e-5, -1e-5);
    const cl::PointResult p = cl::evaluate_point(law, lag, hist, x, sphere(x, 1.0), &v);
    ASSERT_TRUE(p.friction_evaluated);
    const double h = 1e-8;
    for (int j = 0; j < 3; ++j) {
      const Vec3 e = Vec3::Unit(j) * h;
      const Vec3 fp = cl::evaluate_point(law, lag, hist, x + e, sphere(x + e, 1.0), &v).force;
      const Vec3 fm = cl::evaluate_point(law, lag, hist, x - e, sphere(x - e, 1.0), &v).force;
      const Vec3 col = -(fp - fm) / (2 * h);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.stiffness(i, j), col[i], 1e-5 * p.stiffness.norm()) << i << j;
    }
  }
}

TEST(PointContact, SticksBelowAndSlipsAboveTheStaticLimitDissipatingMuDFnTimesTheSlip) {
  const double mu_s = 0.5, mu_d = 0.4;
  const cl::PointLaw law = cl::make_point_law({1e7, 0.3}, {inf, 0.3}, 0.01, cl::no_damping(), 0, {mu_s, mu_d});
  const Vec3 x0(0, 0, 0.009);  // overlap 1e-3
  const cl::PointLag lag = cl::begin_point_step(law, plane(x0), nullptr);
  const double Fn = lag.friction.normal_force, kt = lag.friction.stiffness;
  ASSERT_GT(Fn, 0);
  ASSERT_GT(kt, 0);
  const cl::FrictionHistory start = cl::new_contact(x0);
  const double limit = mu_s * Fn / kt;  // the largest stuck displacement
  const cl::PointResult stuck = cl::evaluate_point(law, lag, start, x0 + Vec3(0.99 * limit, 0, 0), plane(x0), nullptr);
  EXPECT_FALSE(stuck.friction.slipping);
  EXPECT_NEAR(stuck.friction.force.x(), -kt * 0.99 * limit, 1e-12 * Fn);
  const double travel = 10 * limit;
  const cl::PointResult slid = cl::evaluate_point(law, lag, start, x0 + Vec3(travel, 0, 0), plane(x0), nullptr);
  EXPECT_TRUE(slid.friction.slipping);
  EXPECT_NEAR(slid.friction.force.norm(), mu_d * Fn, 1e-12 * Fn);
  // The anchor moves so that the spring holds mu_d F_n: slip = travel - mu_d F_n / k_t.
  const double slip = travel - mu_d * Fn / kt;
  EXPECT_NEAR(slid.friction.slip, slip, 1e-12 * travel);
  EXPECT_NEAR(slid.friction.dissipated, mu_d * Fn * slip, 1e-12 * Fn * travel);
}

TEST(PointContact, NoFrictionCodeWithoutStaticFriction) {
  const cl::PointLaw law = cl::make_point_law({1e7, 0.3}, {inf, 0.3}, 0.01, cl::no_damping(), 0, {});
  const Vec3 x(0, 0, 0.009);
  const cl::PointLag lag = cl::begin_point_step(law, plane(x), nullptr);
  const cl::PointResult p = cl::evaluate_point(law, lag, cl::new_contact(x), x + Vec3(1e-3, 0, 0), plane(x), nullptr);
  EXPECT_TRUE(p.active);
  EXPECT_FALSE(p.friction_evaluated);
  EXPECT_EQ(p.force.x(), 0.0);
}

}  // namespace
