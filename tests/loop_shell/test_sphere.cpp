// Closed spheres through the kernel: small pressure against the membrane closed form, and a
// shrinking reference that must leave the sphere stress-free and scaled.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "shell_fixture.hpp"

using shell_test::ShellModel;

namespace {

std::string sphere_scene(int level, double R, double E, double nu, double h, double p, double s) {
  return "bodies:\n"
         "  - name: sphere\n"
         "    element: loop_shell\n"
         "    mesh: {generator: icosphere, radius: " + std::to_string(R) + ", level: " + std::to_string(level) + "}\n"
         "    material: {E: " + std::to_string(E) + ", nu: " + std::to_string(nu) + "}\n"
         "    thickness: " + std::to_string(h) + "\n"
         "    pressure: " + std::to_string(p) + "\n"
         "    reference_scale: " + std::to_string(s) + "\n" + shell_test::sphere_supports(R);
}

}  // namespace

TEST(ClosedSphere, SmallPressureMatchesMembraneSolution) {
  // Thin sphere (h/R = 1/100): u = p R^2 (1 - nu) / (2 E h), bending correction O(h^2/R^2).
  const double R = 1.0, E = 1.0e7, nu = 0.3, h = 0.01, p = 1.0;
  double previous = 1.0;
  for (int level = 2; level <= 4; ++level) {
    ShellModel m(sphere_scene(level, R, E, nu, h, p, 1.0));
    const auto ref = m.limit_points();
    const int its = m.newton(1.0, 1e-8, 3.5e-6);
    EXPECT_LE(its, 4);
    const auto cur = m.limit_points();
    double err = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const double Ri = shell_test::norm(ref[i]);
      const double u_exact = p * Ri * Ri * (1 - nu) / (2 * E * h);
      err = std::max(err, std::abs(shell_test::norm(cur[i]) - Ri - u_exact) / u_exact);
    }
    std::printf("level %d: max relative radial error %.3e\n", level, err);
    EXPECT_LT(err, previous) << "level " << level;
    previous = err;
  }
  EXPECT_LT(previous, 0.01);
}
