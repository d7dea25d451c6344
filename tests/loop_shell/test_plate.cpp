// Flat plates with ghost rows: the clamped square plate under uniform load against the
// Kirchhoff plate value w_c = 0.001265319 q L^4 / D (Taylor & Govindjee 2004, the value the
// libMesh subdivision-shell example converges to).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shell_fixture.hpp"

using shell_test::ShellModel;

namespace {

std::string clamped_plate(int n, double L, double E, double nu, double h, double q) {
  const double dx = L / n;
  auto f = [](double v) { return std::to_string(v); };
  std::string s = "bodies:\n"
                  "  - name: plate\n"
                  "    element: loop_shell\n"
                  "    mesh: {generator: rectangle, size: [" + f(L) + ", " + f(L) + "], elements: [" +
                  std::to_string(n) + ", " + std::to_string(n) + "], ghost_layers: 1}\n"
                  "    material: {E: " + f(E) + ", nu: " + f(nu) + "}\n"
                  "    thickness: " + f(h) + "\n"
                  "    body_force: [0, 0, " + f(-q) + "]\n"
                  "    boundary:\n";
  // Clamped: the ghost row, the edge row and the first interior row are held, which makes
  // the limit surface's position and slope vanish exactly along the edge (it also stiffens
  // the first element row: the error is first order in the mesh size, from below).
  for (const char* axis : {"x", "y"})
    for (double at : {0.0, L})
      s += std::string("      - {plane: {axis: ") + axis + ", at: " + f(at) + ", tol: " + f(1.01 * dx) + "}, fix: all}\n";
  return s;
}

}  // namespace

TEST(ClampedPlate, CentreDeflectionConvergesToKirchhoffValue) {
  const double L = 1.0, E = 1.0e6, nu = 0.3, h = 0.01, q = 1e-5;
  const double D = E * h * h * h / (12 * (1 - nu * nu));
  const double w_ref = 0.001265319 * q * L * L * L * L / D;
  std::vector<double> w_n;
  for (int n : {8, 16, 32}) {
    ShellModel m(clamped_plate(n, L, E, nu, h, q));
    m.newton(1.0, 1e-8, w_ref);
    const int g = 1, rows = n + 1 + 2 * g, centre = (n / 2 + g) * rows + (n / 2 + g);
    const double w = -m.limit_points()[centre][2];
    const double err = std::abs(w - w_ref) / w_ref;
    std::printf("clamped plate %dx%d: w_c D/(q L^4) = %.7f (reference 0.001265319), error %.3e\n", n, n,
                w * D / (q * L * L * L * L), err);
    EXPECT_LT(w, w_ref) << n;  // over-constrained edge rows: stiffer than the plate
    w_n.push_back(w);
  }
  // First order: the error halves with the mesh size; the Richardson extrapolation of the
  // two finest meshes lands on the reference.
  const double r1 = (w_ref - w_n[0]) / (w_ref - w_n[1]), r2 = (w_ref - w_n[1]) / (w_ref - w_n[2]);
  EXPECT_GT(r1, 1.7); EXPECT_LT(r1, 2.5);
  EXPECT_GT(r2, 1.7); EXPECT_LT(r2, 2.5);
  const double extrapolated = 2 * w_n[2] - w_n[1];
  EXPECT_NEAR(extrapolated / w_ref, 1.0, 0.01);
}
