// The curved-shell benchmarks of the shell obstacle course (Belytschko et al. 1985), linear
// solutions, against their published values; and point loads acting at limit points.
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "benchmark_scenes.hpp"
#include "shell_fixture.hpp"

namespace {

double scordelis_lo_deflection(int n, bool tied_diaphragms = false) {
  shell_test::ShellModel m(shell_test::scordelis_lo_scene(n, 3, tied_diaphragms));
  const auto ref = m.limit_points();
  m.linear_solve(1.0);
  const double t = 40 * M_PI / 180, edge[3] = {25, -25 * std::sin(t), 25 * std::cos(t)};
  const int a = m.model.nearest_node(edge);
  return ref[a][2] - m.limit_points()[a][2];
}

double pinched_cylinder_deflection(int n) {
  shell_test::ShellModel m(shell_test::pinched_cylinder_scene(n));
  const auto ref = m.limit_points();
  m.linear_solve(1.0);
  const double p[3] = {300, 0, 300};
  const int top = m.model.nearest_node(p);
  return ref[top][2] - m.limit_points()[top][2];
}

}  // namespace

// Membrane-bending interaction on a curved open surface: diaphragm (simply supported) ends
// and free straight edges, both through the ghost vertices.
TEST(ScordelisLoRoof, FreeEdgeDeflectionConvergesToKirchhoffLoveValue) {
  const double ref = shell_test::kScordelisLoKirchhoffLove;
  std::vector<double> w;
  for (int n : {8, 16, 32}) {
    w.push_back(scordelis_lo_deflection(n));
    std::printf("Scordelis-Lo %2d x %2d: w = %.5f (%.4f of %.4f)\n", n, n, w.back(), w.back() / ref, ref);
  }
  EXPECT_LT(w[0], w[1]);  // converges from below (the ghost boundary rows are stiff)
  EXPECT_LT(w[1], w[2]);
  EXPECT_LT(w[2], ref);
  EXPECT_NEAR(w[2] / ref, 1.0, 0.015);
  // First-order convergence (the boundary scheme's order): Richardson from 16 and 32.
  EXPECT_NEAR((2 * w[2] - w[1]) / ref, 1.0, 0.01);
}

// The same roof with explicit ghost rows: diaphragms as kernel mirror ties, free ghost rows
// beyond the free edges. No row is over-constrained, and it converges much faster.
TEST(ScordelisLoRoof, TiedDiaphragmsConvergeFaster) {
  const double ref = shell_test::kScordelisLoKirchhoffLove;
  std::vector<double> w;
  for (int n : {8, 16, 32}) {
    w.push_back(scordelis_lo_deflection(n, true));
    std::printf("Scordelis-Lo, tied diaphragms, %2d x %2d: w = %.5f (%.4f of %.4f)\n", n, n, w.back(), w.back() / ref, ref);
  }
  EXPECT_LT(w[0], w[1]);
  EXPECT_LT(w[1], w[2]);
  EXPECT_NEAR(w[1] / ref, 1.0, 0.005);
  EXPECT_NEAR(w[2] / ref, 1.0, 0.001);
  EXPECT_LT(std::abs(w[2] - ref), std::abs(w[1] - ref) / 4);  // second order or better
}

// A concentrated load on a closed cylinder: the load acts at the limit point of the loaded
// node, so the deflection under it converges to the series solution.
TEST(PinchedCylinder, DeflectionUnderTheLoadConvergesToSeriesSolution) {
  const double ref = shell_test::kPinchedCylinder;
  std::vector<double> w;
  for (int n : {24, 32, 48}) {
    w.push_back(pinched_cylinder_deflection(n));
    std::printf("pinched cylinder %2d x %2d: w = %.5e (%.4f of %.5g)\n", n, 2 * n, w.back(), w.back() / ref, ref);
  }
  EXPECT_LT(w[0], w[1]);
  EXPECT_LT(w[1], w[2]);
  EXPECT_LT(w[2], 1.002 * ref);
  EXPECT_NEAR(w[2] / ref, 1.0, 0.015);
}

// A force put on a control node is spread with Loop's limit mask: at a valence-6 vertex the
// node itself carries 1/2 and each ring neighbour 1/12 (Loop 1987), and the total is F.
TEST(PointLoad, ActsAtTheLimitPointOfTheNode) {
  shell_test::ShellModel m(R"(
bodies:
  - name: plate
    element: loop_shell
    mesh: {generator: rectangle, size: [1, 1], elements: [6, 6]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.01
    loads:
      - {near: [0.5, 0.5, 0], force: [0, 0, -2]}
)");
  std::map<int, double> share;
  double total = 0;
  for (const auto& l : m.model.loads()) {
    share[m.model.dof_node(l.dof)] += l.magnitude;
    total += l.magnitude;
  }
  EXPECT_NEAR(total, -2.0, 1e-14);
  ASSERT_EQ(share.size(), 7u);
  const double centre[3] = {0.5, 0.5, 0};
  const int c = m.model.nearest_node(centre);
  for (const auto& [node, f] : share) EXPECT_NEAR(f, node == c ? -1.0 : -2.0 / 12, 1e-14) << "node " << node;
}
