// Coulomb stick–slip with a stick anchor: sticking below the static limit, the dissipation of a
// dragged contact against mu_d F_n times the slip distance, and the tangents (lagged and
// exact) against differences of the force.
#include <cmath>

#include <gtest/gtest.h>

#include "finite_difference.hpp"
#include "friction.hpp"
#include "hertz.hpp"

namespace hc = tendril::hertz_coulomb;
using hc::Vec3;
using hc_test::rel_diff;

namespace {
const hc::FrictionCoefficients mu = hc::FrictionCoefficients::from_static(0.5);
hc::FrictionLag lag(double fn, double kt) { return {Vec3::UnitZ(), fn, kt}; }
}  // namespace

TEST(Friction, DynamicCoefficientDefaultsToNineTenths) {
  EXPECT_DOUBLE_EQ(mu.mu_d, 0.45);
}

TEST(Friction, SticksBelowTheStaticLimit) {
  const double fn = 2.0, kt = 100.0;  // static limit: |u| = mu_s fn / kt = 0.01
  const Vec3 x0(0, 0, 1);
  const hc::FrictionHistory h = hc::new_contact(x0);
  // Tangential offset 0.009 (90 % of the limit), plus a normal offset that must not count.
  const Vec3 x = x0 + Vec3(0.009 * 0.6, 0.009 * 0.8, 0.3);
  const auto r = hc::friction_lagged(mu, lag(fn, kt), h, x);
  EXPECT_FALSE(r.slipping);
  EXPECT_NEAR((r.force - Vec3(-kt * 0.009 * 0.6, -kt * 0.009 * 0.8, 0)).norm(), 0, 1e-14);
  EXPECT_EQ(r.dissipated, 0.0);
  EXPECT_EQ(r.next.anchor, h.anchor);
  // Just above the limit it slips, at the dynamic force.
  const auto s = hc::friction_lagged(mu, lag(fn, kt), h, x0 + Vec3(0.0101, 0, 0));
  EXPECT_TRUE(s.slipping);
  EXPECT_NEAR(s.force.norm(), mu.mu_d * fn, 1e-14);
}

TEST(Friction, DraggedContactDissipatesMuDTimesNormalForceTimesSlip) {
  // Drag the contact 0.5 in 1000 steps at constant F_n. It sticks until the spring holds
  // mu_s F_n, then slides at mu_d F_n with the spring stretched mu_d F_n / k_t, so the slip
  // distance is 0.5 - mu_d F_n / k_t and the dissipation mu_d F_n times that.
  const double fn = 2.0, kt = 390.0, L = 0.5;
  const int steps = 1000;
  hc::FrictionHistory h = hc::new_contact(Vec3::Zero());
  double dissipated = 0, slip = 0;
  int slipping_steps = 0;
  for (int i = 1; i <= steps; ++i) {
    const Vec3 x(L * i / steps * std::cos(0.3), L * i / steps * std::sin(0.3), 0.01 * std::sin(i));
    const auto r = hc::friction_lagged(mu, lag(fn, kt), h, x);
    dissipated += r.dissipated;
    slip += r.slip;
    if (r.slipping) {
      ++slipping_steps;
      EXPECT_NEAR(r.force.norm(), mu.mu_d * fn, 1e-12);
      EXPECT_NEAR(r.force.dot(Vec3(std::cos(0.3), std::sin(0.3), 0)), -mu.mu_d * fn, 1e-9);
    }
    h = r.next;
  }
  const double expected_slip = L - mu.mu_d * fn / kt;
  EXPECT_NEAR(slip, expected_slip, 1e-12);
  EXPECT_NEAR(dissipated, mu.mu_d * fn * expected_slip, 1e-12);
  // Stuck for the first mu_s F_n / k_t = 0.00256 of travel: 5 steps of 0.0005.
  EXPECT_EQ(slipping_steps, steps - 5);
  EXPECT_TRUE(h.sliding);
}

TEST(Friction, ReversalSticksAgain) {
  const double fn = 1.0, kt = 50.0;
  hc::FrictionHistory h = hc::new_contact(Vec3::Zero());
  auto r = hc::friction_lagged(mu, lag(fn, kt), h, Vec3(0.1, 0, 0));  // slides
  ASSERT_TRUE(r.slipping);
  h = r.next;
  // Back by 0.01: the spring unloads elastically, force mu_d F_n - k_t 0.01.
  r = hc::friction_lagged(mu, lag(fn, kt), h, Vec3(0.09, 0, 0));
  EXPECT_FALSE(r.slipping);
  EXPECT_NEAR(r.force.x(), -(mu.mu_d * fn - kt * 0.01), 1e-12);
  EXPECT_FALSE(r.next.sliding);
}

TEST(Friction, LaggedTangentIsSymmetricAndMatchesDifferences) {
  const double fn = 2.0, kt = 100.0;
  const hc::FrictionHistory h{Vec3(0.01, -0.02, 0.5), false};
  auto force = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return hc::friction_lagged(mu, lag(fn, kt), h, Vec3(x)).force;
  };
  for (const Vec3& x : {Vec3(0.013, -0.018, 0.52), Vec3(0.05, 0.02, 0.45)}) {  // stick, slip
    const auto r = hc::friction_lagged(mu, lag(fn, kt), h, x);
    const Eigen::MatrixXd fd = hc_test::fd_jacobian(force, x, 1e-7);
    EXPECT_LT(rel_diff(r.tangent, fd), 1e-6) << (r.slipping ? "slip" : "stick");
    EXPECT_LT(rel_diff(r.tangent, r.tangent.transpose()), 1e-14);
    // The force is minus the gradient of its potential: 1/2 k_t |u|^2 (stick), mu_d F_n |u| (slip).
    auto potential = [&](const Eigen::VectorXd& y) {
      const Vec3 u = (Vec3(y) - h.anchor).cwiseProduct(Vec3(1, 1, 0));
      return r.slipping ? mu.mu_d * fn * u.norm() : 0.5 * kt * u.squaredNorm();
    };
    EXPECT_LT(rel_diff(-hc_test::fd_gradient(potential, x, 1e-7), r.force), 1e-7);
  }
}

TEST(Friction, ExactTangentMatchesDifferences) {
  // Two spheres' contact: normal along x, F_n Hertz in the distance.
  const double k = 50.0, offset = 1.0, kt = 30.0;
  auto normal = [&](double d) {
    const auto h = hc::hertz(k, offset - d);
    return hc::NormalOfDistance{h.force, -h.stiffness};
  };
  const hc::FrictionHistory h{Vec3(0.2, 0.1, 0.95), false};
  auto force = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return hc::friction_exact(mu, kt, h, Vec3(x), normal).force;
  };
  for (const Vec3& x : {Vec3(0.201, 0.1005, 0.949), Vec3(0.3, -0.05, 0.9)}) {  // stick, slip
    const auto r = hc::friction_exact(mu, kt, h, x, normal);
    const Eigen::MatrixXd fd = hc_test::fd_jacobian(force, x, 1e-7);
    EXPECT_LT(rel_diff(r.tangent, fd), 1e-6) << (r.slipping ? "slip" : "stick");
    // The force lies in the current tangent plane.
    EXPECT_NEAR(r.force.dot(x.normalized()), 0, 1e-12 * r.force.norm());
    if (r.slipping) {
      EXPECT_NEAR(r.force.norm(), mu.mu_d * normal(x.norm()).force, 1e-12);
      EXPECT_GT(rel_diff(r.tangent, r.tangent.transpose()), 1e-3);  // genuinely not symmetric
    }
  }
}

// Within a step a contact that slipped once slides on (contact/law README, "a slip latches"):
// between mu_d F_n and mu_s F_n a latched contact slips at mu_d F_n where the step's history
// would stick it at the spring's force. So across the latched limit the force is continuous,
// and at the static limit of the unlatched law it jumps by (mu_s - mu_d) F_n.
TEST(Friction, ASlipLatchesForTheRestOfTheStep) {
  const double fn = 2.0, kt = 100.0;  // limits: |u| = 0.01 (mu_s), 0.009 (mu_d)
  const hc::FrictionHistory begin = hc::new_contact(Vec3::Zero());
  const auto past = hc::friction_lagged(mu, lag(fn, kt), begin, Vec3(0.012, 0, 0));
  ASSERT_TRUE(past.slipping);
  const hc::FrictionHistory latched = hc::slip_latched(mu, begin, past.slipping);
  EXPECT_TRUE(latched.sliding);
  EXPECT_EQ(latched.anchor, begin.anchor);  // the step's anchor: the trial is not committed
  // Back between the limits (|u| = 0.0095): the step's history sticks, the latched one slides.
  const Vec3 between(0.0095, 0, 0);
  const auto stuck = hc::friction_lagged(mu, lag(fn, kt), begin, between);
  const auto sliding = hc::friction_lagged(mu, lag(fn, kt), latched, between);
  EXPECT_FALSE(stuck.slipping);
  EXPECT_NEAR(stuck.force.x(), -kt * 0.0095, 1e-14);
  EXPECT_TRUE(sliding.slipping);
  EXPECT_NEAR(sliding.force.x(), -mu.mu_d * fn, 1e-14);
  // The jumps across each law's limit, 1e-9 either side of it.
  auto force_at = [&](const hc::FrictionHistory& h, double u) { return hc::friction_lagged(mu, lag(fn, kt), h, Vec3(u, 0, 0)).force.x(); };
  EXPECT_NEAR(force_at(begin, 0.01 - 1e-9) - force_at(begin, 0.01 + 1e-9), -(mu.mu_s - mu.mu_d) * fn, 1e-6);
  EXPECT_NEAR(force_at(latched, 0.009 - 1e-9) - force_at(latched, 0.009 + 1e-9), 0.0, 1e-6);
  // A stuck update latches nothing; with latch_slip off nothing latches.
  EXPECT_FALSE(hc::slip_latched(mu, begin, false).sliding);
  hc::FrictionCoefficients unlatched = mu;
  unlatched.latch_slip = false;
  EXPECT_FALSE(hc::slip_latched(unlatched, begin, true).sliding);
}
