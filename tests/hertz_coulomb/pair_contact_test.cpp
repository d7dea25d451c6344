// A whole contact pair, vertices in, vertex forces out: the elastic force is minus the gradient
// of the Hertz energy, every tangent (stiffness with damping and friction, damping matrix)
// matches differences of the force, forces balance, and friction carried over between steps
// lets a capsule slide along another with the dissipation of Coulomb's law.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "finite_difference.hpp"
#include "pair_contact.hpp"

namespace hc = tendril::hertz_coulomb;
using hc::PairType;
using hc::Vec3;
using hc_test::rel_diff;

namespace {

const hc::Elastic steel{2e11, 0.3}, rubber{1e7, 0.45};

struct Sample {
  PairType type;
  std::vector<Vec3> x, v;
  double size_a, size_b;
};

// Overlapping configurations of each pair type in generic position.
std::vector<Sample> samples() {
  return {
      {PairType::capsule_capsule, {{-1, 0, 0}, {1, 0.1, 0}, {0.1, -1, 0.18}, {-0.2, 1, 0.22}},
       {{0.01, 0, 0}, {0, 0.02, 0}, {0, 0, -0.03}, {0.01, 0, -0.02}}, 0.1, 0.12},
      {PairType::capsule_sheet, {{0.5, 0.4, 0.1}, {0.9, 0.6, 1.5}, {0, 0, 0}, {2, 0.1, 0}, {0.1, 2, -0.1}},
       {{0, 0, -0.05}, {0, 0.01, 0}, {0, 0, 0.01}, {0, 0, 0}, {0.01, 0, 0}}, 0.1, 0.04},
      // Sheets lie on each other, so their samples (sheet_pair.hpp) touch; a triangle standing on
      // its vertex in another's face, the earlier sample here, has no sample near it.
      {PairType::sheet_sheet,
       {{0, 0, 0}, {2, 0.1, 0}, {0.1, 2, -0.1}, {0.3, 0.2, 0.02}, {1.5, 0.4, 0.01}, {0.4, 1.4, -0.03}},
       {{0, 0, 0}, {0, 0, 0.01}, {0, 0, 0}, {0, 0, -0.05}, {0, 0.01, 0}, {0.02, 0, 0}}, 0.04, 0.04},
  };
}

Eigen::VectorXd force_at(PairType type, const hc::PairLaw& law, const hc::PairLag& lag, const hc::FrictionHistory& h,
                         const Eigen::VectorXd& q, const std::vector<Vec3>& v) {
  const auto x = hc_test::unstack(q);
  return hc::evaluate_pair(type, law, lag, h, x.data(), v.empty() ? nullptr : v.data()).force;
}

}  // namespace

TEST(PairContact, ElasticForceIsMinusTheEnergyGradient) {
  for (const Sample& s : samples()) {
    const auto law = hc::make_pair_law(s.type, steel, rubber, s.size_a, s.size_b, hc::no_damping(), 1.0, {});
    const hc::PairLag lag = hc::begin_pair_step(s.type, law, s.x.data(), nullptr);
    const auto r = hc::evaluate_pair(s.type, law, lag, {}, s.x.data(), nullptr);
    ASSERT_TRUE(r.active) << int(s.type);
    const Eigen::VectorXd q = hc_test::stack(s.x);
    auto energy = [&](const Eigen::VectorXd& y) {
      const auto x = hc_test::unstack(y);
      return hc::evaluate_pair(s.type, law, lag, {}, x.data(), nullptr).energy;
    };
    const double scale = r.force.norm() * 1e-6 / law.k;  // step small against the overlap
    EXPECT_LT(rel_diff(r.force, -hc_test::fd_gradient(energy, q, 1e-7)), 1e-6) << int(s.type);
    auto force = [&](const Eigen::VectorXd& y) { return force_at(s.type, law, lag, {}, y, {}); };
    EXPECT_LT(rel_diff(r.stiffness, -hc_test::fd_jacobian(force, q, 1e-7)), 1e-5) << int(s.type);
    EXPECT_LT(rel_diff(r.stiffness, r.stiffness.transpose()), 1e-12);
    (void)scale;
  }
}

TEST(PairContact, DampedTangentsMatchDifferences) {
  for (const hc::Damping& damping : {hc::damping_coefficient(3e5), hc::damping_restitution(0.4)}) {
    for (const Sample& s : samples()) {
      const auto law = hc::make_pair_law(s.type, steel, rubber, s.size_a, s.size_b, damping, 2e-3, {});
      const hc::PairLag lag = hc::begin_pair_step(s.type, law, s.x.data(), s.v.data());
      const auto r = hc::evaluate_pair(s.type, law, lag, {}, s.x.data(), s.v.data());
      ASSERT_TRUE(r.active);
      ASSERT_GT(r.damping_power, 0) << "the sample closes the contact";
      const Eigen::VectorXd q = hc_test::stack(s.x), qv = hc_test::stack(s.v);
      auto by_x = [&](const Eigen::VectorXd& y) { return force_at(s.type, law, lag, {}, y, s.v); };
      auto by_v = [&](const Eigen::VectorXd& w) { return force_at(s.type, law, lag, {}, q, hc_test::unstack(w)); };
      EXPECT_LT(rel_diff(r.stiffness, -hc_test::fd_jacobian(by_x, q, 1e-7)), 1e-5) << int(s.type);
      EXPECT_LT(rel_diff(r.damping, -hc_test::fd_jacobian(by_v, qv, 1e-5)), 1e-6) << int(s.type);
    }
  }
}

TEST(PairContact, FrictionTangentMatchesDifferencesAndForcesBalance) {
  const auto mu = hc::FrictionCoefficients::from_static(0.6);
  for (const Sample& s : samples()) {
    const auto law = hc::make_pair_law(s.type, steel, rubber, s.size_a, s.size_b, hc::no_damping(), 1.0, mu);
    const hc::PairLag lag = hc::begin_pair_step(s.type, law, s.x.data(), nullptr);
    ASSERT_TRUE(lag.touching);
    const hc::FrictionHistory h = hc::new_contact(hc::relative_position(lag, s.x.data(), int(s.x.size())));
    // Move side a tangentially by a little (stick) and by a lot (slip).
    const Vec3 t = lag.friction.normal.unitOrthogonal();
    const double stick_limit = mu.mu_s * lag.friction.normal_force / lag.friction.stiffness;
    for (double shift : {0.3 * stick_limit, 5.0 * stick_limit}) {
      std::vector<Vec3> x = s.x;
      const int na = s.type == PairType::sheet_sheet ? 3 : 2;
      for (int k = 0; k < na; ++k) x[k] += shift * t;
      const auto r = hc::evaluate_pair(s.type, law, lag, h, x.data(), nullptr);
      ASSERT_TRUE(r.friction_evaluated);
      EXPECT_EQ(r.friction.slipping, shift > stick_limit);
      const Eigen::VectorXd q = hc_test::stack(x);
      auto force = [&](const Eigen::VectorXd& y) { return force_at(s.type, law, lag, h, y, {}); };
      EXPECT_LT(rel_diff(r.stiffness, -hc_test::fd_jacobian(force, q, 1e-9)), 1e-5) << int(s.type) << " " << shift;
      EXPECT_LT(rel_diff(r.stiffness, r.stiffness.transpose()), 1e-10);  // lagged: symmetric
      Vec3 sum = Vec3::Zero();
      for (int k = 0; k < int(x.size()); ++k) sum += r.force.segment<3>(3 * k);
      EXPECT_LT(sum.norm(), 1e-9 * r.force.norm());
    }
  }
}

TEST(PairContact, ExactFrictionTangentMatchesDifferences) {
  const auto mu = hc::FrictionCoefficients::from_static(0.6);
  for (const Sample& s : samples()) {
    const auto law = hc::make_pair_law(s.type, steel, rubber, s.size_a, s.size_b, hc::no_damping(), 1.0, mu);
    const hc::PairLag lag = hc::begin_pair_step(s.type, law, s.x.data(), nullptr);
    const hc::FrictionHistory h = hc::new_contact(hc::relative_position(lag, s.x.data(), int(s.x.size())));
    const Vec3 t = lag.friction.normal.unitOrthogonal();
    const double stick_limit = mu.mu_s * lag.friction.normal_force / lag.friction.stiffness;
    // (Slip just past the limit: far past it the material points would separate.)
    for (double shift : {0.3 * stick_limit, 1.5 * stick_limit}) {
      std::vector<Vec3> x = s.x;
      const int na = s.type == PairType::sheet_sheet ? 3 : 2;
      for (int k = 0; k < na; ++k) x[k] += shift * t;
      const auto exact = hc::FrictionTangent::exact;
      const auto r = hc::evaluate_pair(s.type, law, lag, h, x.data(), nullptr, exact);
      const Eigen::VectorXd q = hc_test::stack(x);
      auto force = [&](const Eigen::VectorXd& y) {
        const auto w = hc_test::unstack(y);
        return hc::evaluate_pair(s.type, law, lag, h, w.data(), nullptr, exact).force;
      };
      EXPECT_LT(rel_diff(r.stiffness, -hc_test::fd_jacobian(force, q, 1e-9)), 1e-5) << int(s.type) << " " << shift;
      EXPECT_EQ(r.friction.slipping, shift > stick_limit);
      if (r.friction.slipping) { EXPECT_GT(rel_diff(r.stiffness, r.stiffness.transpose()), 1e-6) << int(s.type); }
    }
  }
}

TEST(PairContact, FarPairsAreRejectedBeforeTheExactDistance) {
  const Vec3 x[4] = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {1, 0, 1.2}};
  EXPECT_NEAR(hc::distance_lower_bound(PairType::capsule_capsule, x), 1.0, 1e-15);
  EXPECT_FALSE(hc::may_touch(PairType::capsule_capsule, x, 0.99));
  EXPECT_TRUE(hc::may_touch(PairType::capsule_capsule, x, 1.01));
}

TEST(PairContact, CertainlyFartherOnlyWhenTheExactDistanceIsFarther) {
  // Random pairs of each type, a unit apart on average: whenever the bound says farther than
  // reach, so does the exact distance, and it does say so for some of the far pairs.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (PairType type : {PairType::capsule_capsule, PairType::capsule_sheet, PairType::sheet_sheet}) {
    const int n = hc::pair_vertices(type), na = type == PairType::sheet_sheet ? 3 : 2;
    int far = 0, caught = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      Vec3 x[hc::max_pair_vertices];
      const Vec3 shift(u(rng), u(rng), u(rng));
      for (int k = 0; k < n; ++k) x[k] = 0.5 * Vec3(u(rng), u(rng), u(rng)) + (k < na ? Vec3::Zero() : Vec3(2 * shift));
      const double reach = 0.5 * (u(rng) + 1.0);
      const double d = hc::closest(type, x).distance;
      const bool farther = hc::certainly_farther(type, x, reach);
      if (farther) { EXPECT_GT(d, reach) << int(type) << " trial " << trial; }
      far += d > reach;
      caught += farther;
    }
    EXPECT_GT(caught, far / 4) << int(type);
  }
}

TEST(PairContact, NoFrictionCodeWithoutFriction) {
  const Sample s = samples()[0];
  const auto law = hc::make_pair_law(s.type, steel, steel, s.size_a, s.size_b, hc::no_damping(), 1.0, {});
  const hc::PairLag lag = hc::begin_pair_step(s.type, law, s.x.data(), nullptr);
  EXPECT_FALSE(hc::evaluate_pair(s.type, law, lag, {}, s.x.data(), nullptr).friction_evaluated);
}

TEST(PairContact, StickSurvivesTheContactPointSlidingAlongACapsule) {
  // A short capsule b lies across a long capsule a at constant overlap and is dragged along a's
  // axis by D in N steps. Each step starts at the new closest points with the spring carried
  // over, so the contact behaves as one Coulomb contact: the dissipation is
  // mu_d F_n (D - mu_d F_n / k_t).
  const double r = 0.5, delta = 1e-3, D = 2.0;
  const int N = 400;
  const auto mu = hc::FrictionCoefficients::from_static(0.5);
  const auto law = hc::make_pair_law(PairType::capsule_capsule, steel, steel, r, r, hc::no_damping(), 1.0, mu);
  auto config = [&](double s) {
    return std::vector<Vec3>{{-5, 0, 0}, {5, 0, 0}, {s, -1, 2 * r - delta}, {s, 1, 2 * r - delta}};
  };
  hc::FrictionHistory committed;
  Vec3 x_end = Vec3::Zero();
  hc::PairLag lag;
  double dissipated = 0, fn = 0, kt = 0;
  for (int i = 0; i < N; ++i) {
    const auto x0 = config(-1 + D * i / N);
    lag = hc::begin_pair_step(PairType::capsule_capsule, law, x0.data(), nullptr);
    const Vec3 x_begin = hc::relative_position(lag, x0.data(), 4);
    committed = i == 0 ? hc::new_contact(x_begin) : hc::carry_over(committed, x_end, x_begin, lag.friction.normal);
    const auto x1 = config(-1 + D * (i + 1) / N);
    const auto res = hc::evaluate_pair(PairType::capsule_capsule, law, lag, committed, x1.data(), nullptr);
    dissipated += res.friction.dissipated;
    committed = res.friction.next;
    x_end = hc::relative_position(lag, x1.data(), 4);
    fn = lag.friction.normal_force;
    kt = lag.friction.stiffness;
  }
  // F_n = k delta^(3/2) with R* = r, k_t = 8 G* sqrt(r delta), both constant here.
  EXPECT_NEAR(fn, law.k * std::pow(delta, 1.5), 1e-9 * fn);
  EXPECT_NEAR(kt, 8 * law.shear_modulus * std::sqrt(r * delta), 1e-9 * kt);
  ASSERT_LT(mu.mu_s * fn / kt, D / N * 20);  // it does slide within the drag
  EXPECT_NEAR(dissipated, mu.mu_d * fn * (D - mu.mu_d * fn / kt), 1e-9 * dissipated);
}

TEST(PairContact, CrossedCapsulesReboundWithTheRequestedRestitution) {
  // Two free capsules of mass m (half at each vertex) cross at right angles; b hits a at speed
  // v0. Integrating the vertex forces of the pair (velocity Verlet), the relative normal speed
  // after the impact is e v0 (m* = m/2), and e = 1 without damping.
  const double r = 0.5e-3, m = 2e-6, v0 = 0.05;
  for (double e : {1.0, 0.7, 0.3}) {
    const hc::Damping damping = e < 1 ? hc::damping_restitution(e) : hc::no_damping();
    const auto law = hc::make_pair_law(PairType::capsule_capsule, {1e9, 1.0 / 3.0}, {1e9, 1.0 / 3.0}, r, r, damping,
                                       0.5 * m, {});
    std::vector<Vec3> x = {{-3 * r, 0, 0}, {3 * r, 0, 0}, {0, -3 * r, 2 * r + 1e-9}, {0, 3 * r, 2 * r + 1e-9}};
    std::vector<Vec3> v = {Vec3::Zero(), Vec3::Zero(), {0, 0, -v0}, {0, 0, -v0}};
    // Contact time scale (m*^2 / (k^2 v0))^(1/5); 4000 steps over about 3.2 of it.
    const double tau = std::pow(0.25 * m * m / (law.k * law.k * v0), 0.2), dt = 4 * tau / 4000;
    auto accel = [&](const std::vector<Vec3>& xx, const std::vector<Vec3>& vv) {
      const auto res = hc::evaluate_pair(PairType::capsule_capsule, law, {}, {}, xx.data(), vv.data());
      std::vector<Vec3> a(4);
      for (int k = 0; k < 4; ++k) a[k] = res.force.segment<3>(3 * k) / (0.5 * m);
      return a;
    };
    std::vector<Vec3> a = accel(x, v);
    for (int step = 0; step < 20000; ++step) {
      std::vector<Vec3> vh(4);
      for (int k = 0; k < 4; ++k) vh[k] = v[k] + 0.5 * dt * a[k], x[k] += dt * vh[k];
      std::vector<Vec3> an = accel(x, vh);  // velocity from the half step, then one correction
      for (int k = 0; k < 4; ++k) v[k] = vh[k] + 0.5 * dt * an[k];
      an = accel(x, v);
      for (int k = 0; k < 4; ++k) v[k] = vh[k] + 0.5 * dt * an[k];
      a = an;
      if ((x[2].z() - x[0].z()) > 2 * r + 1e-9 && v[2].z() > 0) break;  // separated again
    }
    const double rebound = (v[2].z() + v[3].z()) / 2 - (v[0].z() + v[1].z()) / 2;
    EXPECT_NEAR(rebound / v0, e, 5e-3) << e;
  }
}

TEST(PairContact, AnIdlePairIsOneEvaluatePairLeavesInactiveWithNothingToAdd) {
  // The model skips pairs that pair_idle names (no friction in the step, no sample within
  // reach): evaluate_pair must return exactly nothing for them. Each sample's second body is
  // moved off along the normal in steps through the reach; with friction from a touching lag
  // the pair is never idle (the stick spring acts until the step ends).
  const auto mu = hc::FrictionCoefficients::from_static(0.6);
  for (const Sample& s : samples()) {
    const auto law = hc::make_pair_law(s.type, steel, rubber, s.size_a, s.size_b, hc::no_damping(), 1.0, mu);
    const hc::PairLag touching = hc::begin_pair_step(s.type, law, s.x.data(), nullptr);
    ASSERT_TRUE(touching.touching) << int(s.type);
    const int na = s.type == PairType::sheet_sheet ? 3 : 2;
    const double away = s.type == PairType::capsule_sheet ? -1.0 : 1.0;  // the capsule rises from its sheet
    int idle = 0, active = 0;
    for (int step = 0; step <= 40; ++step) {
      std::vector<Vec3> x = s.x;
      for (std::size_t k = na; k < x.size(); ++k) x[k].z() += away * 0.01 * step;  // body b off, then clear
      const hc::PairLag lag = hc::begin_pair_step(s.type, law, x.data(), nullptr);
      EXPECT_FALSE(hc::pair_idle(s.type, law, touching, x.data())) << "friction from a touching start";
      const auto r = hc::evaluate_pair(s.type, law, lag, {}, x.data(), s.v.data());
      if (!hc::pair_idle(s.type, law, lag, x.data())) {
        active += r.active;
        continue;
      }
      ++idle;
      EXPECT_FALSE(r.active) << int(s.type) << " step " << step;
      EXPECT_FALSE(r.friction_evaluated) << int(s.type) << " step " << step;
      EXPECT_EQ(r.force.norm(), 0.0) << int(s.type) << " step " << step;
      EXPECT_EQ(r.stiffness.norm(), 0.0) << int(s.type) << " step " << step;
      EXPECT_EQ(r.energy, 0.0) << int(s.type) << " step " << step;
    }
    EXPECT_GT(active, 0) << int(s.type) << ": the sweep starts in contact";
    EXPECT_GT(idle, 0) << int(s.type) << ": and ends clear of it";
  }
}
