// The capsule–capsule law (capsule_pair.hpp): Hertz's crossed cylinders where two capsules
// cross, a chain of Hertz spheres where they lie side by side, blended in the angle. Checked
// against the closed forms at both ends, by finite differences inside the blending band (the
// blend's torque is part of the force and the tangent), and by continuity through parallel,
// where the single-point law moved the whole load from one end node to the other.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "capsule_pair.hpp"
#include "finite_difference.hpp"
#include "load_continuity.hpp"
#include "pair_contact.hpp"

namespace hc = tendril::hertz_coulomb;
using hc::PairType;
using hc::Vec3;
using hc_test::fd_gradient;
using hc_test::fd_jacobian;
using hc_test::rel_diff;
using hc_test::stack;
using hc_test::unstack;

namespace {

constexpr double r = 0.5e-3;
const hc::Elastic filament{1e9, 1.0 / 3.0};
// k = 4/3 E* sqrt(R*), 1/E* = 2 (1 - nu^2) / E, R* = r (equal crossed cylinders).
const double E_star = 1e9 / (2 * (1 - 1.0 / 9.0));
const double k_point = 4.0 / 3.0 * E_star * std::sqrt(r);
// A sample sphere of radius r on a cylinder of radius r: R* = sqrt(r/2 * r) = r / sqrt(2).
const double k_sample = 4.0 / 3.0 * E_star * std::sqrt(r / std::sqrt(2.0));

hc::PairLaw law(const hc::Damping& damping = hc::no_damping()) {
  return hc::make_pair_law(PairType::capsule_capsule, filament, filament, r, r, damping, 1e-6, {});
}

double deg(double d) { return d * M_PI / 180; }

// Capsule b along x at the origin, capsule a of the same length centred above it at height z,
// turned by angle (rad) about z and tilted by tilt (rad) in the xz plane.
std::vector<Vec3> pair_at(double L, double z, double angle, double tilt = 0) {
  const Vec3 d(std::cos(angle) * std::cos(tilt), std::sin(angle) * std::cos(tilt), std::sin(tilt));
  const Vec3 c(0.1 * r, 0.05 * r, z);
  return {c - 0.5 * L * d, c + 0.5 * L * d, {-0.5 * L, 0, 0}, {0.5 * L, 0, 0}};
}

hc::PairResult evaluate(const hc::PairLaw& pl, const hc::PairLag& lag, const std::vector<Vec3>& x,
                        const std::vector<Vec3>* v = nullptr) {
  return hc::evaluate_pair(PairType::capsule_capsule, pl, lag, {}, x.data(), v ? v->data() : nullptr);
}
hc::PairResult evaluate(const std::vector<Vec3>& x) {
  const hc::PairLaw pl = law();
  return evaluate(pl, hc::begin_pair_step(PairType::capsule_capsule, pl, x.data(), nullptr), x);
}

}  // namespace

TEST(CapsulePair, TheBlendIsOneBelowThreeDegreesAndZeroAboveTen) {
  for (double a : {0.0, 1.0, 2.9}) EXPECT_EQ(hc::capsule_blend_value(pair_at(4 * r, r, deg(a)).data()), 1.0) << a;
  for (double a : {10.1, 30.0, 90.0, 170.0}) EXPECT_EQ(hc::capsule_blend_value(pair_at(4 * r, r, deg(a)).data()), 0.0) << a;
  const double mid = hc::capsule_blend_value(pair_at(4 * r, r, deg(6.5)).data());
  EXPECT_GT(mid, 0.05);
  EXPECT_LT(mid, 0.95);
  // Antiparallel is parallel.
  EXPECT_EQ(hc::capsule_blend_value(pair_at(4 * r, r, deg(178.0)).data()), 1.0);
}

TEST(CapsulePair, TheBlendsDerivativesMatchFiniteDifferences) {
  for (double a : {4.0, 6.5, 9.0}) {
    const std::vector<Vec3> x = pair_at(3 * r, 1.9 * r, deg(a), deg(1.5));
    const hc::CapsuleBlend b = hc::capsule_blend(x.data());
    auto value = [](const Eigen::VectorXd& q) { return hc::capsule_blend_value(unstack(q).data()); };
    auto gradient = [](const Eigen::VectorXd& q) -> Eigen::VectorXd { return hc::capsule_blend(unstack(q).data()).gradient; };
    const Eigen::VectorXd q = stack(x);
    ASSERT_GT(b.gradient.norm(), 0) << a;
    EXPECT_LT(rel_diff(b.gradient, fd_gradient(value, q, 1e-6 * r)), 1e-6) << a;
    EXPECT_LT(rel_diff(b.hessian, fd_jacobian(gradient, q, 1e-6 * r)), 1e-5) << a;
    EXPECT_LT(rel_diff(b.hessian, b.hessian.transpose()), 1e-12) << a;
  }
}

TEST(CapsulePair, CrossingCapsulesAreHertzsCrossedCylinders) {
  for (double delta : {1e-3 * r, 3e-2 * r}) {
    const hc::PairResult res = evaluate(pair_at(4 * r, 2 * r - delta, deg(90)));
    ASSERT_TRUE(res.active);
    EXPECT_NEAR(res.normal_force, k_point * std::pow(delta, 1.5), 1e-10 * res.normal_force);
    EXPECT_NEAR(res.energy, 0.4 * k_point * std::pow(delta, 2.5), 1e-10 * res.energy);
  }
}

TEST(CapsulePair, ParallelCapsulesSideBySideCarryOneHertzSpherePerRadiusOfLength) {
  for (double L : {0.5 * r, 3 * r, 20 * r})
    for (double delta : {1e-3 * r, 3e-2 * r}) {
      const std::vector<Vec3> x = {{-0.5 * L, 0, 2 * r - delta}, {0.5 * L, 0, 2 * r - delta}, {-0.5 * L, 0, 0}, {0.5 * L, 0, 0}};
      const hc::PairResult res = evaluate(x);
      ASSERT_TRUE(res.active);
      const double F = (L / r) * k_sample * std::pow(delta, 1.5);
      EXPECT_NEAR(res.normal_force, F, 1e-10 * F) << L / r;
      EXPECT_NEAR(res.energy, (L / r) * 0.4 * k_sample * std::pow(delta, 2.5), 1e-10 * res.energy);
      EXPECT_NEAR(res.force(2), res.force(5), 1e-10 * F);  // a's two end nodes share it equally
      EXPECT_NEAR(res.force(2) + res.force(5), F, 1e-10 * F);
      EXPECT_NEAR(res.force(8) + res.force(11), -F, 1e-10 * F);
    }
}

TEST(CapsulePair, InsideTheBandForceAndTangentAreTheEnergysDerivatives) {
  const hc::PairLaw pl = law();
  for (double a : {4.0, 6.5, 9.0}) {
    const std::vector<Vec3> x = pair_at(3 * r, 1.96 * r, deg(a), deg(0.7));
    const hc::PairLag lag = hc::begin_pair_step(PairType::capsule_capsule, pl, x.data(), nullptr);
    const hc::PairResult res = evaluate(pl, lag, x);
    ASSERT_TRUE(res.active) << a;
    auto energy = [&](const Eigen::VectorXd& q) { return evaluate(pl, lag, unstack(q)).energy; };
    auto force = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd { return evaluate(pl, lag, unstack(q)).force; };
    const Eigen::VectorXd q = stack(x);
    EXPECT_LT(rel_diff(res.force, -fd_gradient(energy, q, 1e-8 * r)), 1e-6) << a;
    EXPECT_LT(rel_diff(res.stiffness, -fd_jacobian(force, q, 1e-8 * r)), 1e-5) << a;
    // The blend's torque: the force is not the weighted sum of the two laws' forces alone.
    const hc::CapsuleBlend b = hc::capsule_blend(x.data());
    EXPECT_GT(b.gradient.norm(), 0);
  }
}

TEST(CapsulePair, WithDampingTheTangentsAreTheForcesDerivatives) {
  const hc::PairLaw pl = law(hc::damping_coefficient(0.3));
  const std::vector<Vec3> x = pair_at(3 * r, 1.96 * r, deg(6.0), deg(0.7));
  const std::vector<Vec3> v = {{0.01, 0.0, -0.02}, {0.0, 0.01, -0.01}, {0.0, 0.0, 0.01}, {-0.01, 0.0, 0.0}};
  const hc::PairLag lag = hc::begin_pair_step(PairType::capsule_capsule, pl, x.data(), v.data());
  const hc::PairResult res = evaluate(pl, lag, x, &v);
  ASSERT_TRUE(res.active);
  auto force_x = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd { return evaluate(pl, lag, unstack(q), &v).force; };
  auto force_v = [&](const Eigen::VectorXd& w) -> Eigen::VectorXd {
    const std::vector<Vec3> vw = unstack(w);
    return evaluate(pl, lag, x, &vw).force;
  };
  EXPECT_LT(rel_diff(res.stiffness, -fd_jacobian(force_x, stack(x), 1e-8 * r)), 1e-5);
  EXPECT_LT(rel_diff(res.damping, -fd_jacobian(force_v, stack(v), 1e-6)), 1e-6);
  EXPECT_GT(res.damping.norm(), 0);
}

TEST(CapsulePair, TheLoadMovesContinuouslyBetweenTheEndsThroughParallel) {
  // Capsule a tilted by +t and -t about parallel: its end node's force differs by O(t), the
  // difference halving with t. (The point law put the whole load on the lower end.)
  const double L = 3 * r, z = 2 * r - 0.02 * r;
  auto end_force = [&](double t) { return evaluate(pair_at(L, z, 0.0, t)).force(2); };
  const double F = end_force(0);
  ASSERT_GT(F, 0);
  hc_test::expect_end_force_continuous_through_parallel(end_force, F);
}
