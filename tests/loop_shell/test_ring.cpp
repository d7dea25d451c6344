// Curved-geometry bending: a short closed cylinder (nu = 0, free ends) under the radial load
// p(theta) = p0 cos(2 theta) deforms as an inextensible ring in its second mode,
// w = p0 R^4 cos(2 theta) / (D (n^2 - 1)^2) with n = 2 (thin-ring theory).
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "shell_fixture.hpp"

TEST(RingMode, SecondModeDeflectionMatchesRingTheory) {
  const double L = 0.5, E = 1.0e6, h = 0.01, p0 = 1e-5, D = E * h * h * h / 12;
  const int nx = 4;
  std::vector<double> ratio;
  for (int n : {64, 128}) {
    auto f = [](double v) { return tendril::format_double(v); };
    std::string s = "bodies:\n  - name: ring\n    element: loop_shell\n"
                    "    mesh: {generator: cylinder_patch, radius: 1, length: 0.5, opening: 360, elements: [4, " +
                    std::to_string(n) + "]}\n"
                    "    material: {E: 1.0e6, nu: 0.0}\n    thickness: 0.01\n    boundary:\n"
                    "      - {plane: {axis: y, at: 0, tol: 1e-9}, fix: [uy]}\n"
                    "      - {plane: {axis: z, at: 0, tol: 1e-9}, fix: [uz]}\n"
                    "      - {near: [0, 0, 1], fix: [ux]}\n    loads:\n";
    // Nodal loads: p(theta) times each node's share of the surface (trapezoidal along x),
    // acting at the nodes' limit points. What remains is the limit surface's O(h^2) geometry
    // error (the limit ring of a regular n-gon has a radius ~ (1 - dtheta^2/6) R): -0.5% at
    // 64 elements around, hence the meshes.
    const double dth = 2 * M_PI / n;
    for (int i = 0; i <= nx; ++i)
      for (int j = 0; j < n; ++j) {
        const double share = (i == 0 || i == nx) ? 0.5 : 1.0, th = -M_PI + j * dth;
        const double F = p0 * std::cos(2 * th) * dth * L / nx * share;
        s += "      - {near: [" + f(i * L / nx) + ", " + f(std::sin(th)) + ", " + f(std::cos(th)) + "], force: [0, " +
             f(F * std::sin(th)) + ", " + f(F * std::cos(th)) + "]}\n";
      }
    shell_test::ShellModel m(s);
    const auto ref = m.limit_points();
    m.newton(1.0, 1e-8, p0 / D);
    const double top_point[3] = {L / 2, 0, 1};
    const int top = m.model.nearest_node(top_point);
    ratio.push_back((m.limit_points()[top][2] - ref[top][2]) / (p0 / (9 * D)));
    std::printf("ring mode 2, %d elements around: w / (p0 R^4 / 9D) = %.5f\n", n, ratio.back());
  }
  EXPECT_NEAR(ratio[0], 1.0, 0.03);
  EXPECT_NEAR(ratio[1], 1.0, 0.002);
  EXPECT_LT(std::abs(ratio[1] - 1), std::abs(ratio[0] - 1) / 4);  // second order or better
}
