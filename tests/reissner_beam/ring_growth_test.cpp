// Closed rings: rigid motions cost nothing; uniform growth by l leaves a stress-free circle of
// l times the radius (statically: Newton from the ungrown ring converges to it, and there the
// forces vanish); growth confined to a zone lengthens only that zone.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "beam_fixture.hpp"

namespace tendril::beam::testing {
namespace {

constexpr double kPi = std::numbers::pi;

// The paper's filament: r = 0.5 mm, E = 1 GPa, nu = 1/3.
BeamProperties filament() {
  BeamProperties p;
  const double E = 1e9, nu = 1.0 / 3, G = E / (2 * (1 + nu)), r = 5e-4;
  const double A = kPi * r * r, I = kPi * std::pow(r, 4) / 4;
  p.stiffness = {E * A, G * 2 * I, E * I, E * I, 6 * (1 + nu) / (7 + 6 * nu) * G * A};
  return p;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

TEST(Ring, ReferenceTriadsAreTangentInPlaneNormalAndBinormal) {
  BeamFixture f(circle_mesh(0.1, 12), filament());
  f.finalize();
  for (int i = 0; i < 12; ++i) {
    const double phi = 2 * kPi * i / 12;
    const Mat3 Q = f.triad(i);
    EXPECT_LT((Q.col(0) - Vec3(-std::sin(phi), std::cos(phi), 0)).norm(), 1e-12);
    EXPECT_LT((Q.col(1) - Vec3(-std::cos(phi), -std::sin(phi), 0)).norm(), 1e-12);  // towards the centre
    EXPECT_LT((Q.col(2) - Vec3::UnitZ()).norm(), 1e-12);
  }
}

TEST(Ring, RigidMotionsCostNoEnergyAndNoForce) {
  BeamFixture f(circle_mesh(0.1, 64), filament());
  f.finalize();
  const double EI = f.beam->properties().stiffness.EI1, R = 0.1;
  const double EA = f.beam->properties().stiffness.EA, Le = 2 * R * std::sin(kPi / 64);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    const Vec3 axis(g(rng), g(rng), g(rng));
    const Mat3 G = rotation_exp(2.0 * axis.normalized());
    const Vec3 c(g(rng), g(rng), g(rng));
    auto& st = f.model.state();
    for (int i = 0; i < f.model.num_nodes(); ++i) {
      const auto& X = f.model.reference_positions();
      const Vec3 x = G * Vec3(X[3 * i], X[3 * i + 1], X[3 * i + 2]) + c;
      for (int k = 0; k < 3; ++k) st.x[3 * i + k] = x[k];
      const Eigen::Quaterniond q(G * quat_to_matrix(f.model.reference_orientations().data() + 4 * i));
      st.q[4 * i] = q.w(); st.q[4 * i + 1] = q.x(); st.q[4 * i + 2] = q.y(); st.q[4 * i + 3] = q.z();
    }
    f.system->evaluate(false);
    EXPECT_LT(std::fabs(f.system->energy()), 1e-20 * EI / R);
    // Round-off only: positions of size |x| carry errors ~eps |x|, worth eps |x| EA / Le.
    double size = 0;
    for (double v : st.x) size = std::max(size, std::fabs(v));
    EXPECT_LT(max_abs(f.system->internal_force()), 10 * 2.2e-16 * size * EA / Le);
  }
}

// Newton from the ungrown ring (node 0 clamped; the ring may expand about it) to l = 1.3.
TEST(Ring, UniformGrowthGivesAStressFreeCircleOfTheGrownLength) {
  const double R = 0.1, l = 1.3;
  BeamProperties p = filament();
  p.growth = make_linear(1.0, l - 1.0);  // l(t) = 1 + 0.3 t
  const int n = 40;
  BeamFixture f(circle_mesh(R, n), p);
  f.fix_all(0);
  f.finalize();
  const double EI = p.stiffness.EI1;
  for (int k = 1; k <= 3; ++k) f.solve(k / 3.0, 1e-9 * EI / (R * R));
  // Centre of the grown circle: node 0 stays, the circle scales about it.
  const Vec3 x0 = f.position(0), centre = x0 - l * R * Vec3::UnitX();
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR((f.position(i) - centre).norm(), l * R, 1e-10 * R) << "node " << i;
    EXPECT_NEAR(std::fabs(f.position(i).z()), 0.0, 1e-12);
    // Triads unchanged (growth does not rotate the reference).
    EXPECT_LT((f.triad(i) - quat_to_matrix(f.model.reference_orientations().data() + 4 * i)).norm(), 1e-9);
  }
  EXPECT_LT(std::fabs(f.energy()), 1e-18 * EI / R);
  // Statically: zero forces everywhere (constrained DOFs included) at the grown circle.
  f.system->evaluate(false);
  EXPECT_LT(max_abs(f.system->internal_force_all_dofs()), 1e-8 * EI / (R * R));
}

TEST(Ring, GrowingRingUnderTheWrongLengthIsStressed) {
  // Control for the test above: the ungrown circle at l = 1.3 stores only axial energy,
  // n EA (Le - l Le)^2 / (2 l Le) for n chords of length Le (N = EA u / (l Le)).
  const double R = 0.1, l = 1.3;
  BeamProperties p = filament();
  p.growth = make_constant(l);
  const int n = 40;
  BeamFixture f(circle_mesh(R, n), p);
  f.finalize();
  f.system->evaluate(false);
  const double Le = 2 * R * std::sin(kPi / n), EA = p.stiffness.EA;
  const double expected = n * EA * std::pow(Le - l * Le, 2) / (2 * l * Le);
  double axial = 0;
  for (const auto& [name, value] : f.system->energy_parts())
    if (name == "beam.axial") axial = value;
  EXPECT_NEAR(axial, expected, 1e-12 * expected);
  EXPECT_NEAR(f.system->energy(), expected, 1e-9 * expected);  // no bending: the triads fit
}

TEST(GrowthZone, OnlyTheZoneLengthens) {
  // A free straight beam with growth in nodes [3, 6] grows stress-free: elements 3..5 reach
  // l L, the others keep L.
  const int n = 10;
  const double l = 1.5;
  BeamProperties p = filament();
  p.growth = make_linear(1.0, l - 1.0);
  p.growth_nodes = std::make_pair(3, 6);
  BeamFixture f(straight_mesh(Vec3::Zero(), Vec3(0.1, 0, 0), n), p);
  f.fix_all(0);
  f.finalize();
  for (int k = 1; k <= 2; ++k) f.solve(0.5 * k, 1e-6);
  for (int e = 0; e < n; ++e) {
    const double length = (f.position(e + 1) - f.position(e)).norm();
    const double expected = (e >= 3 && e < 6 ? l : 1.0) * 0.01;
    EXPECT_NEAR(length, expected, 1e-12) << "element " << e;
  }
}

TEST(GrowthZone, ArclengthIntervalSelectsElementsByMidpoint) {
  BeamProperties p = filament();
  p.growth = make_constant(2.0);
  p.growth_arclength = std::make_pair(0.022, 0.058);  // midpoints 0.025 ... 0.055
  BeamFixture f(straight_mesh(Vec3::Zero(), Vec3(0.1, 0, 0), 10), p);
  for (int e = 0; e < 10; ++e)
    EXPECT_NEAR(f.beam->reference_length(e, 0.0), (e >= 2 && e <= 5 ? 0.02 : 0.01), 1e-15) << e;
}

}  // namespace
}  // namespace tendril::beam::testing

namespace tendril::beam::testing {
namespace {

TEST(ParallelAssembly, SameForcesAndTangentAsTheSerialLoop) {
  // A 1201-element ring (odd: three colours) in a deformed state, assembled serially and by
  // colours in parallel: the same numbers up to the order of floating-point additions.
  const int n = 1201;
  std::vector<std::unique_ptr<BeamFixture>> f;
  for (int threshold : {1 << 30, 16}) {
    BeamProperties p = filament();
    p.parallel_threshold = threshold;
    p.growth = make_constant(1.01);
    f.push_back(std::make_unique<BeamFixture>(circle_mesh(0.2, n), p));
    f.back()->fix_all(0);
    f.back()->finalize();
    auto& x = f.back()->model.state().x;
    for (int i = 0; i < n; ++i) x[3 * i + 2] += 1e-3 * std::sin(3 * 2 * kPi * i / n);
    f.back()->system->evaluate(true);
  }
  const auto& g0 = f[0]->system->internal_force();
  const auto& g1 = f[1]->system->internal_force();
  const auto& K0 = f[0]->system->tangent().value;
  const auto& K1 = f[1]->system->tangent().value;
  ASSERT_EQ(g0.size(), g1.size());
  ASSERT_EQ(K0.size(), K1.size());
  const double gs = max_abs(g0), ks = max_abs(K0);
  for (std::size_t i = 0; i < g0.size(); ++i) EXPECT_NEAR(g0[i], g1[i], 1e-12 * gs);
  for (std::size_t i = 0; i < K0.size(); ++i) EXPECT_NEAR(K0[i], K1[i], 1e-12 * ks);
  EXPECT_NEAR(f[0]->system->energy(), f[1]->system->energy(), 1e-12 * f[0]->system->energy());
}

}  // namespace
}  // namespace tendril::beam::testing
