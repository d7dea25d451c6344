// The sheet–sheet crossing guard (crossing_guard.hpp): a sum of barriers over the triangles'
// vertex–face and edge–edge distances, the edge–edge terms faded out as the edges become
// parallel. Checked: the parallel measure's derivatives by finite differences; a single acting
// term equals the barrier of deep_barrier.hpp (strength times Hertz half way in); force and
// tangent are the energy's derivatives with vertex–face, edge–edge and faded terms acting; the
// force is continuous where the nearest feature pair switches, where the guard on the
// triangle–triangle distance (their minimum) jumped; and the energy grows without bound as an
// edge comes to another.
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "crossing_guard.hpp"
#include "distance_derivatives.hpp"
#include "finite_difference.hpp"
#include "pair_contact.hpp"
#include "primitive_distance.hpp"
#include "sheet_pair.hpp"

namespace hc = tendril::hertz_coulomb;
using hc::Vec3;
using hc_test::fd_gradient;
using hc_test::fd_jacobian;
using hc_test::rel_diff;
using hc_test::stack;
using hc_test::unstack;

namespace {

constexpr double h = 0.5e-3;  // the paper's sheet
const hc::Elastic sheet{1e5, 0.3};
const hc::PairLaw law = hc::make_pair_law(hc::PairType::sheet_sheet, sheet, sheet, h, h, hc::no_damping(), 1e-6, {});
const hc::DeepBarrier guard = hc::sheet_crossing_guard(law.offset, h);

hc::GuardResult evaluate(const std::vector<Vec3>& x) { return hc::crossing_guard(guard, law.k, law.offset, x.data()); }

void expect_derivatives(const std::vector<Vec3>& x, double step) {
  auto energy = [](const Eigen::VectorXd& q) { return evaluate(unstack(q)).energy; };
  auto force = [](const Eigen::VectorXd& q) -> Eigen::VectorXd { return evaluate(unstack(q)).force; };
  const hc::GuardResult g = evaluate(x);
  ASSERT_TRUE(g.active);
  const Eigen::VectorXd q = stack(x);
  EXPECT_LT(rel_diff(g.force, -fd_gradient(energy, q, step)), 1e-6);
  EXPECT_LT(rel_diff(g.stiffness, -fd_jacobian(force, q, step)), 1e-5);
  EXPECT_LT((g.stiffness - g.stiffness.transpose()).norm(), 1e-10 * g.stiffness.norm());
}

// Triangle a above b (in z = 0): a's edge a0-a1 passes at height z over b's edge b0-b1 (along x)
// at (e/2, 0), turned from it by angle phi about z and rising by angle alpha towards a1; a2 is
// lifted well clear. With alpha = 0.2 only the two edges are within the guard's reach (a0 lies
// beside b, a1 0.4 h above its face); with alpha = 0 a1 is over the face at height z too.
std::vector<Vec3> edge_over_edge(double z, double phi, double alpha = 0.2) {
  const double e = 4 * h;
  const Vec3 mid(0.5 * e, 0, z), dir(std::cos(phi) * std::cos(alpha), std::sin(phi) * std::cos(alpha), std::sin(alpha));
  return {mid - 0.5 * e * dir, mid + 0.5 * e * dir, Vec3(0.5 * e, -0.6 * e, z + 0.8 * e),
          {0, 0, 0},           {e, 0, 0},           {0.4 * e, 0.9 * e, 0}};
}

}  // namespace

TEST(ParallelMeasure, IsTheSquaredSineWithItsDerivatives) {
  const Vec3 x0(0.1, 0.2, -0.3), x1(1.2, 0.1, 0.4), x2(-0.5, 0.3, 0.2), x3(0.4, 1.1, 0.9);
  for (double tilt : {1.0, 0.03}) {  // generic, and nearly parallel (inside the fade band)
    const Vec3 y3 = x2 + (x1 - x0) + tilt * (x3 - x2);
    const hc::ParallelMeasure m = hc::parallel_measure(x0, x1, x2, y3);
    const Vec3 ea = x1 - x0, eb = y3 - x2;
    EXPECT_NEAR(m.s, ea.cross(eb).squaredNorm() / (ea.squaredNorm() * eb.squaredNorm()), 1e-14);
    auto s_of = [](const Eigen::VectorXd& q) {
      return hc::parallel_measure(q.segment<3>(0), q.segment<3>(3), q.segment<3>(6), q.segment<3>(9)).s;
    };
    auto grad_of = [](const Eigen::VectorXd& q) -> Eigen::VectorXd {
      return hc::parallel_measure(q.segment<3>(0), q.segment<3>(3), q.segment<3>(6), q.segment<3>(9)).gradient;
    };
    Eigen::VectorXd q(12);
    q << x0, x1, x2, y3;
    EXPECT_LT(rel_diff(m.gradient, fd_gradient(s_of, q, 1e-6)), 1e-7) << tilt;
    EXPECT_LT(rel_diff(m.hessian, fd_jacobian(grad_of, q, 1e-6)), 1e-6) << tilt;
  }
  EXPECT_LT(hc::parallel_measure({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 1, 0}).s, 1e-30);
}

TEST(CrossingGuard, ASingleActingTermIsTheDeepBarrier) {
  // Crossed edges 0.05 h cos(0.2) apart: only their edge–edge term is within reach (0.1 h).
  const double alpha = 0.2, d = 0.05 * h * std::cos(alpha);
  const std::vector<Vec3> x = edge_over_edge(0.05 * h, M_PI / 2, alpha);
  EXPECT_NEAR(hc::triangle_triangle(x.data(), x.data() + 3).distance, d, 1e-12 * h);
  const hc::GuardResult g = evaluate(x);
  ASSERT_TRUE(g.active);
  const hc::HertzResponse b = hc::deep_barrier(guard, law.k, law.offset, law.offset - d);
  EXPECT_NEAR(g.energy, b.energy, 1e-12 * b.energy);
  EXPECT_NEAR(g.normal_force, b.force, 1e-12 * b.force);
  EXPECT_NEAR(g.deepest, law.offset - d, 1e-12 * h);
  // Half way in, strength times Hertz's force there (deep_barrier.hpp).
  const double delta_half = law.offset - 0.5 * guard.reach;
  EXPECT_NEAR(hc::deep_barrier(guard, law.k, law.offset, delta_half).force,
              hc::guard_strength * law.k * std::pow(delta_half, 1.5), 1e-9 * law.k * std::pow(delta_half, 1.5));
  // Pressed to a tenth of its reach (middle surfaces h/100 apart) a term holds 9.50 times the
  // strength times k h^(3/2), at a hundredth 83.1 times (from E_b's closed form; README, the
  // guard's strength).
  const double F_H = law.k * std::pow(h, 1.5);
  EXPECT_NEAR(hc::deep_barrier(guard, law.k, law.offset, law.offset - 0.1 * guard.reach).force / (hc::guard_strength * F_H),
              9.50, 0.005);
  EXPECT_NEAR(hc::deep_barrier(guard, law.k, law.offset, law.offset - 0.01 * guard.reach).force / (hc::guard_strength * F_H),
              83.14, 0.05);
  // It pushes a's edge away from b's along their common normal (0, -sin, cos), a balanced pair.
  EXPECT_NEAR(g.force(2) + g.force(5), b.force * std::cos(alpha), 1e-9 * b.force);
  EXPECT_NEAR(g.force(1) + g.force(4), -b.force * std::sin(alpha), 1e-9 * b.force);
  EXPECT_NEAR(g.force(11) + g.force(14), -b.force * std::cos(alpha), 1e-9 * b.force);
  EXPECT_EQ(g.force.segment<3>(6).norm(), 0.0);  // a2 is out of reach
}

TEST(CrossingGuard, ForceAndTangentAreTheEnergysDerivatives) {
  // Crossed edges; edges 0.3 rad apart; edges 0.02 rad apart, inside the fade band (sin^2 =
  // 4e-4 < 1e-3), where the mollifier's own terms act.
  for (double phi : {M_PI / 2, 0.3, 0.02}) {
    SCOPED_TRACE(phi);
    expect_derivatives(edge_over_edge(0.05 * h, phi, phi == 0.02 ? 0.0 : 0.2), 1e-7 * h);
  }
  // A vertex over the face: a tilted triangle whose vertex a2 is 0.04 h above b's face.
  const double e = 4 * h;
  const std::vector<Vec3> x = {{0.2 * e, 0.2 * e, 0.6 * e}, {0.6 * e, 0.1 * e, 0.7 * e}, {0.4 * e, 0.3 * e, 0.04 * h},
                               {0, 0, 0},                   {e, 0, 0},                   {0.2 * e, e, 0}};
  const hc::GuardResult g = evaluate(x);
  const hc::HertzResponse b = hc::deep_barrier(guard, law.k, law.offset, law.offset - 0.04 * h);
  EXPECT_NEAR(g.energy, b.energy, 1e-12 * b.energy);
  expect_derivatives(x, 1e-7 * h);
}

TEST(CrossingGuard, TheForceIsContinuousWhereTheNearestFeatureSwitches) {
  // a's vertex a2, 0.05 h above b's plane, slides across b's edge b0-b1 (along x, at y = 0);
  // a's edges at a2 rise towards +y with slope 1/3. Over the face (y > 0) the nearest pair is
  // a2 over b's face; past the edge (y < -0.033 h) it is a's edges across b's edge. There the
  // triangle–triangle distance's gradient turns by a finite angle.
  const double e = 4 * h, z = 0.05 * h;
  auto pair = [&](double y) {
    return std::vector<Vec3>{{-0.5 * e, y + 0.3 * e, z + 0.1 * e}, {1.5 * e, y + 0.3 * e, z + 0.1 * e}, {0.5 * e, y, z},
                             {0, 0, 0},
                             {e, 0, 0},
                             {0.3 * e, e, 0}};
  };
  // The guard before: the barrier on the triangle–triangle distance (the minimum of the terms).
  auto minimum_guard_force = [&](double y) -> Eigen::VectorXd {
    const std::vector<Vec3> x = pair(y);
    const hc::ClosestPair c = hc::triangle_triangle(x.data(), x.data() + 3);
    return hc::deep_barrier(guard, law.k, law.offset, law.offset - c.distance).force * hc::distance_gradient(c);
  };
  // The largest change of a force over one step of a scan across the switch: a continuous force
  // changes ten times less over a ten times smaller step, a jump does not.
  auto largest_change = [](const std::function<Eigen::VectorXd(double)>& f, double step) {
    double change = 0;
    for (double y = -0.06 * h; y <= 0.02 * h; y += step) change = std::max(change, (f(y + step) - f(y)).norm());
    return change;
  };
  auto sum_guard_force = [&](double y) -> Eigen::VectorXd { return evaluate(pair(y)).force; };
  const double coarse = 1e-4 * h, fine = 1e-5 * h;
  const double sum_coarse = largest_change(sum_guard_force, coarse), sum_fine = largest_change(sum_guard_force, fine);
  const double min_coarse = largest_change(minimum_guard_force, coarse),
               min_fine = largest_change(minimum_guard_force, fine);
  const std::vector<Vec3> over = pair(0.02 * h), past = pair(-0.06 * h);
  const hc::ClosestPair c_over = hc::triangle_triangle(over.data(), over.data() + 3),
                        c_past = hc::triangle_triangle(past.data(), past.data() + 3);
  EXPECT_EQ(c_over.feature_b, hc::Feature::face);
  EXPECT_EQ(c_past.feature_b, hc::Feature::edge01);
  ASSERT_TRUE(evaluate(past).active && evaluate(over).active);
  EXPECT_GT(min_fine, 0.5 * min_coarse);  // the minimum's barrier jumps ...
  EXPECT_GT(min_fine, 0.05 * minimum_guard_force(-0.06 * h).norm());  // by 9 % of itself
  EXPECT_LT(sum_fine, 0.2 * sum_coarse);  // ... the sum's changes with the step
}

TEST(CrossingGuard, TheEnergyGrowsWithoutBoundAsAnEdgeComesToAnother) {
  double last = 0;
  for (double z : {0.05 * h, 5e-3 * h, 5e-5 * h, 5e-7 * h}) {
    const double E = evaluate(edge_over_edge(z, M_PI / 2)).energy;
    EXPECT_GT(E, 1.5 * last) << z;
    last = E;
  }
  // Beyond the reach nothing acts.
  EXPECT_FALSE(evaluate(edge_over_edge(0.11 * h, M_PI / 2)).active);
}
