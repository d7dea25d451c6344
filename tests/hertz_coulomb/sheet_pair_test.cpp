// The sheet–sheet law (sheet_pair.hpp): fixed quadrature points of each triangle against the
// other, half of each side's sum. Checked against the single point law it replaces at uniform
// overlap (equal in the elastic force, the energy and the dashpot), by finite differences where
// the samples lie in different regions of the other triangle, by symmetry in the two triangles,
// and by continuity where the old law's closest features switch between a vertex over the face
// and an edge across an edge, where the old law moved its whole load to another vertex.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "contact_energy.hpp"
#include "finite_difference.hpp"
#include "load_continuity.hpp"
#include "pair_contact.hpp"
#include "primitive_distance.hpp"
#include "sheet_pair.hpp"

namespace hc = tendril::hertz_coulomb;
using hc::PairType;
using hc::Vec3;
using hc_test::fd_gradient;
using hc_test::fd_jacobian;
using hc_test::rel_diff;
using hc_test::stack;
using hc_test::unstack;

namespace {

constexpr double h = 0.5e-3;  // the paper's sheet
const hc::Elastic sheet{1e5, 0.3};

hc::PairLaw law(double ha = h, double hb = h, const hc::Damping& damping = hc::no_damping(), double mass = 1e-6,
                const hc::FrictionCoefficients& mu = {}) {
  return hc::make_pair_law(PairType::sheet_sheet, sheet, sheet, ha, hb, damping, mass, mu);
}

hc::PairResult evaluate(const hc::PairLaw& pl, const std::vector<Vec3>& x, const std::vector<Vec3>* v = nullptr) {
  const hc::PairLag lag = hc::begin_pair_step(PairType::sheet_sheet, pl, x.data(), v ? v->data() : nullptr);
  return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, x.data(), v ? v->data() : nullptr);
}

// Triangle a = triangle b (in z = 0) raised to height z.
std::vector<Vec3> stacked_pair(double z) {
  const double e = 4 * h;
  const std::vector<Vec3> b = {{0, 0, 0}, {e, 0.1 * e, 0}, {0.3 * e, 0.9 * e, 0}};
  std::vector<Vec3> x;
  for (const Vec3& p : b) x.push_back(p + Vec3(0, 0, z));
  for (const Vec3& p : b) x.push_back(p);
  return x;
}

}  // namespace

TEST(SheetPair, TheRulesWeightsSumToOneWithItsPointsOnTheTriangle) {
  double sum = 0;
  for (const hc::SheetSample& s : hc::sheet_rule()) {
    sum += s.weight;
    EXPECT_NEAR(s.b[0] + s.b[1] + s.b[2], 1.0, 1e-15);
    for (double b : s.b) EXPECT_GE(b, 0.0);
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

TEST(SheetPair, ParallelTrianglesAtUniformOverlapCarryTheSinglePointsLaw) {
  for (auto [ha, hb] : {std::pair{h, h}, std::pair{h, 0.6 * h}}) {
    const hc::PairLaw pl = law(ha, hb);
    for (double delta : {1e-3 * h, 3e-2 * h}) {
      // Aligned (every sample of either triangle over the other, the vertices and edges' midpoints
      // on its boundary), with a's vertices in b's order and turned by one.
      for (bool turned : {false, true}) {
        std::vector<Vec3> x = stacked_pair(pl.offset - delta);
        if (turned) x = {x[1], x[2], x[0], x[3], x[4], x[5]};
        const hc::PairResult res = evaluate(pl, x);
        ASSERT_TRUE(res.active);
        const double F = pl.k * std::pow(delta, 1.5);
        EXPECT_NEAR(res.normal_force, F, 1e-10 * F);
        EXPECT_NEAR(res.energy, 0.4 * pl.k * std::pow(delta, 2.5), 1e-10 * res.energy);
        EXPECT_NEAR(res.delta, delta, 1e-12 * h);
        // The old point law on the triangle–triangle closest pair, in the vertex positions.
        const hc::PairEnergy old = hc::hertz_pair_energy(hc::triangle_triangle(x.data(), x.data() + 3), x.data(), pl.offset, pl.k);
        EXPECT_NEAR(res.energy, old.energy, 1e-10 * old.energy);
        double fa = 0, fb = 0;
        for (int k = 0; k < 3; ++k) fa += res.force(3 * k + 2), fb += res.force(3 * k + 11);
        EXPECT_NEAR(fa, F, 1e-10 * F);
        EXPECT_NEAR(fb, -F, 1e-10 * F);
        // The symmetric rule puts a third on every vertex.
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(res.force(3 * k + 2), F / 3, 1e-10 * F);
      }
    }
  }
}

TEST(SheetPair, AtUniformOverlapTheDashpotIsTheSinglePointsToo) {
  const double delta = 2e-2 * h, rate = 1e-3;  // a approaching b at 1 mm/s
  for (const hc::Damping& d : {hc::damping_coefficient(0.05), hc::damping_restitution(0.5)}) {
    const hc::PairLaw pl = law(h, h, d, 2e-6);
    const std::vector<Vec3> x = stacked_pair(pl.offset - delta);
    const std::vector<Vec3> v = {{0, 0, -rate}, {0, 0, -rate}, {0, 0, -rate}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const hc::PairResult res = evaluate(pl, x, &v);
    const hc::NormalForce point = hc::normal_force(pl, pl.k, delta, rate);
    ASSERT_GT(point.force, point.elastic);
    EXPECT_NEAR(res.normal_force, point.force, 1e-10 * point.force);
    EXPECT_NEAR(res.damping_power, point.dissipation, 1e-10 * point.dissipation);
  }
}

namespace {

// Triangle b flat in z = 0, its edge b0-b1 along y = 0 and its face at y > 0; triangle a small,
// at height z, straddling that edge (a0 over the face, a1 beyond the edge, a2 over the face),
// tilted by t about the x axis through its centroid. At t > 0 a1 is lowest and the old law's
// closest pair is a's edge a0-a1 across b's edge (edge–edge); at t < 0 a2 is lowest, over the
// face (vertex–face); at t = 0 both are equally near.
std::vector<Vec3> straddling_pair(double z, double t) {
  const double e = 4 * h;
  std::vector<Vec3> a = {{0, 0.3 * e, 0}, {0.1 * e, -0.3 * e, 0}, {0.8 * e, 0.4 * e, 0}};
  const Vec3 c = (a[0] + a[1] + a[2]) / 3;
  for (Vec3& p : a) {
    const Vec3 d = p - c;
    p = c + Vec3(d.x(), std::cos(t) * d.y() - std::sin(t) * d.z(), std::sin(t) * d.y() + std::cos(t) * d.z()) + Vec3(0, 0, z);
  }
  return {a[0], a[1], a[2], {-2 * e, 0, 0}, {2 * e, 0, 0}, {0.2 * e, 2 * e, 0}};
}

}  // namespace

TEST(SheetPair, ForceAndTangentAreTheEnergysDerivatives) {
  const hc::PairLaw pl = law();
  // Tilted across b's edge: samples over the face, beyond the edge, and not touching.
  for (double t : {0.02, -0.03, 0.1}) {
    const std::vector<Vec3> x = straddling_pair(pl.offset - 0.03 * h, t);
    const hc::PairLag lag = hc::begin_pair_step(PairType::sheet_sheet, pl, x.data(), nullptr);
    const hc::PairResult res = hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, x.data(), nullptr);
    ASSERT_TRUE(res.active) << t;
    auto energy = [&](const Eigen::VectorXd& q) {
      const auto y = unstack(q);
      return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, y.data(), nullptr).energy;
    };
    auto force = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
      const auto y = unstack(q);
      return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, y.data(), nullptr).force;
    };
    const Eigen::VectorXd q = stack(x);
    EXPECT_LT(rel_diff(res.force, -fd_gradient(energy, q, 1e-6 * h)), 1e-6) << t;
    EXPECT_LT(rel_diff(res.stiffness, -fd_jacobian(force, q, 1e-6 * h)), 1e-5) << t;
    EXPECT_LT(rel_diff(res.stiffness, res.stiffness.transpose()), 1e-12) << t;
  }
}

TEST(SheetPair, WithDampingTheTangentsAreTheForcesDerivatives) {
  for (const hc::Damping& d : {hc::damping_coefficient(0.05), hc::damping_restitution(0.5)}) {
    const hc::PairLaw pl = law(h, h, d, 2e-6);
    const std::vector<Vec3> x = straddling_pair(pl.offset - 0.03 * h, 0.02);
    const std::vector<Vec3> v = {{0.001, 0, -0.002}, {0, 0.001, -0.001}, {0, 0, -0.003}, {0, 0, 0.001}, {-0.001, 0, 0}, {0, 0, 0}};
    const hc::PairLag lag = hc::begin_pair_step(PairType::sheet_sheet, pl, x.data(), v.data());
    const hc::PairResult res = hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, x.data(), v.data());
    ASSERT_TRUE(res.active);
    ASSERT_GT(res.damping_power, 0);
    auto by_x = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
      const auto y = unstack(q);
      return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, y.data(), v.data()).force;
    };
    auto by_v = [&](const Eigen::VectorXd& w) -> Eigen::VectorXd {
      const auto vw = unstack(w);
      return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, x.data(), vw.data()).force;
    };
    EXPECT_LT(rel_diff(res.stiffness, -fd_jacobian(by_x, stack(x), 1e-6 * h)), 1e-5);
    EXPECT_LT(rel_diff(res.damping, -fd_jacobian(by_v, stack(v), 1e-6)), 1e-6);
  }
}

TEST(SheetPair, TheLawIsSymmetricInTheTwoTriangles) {
  const hc::PairLaw pl = law(h, 0.6 * h);
  const hc::PairLaw swapped = law(0.6 * h, h);
  const std::vector<Vec3> x = straddling_pair(pl.offset - 0.03 * h, 0.02);
  const std::vector<Vec3> y = {x[3], x[4], x[5], x[0], x[1], x[2]};
  const hc::PairResult r = evaluate(pl, x), s = evaluate(swapped, y);
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.energy, s.energy, 1e-12 * r.energy);  // rounding: the sums run in another order
  for (int k = 0; k < 6; ++k)
    EXPECT_LT((r.force.segment<3>(3 * k) - s.force.segment<3>(3 * ((k + 3) % 6))).norm(), 1e-12 * r.force.norm()) << k;
}

TEST(SheetPair, TheLoadMovesContinuouslyWhereTheOldLawsClosestFeaturesSwitch) {
  const hc::PairLaw pl = law();
  const double z = pl.offset - 0.02 * h;
  // The old law's closest features on either side of parallel: a1 lowest (edge across edge),
  // a2 lowest (a vertex over the face).
  const auto above = straddling_pair(z, 1e-4), below = straddling_pair(z, -1e-4);
  const hc::ClosestPair old_above = hc::triangle_triangle(above.data(), above.data() + 3);
  const hc::ClosestPair old_below = hc::triangle_triangle(below.data(), below.data() + 3);
  EXPECT_NE(old_above.feature_a, hc::Feature::vertex2);
  EXPECT_EQ(old_below.feature_a, hc::Feature::vertex2);
  EXPECT_EQ(old_below.feature_b, hc::Feature::face);
  // The old law moves its whole load onto a2 (a jump that does not shrink with the tilt) ...
  auto old_a2 = [&](double t) {
    const auto x = straddling_pair(z, t);
    return -hc::hertz_pair_energy(hc::triangle_triangle(x.data(), x.data() + 3), x.data(), pl.offset, pl.k).gradient(8);
  };
  const double F_old = pl.k * std::pow(0.02 * h, 1.5);
  EXPECT_GT(std::abs(old_a2(1e-4) - old_a2(-1e-4)), 0.5 * F_old);
  // ... the samples' force on every vertex of a changes by O(t), halving with it.
  for (int k = 0; k < 3; ++k) {
    auto vertex_force = [&](double t) { return evaluate(pl, straddling_pair(z, t)).force(3 * k + 2); };
    const double F = evaluate(pl, straddling_pair(z, 0)).normal_force;
    ASSERT_GT(F, 0);
    hc_test::expect_end_force_continuous_through_parallel(vertex_force, F);
  }
}

TEST(SheetPair, TheDeepBarrierActsThroughTheSamples) {
  hc::PairLaw pl = law();
  pl.barrier = hc::make_deep_barrier(pl.offset, h, 0.5, 1.0);  // the plugin's defaults: from h/2
  // Uniform deep overlap: the samples' Hertz and barriers add up to the old point law's.
  for (double delta : {0.6 * h, 0.8 * h}) {
    const hc::PairResult res = evaluate(pl, stacked_pair(pl.offset - delta));
    const hc::HertzResponse old = hc::elastic_normal(pl, pl.k, delta);
    ASSERT_GT(old.force, pl.k * std::pow(delta, 1.5));
    EXPECT_NEAR(res.normal_force, old.force, 1e-10 * old.force);
    EXPECT_NEAR(res.energy, old.energy, 1e-10 * old.energy);
  }
  // Tilted by 0.2 rad, its vertex a2 0.2 h above b's face: the vertex sample's barrier acts.
  // Force and tangent are the energy's derivatives there.
  const std::vector<Vec3> x = straddling_pair(0.2 * h + std::sin(0.2) * (0.4 - 0.4 / 3) * 4 * h, -0.2);
  const hc::PairLag lag = hc::begin_pair_step(PairType::sheet_sheet, pl, x.data(), nullptr);
  const hc::PairResult res = hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, x.data(), nullptr);
  EXPECT_NEAR(hc::triangle_triangle(x.data(), x.data() + 3).distance, 0.2 * h, 1e-9 * h);
  EXPECT_NEAR(res.delta, 0.8 * h, 1e-9 * h);  // the deepest sample is the vertex
  hc::PairLaw hertz_only = pl;
  hertz_only.barrier = {};
  EXPECT_GT(res.normal_force, 1.2 * evaluate(hertz_only, x).normal_force);  // 1.4 times
  auto energy = [&](const Eigen::VectorXd& q) {
    const auto y = unstack(q);
    return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, y.data(), nullptr).energy;
  };
  auto force = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
    const auto y = unstack(q);
    return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, y.data(), nullptr).force;
  };
  const Eigen::VectorXd q = stack(x);
  EXPECT_LT(rel_diff(res.force, -fd_gradient(energy, q, 1e-6 * h)), 1e-6);
  EXPECT_LT(rel_diff(res.stiffness, -fd_jacobian(force, q, 1e-6 * h)), 1e-5);
}

TEST(SheetPair, TheCrossingGuardActsWithinATenthOfTheThickness) {
  hc::PairLaw pl = law();
  pl.barrier = hc::make_deep_barrier(pl.offset, h, 0.5, 1.0);
  const hc::DeepBarrier guard = hc::sheet_crossing_guard(pl.offset, h);
  EXPECT_NEAR(guard.reach, 0.1 * h, 1e-15);
  // a2 0.05 h above b's face, tilted by 0.2 rad: the guard acts on the closest pair (a2 over the
  // face) with the samples; force and tangent are the energy's derivatives.
  const std::vector<Vec3> x = straddling_pair(0.05 * h + std::sin(0.2) * (0.4 - 0.4 / 3) * 4 * h, -0.2);
  const hc::PairLag lag = hc::begin_pair_step(PairType::sheet_sheet, pl, x.data(), nullptr);
  const hc::PairResult res = hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, x.data(), nullptr);
  const hc::HertzResponse g = hc::deep_barrier(guard, pl.k, pl.offset, 0.95 * h);
  ASSERT_GT(g.energy, 0);
  EXPECT_GT(res.energy, g.energy);
  auto energy = [&](const Eigen::VectorXd& q) {
    const auto y = unstack(q);
    return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, y.data(), nullptr).energy;
  };
  auto force = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
    const auto y = unstack(q);
    return hc::evaluate_pair(PairType::sheet_sheet, pl, lag, {}, y.data(), nullptr).force;
  };
  const Eigen::VectorXd q = stack(x);
  EXPECT_LT(rel_diff(res.force, -fd_gradient(energy, q, 1e-7 * h)), 1e-6);
  EXPECT_LT(rel_diff(res.stiffness, -fd_jacobian(force, q, 1e-7 * h)), 1e-5);
  // Beyond its reach it adds nothing (the barrier test above is at 0.2 h).
  EXPECT_EQ(hc::deep_barrier(guard, pl.k, pl.offset, 0.8 * h).energy, 0.0);
}
