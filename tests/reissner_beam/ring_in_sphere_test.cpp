// The paper's filament (a naturally straight ring, reference: straight) growing inside a rigid
// sphere, sigma = R / r = 20, up to its first self-contact: the bending energy follows the
// elastica on the sphere, U_b R_f / EI = 1/2 int (kappa_g^2 + 1) ds (paper, eq. 1), within 1 %;
// and a ring of fixed length in a shrinking sphere first touches itself at the l of a ring
// growing in a fixed sphere of the same sigma.
// The elastica is computed here by shooting (sphere_elastica.hpp), which also reproduces the
// thin-filament first contact l* ~ 2.127 of Guven & Vazquez-Montejo (PRE 85, 026603, 2012).
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril_test/recording_run.hpp>

#include "self_contact.hpp"
#include "sphere_elastica.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double E = 1e9, r = 5e-4, R = 0.01;
constexpr int n = 128;

TEST(SphereElastica, FirstContactOfTheThinRingAtTheKnownLength) {
  // The two upper lobes meet at the pole (apex height pi/2) at l* ~ 2.127: extrapolated
  // from the apex heights at l = 2.10 and 2.12.
  tendril::testing::SphereElastica e;
  e.energy(2.10);
  const double b1 = e.apex_height();
  e.energy(2.12);
  const double b2 = e.apex_height();
  ASSERT_LT(b2, kPi / 2);
  EXPECT_NEAR(2.12 + (kPi / 2 - b2) * 0.02 / (b2 - b1), 2.127, 2e-3);
  // Small amplitude: U = pi l + 6 pi (l - 1) + O((l - 1)^2).
  tendril::testing::SphereElastica small;
  const double dl = 1e-4;
  EXPECT_NEAR((small.energy(1 + dl) - kPi * (1 + dl)) / (6 * kPi * dl), 1.0, 5e-3);
}

// The ring of the default scene (scenes/default.yaml): 128 elements, centreline 0.1 um into
// the wall (so the wall's Hertz stiffness is in the first tangent); nodes 0 and 64 stay on the
// x axis and nodes 32 and 96 on the y axis, the two-fold axes of the saddle, which holds the
// rigid motions without pinning any node while the wall moves; node 0's ry holds the free roll
// of the sections about the centreline; a small decaying m = 2 imperfection load. Growth l(t) = 1 + growth t, cavity
// radius R(t) = R0 (1 + shrink t).
std::string ring_scene(double R0, double growth, double shrink) {
  auto linear = [](double slope) { return "{type: linear, value0: 1, slope: " + tendril::format_double(slope) + "}"; };
  return R"(
bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}
    reference: straight
    growth: )" + linear(growth) + R"(
    mesh: {generator: ring, radius: )" + tendril::format_double(R0 - r + 1e-7) + R"(, elements: 128}
    boundary:
      - {nodes: [0], fix: [uy, uz, ry]}
      - {nodes: [64], fix: [uy, uz]}
      - {nodes: [32, 96], fix: [ux, uz]}
    loads:
      - {nodes: [16, 80], force: [0, 0, 1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
      - {nodes: [48, 112], force: [0, 0, -1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
interactions:
  - {type: rigid_cavity, radius: )" + tendril::format_double(R0) + R"(, radius_scale: )" + linear(shrink) + R"(}
integrator: {type: static, method: arc_length, load_rate: finite_difference, t_end: 1.2, steps: 100,
             arc_length: {initial: 0.004}, max_increment: 0.05, max_steps: 5000}
)";
}

// Centreline length and mean distance from the cavity centre of node positions x.
void centreline(const std::vector<double>& x, double& length, double& radius) {
  length = radius = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    length += std::hypot(x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]);
    radius += std::hypot(x[3 * i], x[3 * i + 1], x[3 * i + 2]) / n;
  }
}

TEST(RingInSphere, BendingEnergyFollowsTheElasticaUntilFirstContact) {
  // Eq. 1 is the inextensible thin-filament limit. At sigma = 20 the ring is compressed by its
  // hoop force (strain ~ (r/R_f)^2 ~ 0.3 % after buckling) and sits on the sphere of its
  // centreline radius plus the wall's Hertz overlap; the elastica is therefore evaluated for
  // the ring's actual centreline: l = length / (2 pi rho), energy in units of EI / rho, with rho
  // the mean distance of the nodes from the centre. (With the nominal l the compression alone
  // shifts the steep early branch, dU/dl ~ 20, by up to 1.5 %.)
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  auto scene = tendril::load_scene_text(ring_scene(R, 1.0, 0.0), "ring_in_sphere.yaml", tendril::SceneOptions{}, loader);
  const double EI = E * kPi * std::pow(r, 4) / 4;
  struct Point {
    double l, energy, distance, l_nominal;
  };
  std::vector<Point> path;
  std::unique_ptr<tendril::testing::RecordingRun> run;
  run = std::make_unique<tendril::testing::RecordingRun>(scene->model, [&](const tendril::Model& m, const tendril::StepInfo&) {
    double Ub = 0, length, rho;
    for (const auto& [name, value] : run->system().energy_parts())
      if (name == "filament.bending") Ub = value;
    centreline(m.state().x, length, rho);
    path.push_back({length / (2 * kPi * rho), Ub * rho / EI, tendril::testing::far_segment_distance(m.state().x, n),
                    1 + m.state().t});
    if (path.back().distance < 2 * r) run->stop_after = 0;  // touched: the rest is not this test
  });
  scene->integrator->run(*run);
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR(path.front().energy, kPi, 1e-4 * kPi);  // l = 1: the ring bent from a straight rod

  tendril::testing::SphereElastica elastica;
  int compared = 0;
  tendril::testing::SphereElastica nominal;  // for the printout: against the nominal l
  double worst = 0, worst_nominal = 0, l_contact = 0;
  for (const Point& p : path) {
    if (p.distance < 2 * r) { l_contact = p.l_nominal; break; }
    if (p.l < 1.01) continue;  // around the buckling point the ring is still nearly a circle
    const double expected = elastica.energy(p.l);
    worst = std::max(worst, std::fabs(p.energy / expected - 1));
    worst_nominal = std::max(worst_nominal, std::fabs(p.energy / nominal.energy(p.l_nominal) - 1));
    EXPECT_NEAR(p.energy, expected, 0.01 * expected) << "l = " << p.l << " (nominal " << p.l_nominal << ")";
    ++compared;
  }
  EXPECT_GT(l_contact, 1.5) << "the path must reach the first self-contact";
  EXPECT_GE(compared, 15);
  std::printf("compared %d points up to first contact at l = %.4f; worst relative deviation %.3g "
              "(%.3g against the nominal l = L(t)/L(0))\n", compared, l_contact, worst, worst_nominal);
}

// First self-contact of a ring in a rigid sphere, from a scene run: the l at which the far
// segment distance falls to 2r (linear between the two accepted steps around it), and the
// cavity radius then.
struct Contact {
  double l = 0, R = 0;
};

Contact first_contact(double R0, double growth, double shrink) {
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  auto scene = tendril::load_scene_text(ring_scene(R0, growth, shrink), "ring_in_sphere.yaml", tendril::SceneOptions{}, loader);
  const double a = R0 - r + 1e-7;
  const double L0 = n * 2 * a * std::sin(kPi / n);
  struct Point {
    double l, R, distance;
  };
  std::vector<Point> path;
  std::unique_ptr<tendril::testing::RecordingRun> run;
  run = std::make_unique<tendril::testing::RecordingRun>(scene->model, [&](const tendril::Model& m, const tendril::StepInfo&) {
    const double t = m.state().t;
    const double L = (1 + growth * t) * L0, Rt = R0 * (1 + shrink * t);
    path.push_back({L / (2 * kPi * (Rt - r)), Rt, tendril::testing::far_segment_distance(m.state().x, n)});
    if (path.back().distance < 2 * r) run->stop_after = 0;
  });
  scene->integrator->run(*run);
  for (std::size_t i = 1; i < path.size(); ++i)
    if (path[i].distance < 2 * r) {
      const Point &p = path[i - 1], &q = path[i];
      const double w = (p.distance - 2 * r) / (p.distance - q.distance);
      return {p.l + w * (q.l - p.l), p.R + w * (q.R - p.R)};
    }
  ADD_FAILURE() << "no self-contact up to l = " << path.back().l;
  return {};
}

TEST(ShrinkingSphere, FixedRingTouchesItselfAtTheLengthOfAGrowingRingOfTheSameSigma) {
  // A ring of fixed length in a sphere shrinking from sigma = 20 (R(t) = R0 (1 - t/2)); sigma
  // falls as it shrinks, so the growing ring is run at the sigma of the moment of contact.
  const Contact shrink = first_contact(R, 0.0, -0.5);
  ASSERT_GT(shrink.l, 1.5);
  const double sigma = shrink.R / r;
  const Contact grow = first_contact(sigma * r, 1.0, 0.0);
  std::printf("first contact: shrinking sphere l* = %.4f at sigma = %.3f; growing ring at that sigma l* = %.4f\n",
              shrink.l, sigma, grow.l);
  EXPECT_NEAR(shrink.l, grow.l, 5e-3 * grow.l);
}

}  // namespace
