// Closed spheres through the kernel: small pressure against the membrane closed form, and a
// shrinking reference that must leave the sphere stress-free and scaled.
#include <array>
#include <cmath>
#include <vector>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "shell_fixture.hpp"

using shell_test::ShellModel;

namespace {

std::string sphere_scene(int level, double R, double E, double nu, double h, const std::string& extra) {
  return "bodies:\n"
         "  - name: sphere\n"
         "    element: loop_shell\n"
         "    mesh: {generator: icosphere, radius: " + tendril::format_double(R) + ", level: " + std::to_string(level) + "}\n"
         "    material: {E: " + tendril::format_double(E) + ", nu: " + tendril::format_double(nu) + "}\n"
         "    thickness: " + tendril::format_double(h) + "\n" + extra + shell_test::sphere_supports(R);
}

// Relative error of each limit point's radial displacement against the membrane solution
// u = p R_i^2 (1 - nu) / (2 E h), R_i the point's own reference radius: worst and mean.
struct RadialError { double max = 0, mean = 0; };
RadialError radial_error(const std::vector<std::array<double, 3>>& ref, const std::vector<std::array<double, 3>>& cur,
                         double p, double E, double nu, double h) {
  RadialError r;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double Ri = shell_test::norm(ref[i]);
    const double u_exact = p * Ri * Ri * (1 - nu) / (2 * E * h);
    const double e = (shell_test::norm(cur[i]) - Ri - u_exact) / u_exact;
    r.max = std::max(r.max, std::abs(e));
    r.mean += e / double(ref.size());
  }
  return r;
}

}  // namespace

TEST(ClosedSphere, SmallPressureConvergesToMembraneSolution) {
  // u = p R^2 (1 - nu) / (2 E h) (membrane theory; the bending correction is O(h^2/R^2) =
  // 2e-4 here). The discrete error comes from the limit surface of the icosphere net, which
  // is not exactly spherical (radius varies by ~1e-3 R at level 3): it must shrink with the
  // level, both at the worst node and on average. R is each node's own reference radius.
  const double R = 1.0, E = 1.0e7, nu = 0.3, h = 0.05, p = 1.0;
  const double u_scale = p * R * R * (1 - nu) / (2 * E * h);
  double previous_max = 1.0, previous_mean = 1.0;
  for (int level = 2; level <= 4; ++level) {
    ShellModel m(sphere_scene(level, R, E, nu, h, "    pressure: 1.0\n"));
    const auto ref = m.limit_points();
    EXPECT_LE(m.newton(1.0, 1e-8, u_scale), 4);  // a nearly linear problem
    const auto [max_err, mean_err] = radial_error(ref, m.limit_points(), p, E, nu, h);
    std::printf("level %d: radial displacement error max %.3e, mean %.3e\n", level, max_err, mean_err);
    EXPECT_LT(max_err, 0.6 * previous_max) << "level " << level;
    EXPECT_LT(std::abs(mean_err), 0.6 * previous_mean) << "level " << level;
    previous_max = max_err;
    previous_mean = std::abs(mean_err);
  }
  EXPECT_LT(previous_max, 0.02);
  EXPECT_LT(previous_mean, 1e-3);
}

TEST(ClosedSphere, ShrunkReferenceIsStressFreeAndScaled) {
  // With the reference scaled by s and nothing else acting, the equilibrium is the mesh
  // scaled by s (every strain vanishes exactly there): Newton from the unscaled mesh must
  // land on s X with zero energy. s < 1 starts in tension (shrinking), s > 1 in compression
  // (growth; reached in small steps of s since a compressed sphere can buckle).
  for (double s : {0.8, 1.05}) {
    const double R = 0.5;
    ShellModel m(sphere_scene(2, R, 1.0e6, 0.35, 0.01,
                              "    reference_scale: {type: ramp, t0: 0, t1: 1, value0: 1, value1: " +
                                  tendril::format_double(s) + "}\n"));
    const auto X = m.model.reference_positions();
    for (int step = 1; step <= 10; ++step) m.newton(0.1 * step, 1e-11, R);
    const auto& x = m.model.state().x;
    double err = 0;
    for (std::size_t i = 0; i < x.size(); ++i) err = std::max(err, std::abs(x[i] - s * X[i]));
    EXPECT_LT(err, 1e-9 * R) << "s = " << s;
    m.system->evaluate(false);
    EXPECT_LT(std::abs(m.energy_part("sphere.membrane")), 1e-18) << "s = " << s;
    EXPECT_LT(std::abs(m.energy_part("sphere.bending")), 1e-18) << "s = " << s;
  }
}

TEST(ClosedSphere, VeryThinSheetsStayWellConditioned) {
  // Hard case: R/h up to 1e4, where bending is 1e-8 of stretching. Newton still converges in
  // a few iterations (the factorization sees the full stiffness contrast) and the mean radial
  // displacement still matches the membrane solution.
  const double R = 1.0, E = 1.0e7, nu = 0.3;
  for (double h : {1e-3, 1e-4}) {
    const double p = 2 * E * h * 1e-5 / (1 - nu);  // u = 1e-5 R
    const double u_scale = p * R * R * (1 - nu) / (2 * E * h);
    ShellModel m(sphere_scene(4, R, E, nu, h, "    pressure: " + tendril::format_double(p) + "\n"));
    const auto ref = m.limit_points();
    const int iterations = m.newton(1.0, 1e-8, u_scale);
    const auto [max_err, mean_err] = radial_error(ref, m.limit_points(), p, E, nu, h);
    std::printf("R/h = %.0e: %d Newton iterations, radial displacement error max %.3e, mean %.3e\n", R / h, iterations,
                max_err, mean_err);
    EXPECT_LE(iterations, 4) << "R/h = " << R / h;
    EXPECT_LT(std::abs(mean_err), 2e-3) << "R/h = " << R / h;
    // Pointwise, a membrane-dominated thin sphere follows the ~1e-3 radius variation of the
    // limit surface (u ~ local R^2): about 10% here, bounded, not growing with R/h.
    EXPECT_LT(max_err, 0.15) << "R/h = " << R / h;
  }
}
