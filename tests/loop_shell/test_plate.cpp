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
  auto f = [](double v) { return tendril::format_double(v); };
  std::string s = "bodies:\n"
                  "  - name: plate\n"
                  "    element: loop_shell\n"
                  "    mesh: {generator: rectangle, size: [" + f(L) + ", " + f(L) + "], elements: [" +
                  std::to_string(n) + ", " + std::to_string(n) + "]}\n"
                  "    material: {E: " + f(E) + ", nu: " + f(nu) + "}\n"
                  "    thickness: " + f(h) + "\n"
                  "    body_force: [0, 0, " + f(-q) + "]\n"
                  "    boundary:\n";
  // Clamped: the edge row and the first interior row are held (so are the extrapolated
  // ghosts beyond), which makes the limit surface's position and slope vanish exactly along
  // the edge; it also stiffens the first element row: first-order error, from below.
  for (const char* axis : {"x", "y"})
    for (double at : {0.5 * dx, L - 0.5 * dx})
      s += std::string("      - {plane: {axis: ") + axis + ", at: " + f(at) + ", tol: " + f(0.51 * dx) + "}, fix: all}\n";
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
    const double c[3] = {L / 2, L / 2, 0};
    const int centre = m.model.nearest_node(c);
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

TEST(CantileverStrip, InPlaneBendingWithFreeEdgesConvergesToBeamTheory) {
  // A strip L x b (b/L = 0.1) clamped at x = 0 and loaded in its own plane (membrane action
  // only, free long edges): tip deflection q b L^4/(8 E I) (1 + 0.8 (b/L)^2) with I = h b^3/12
  // (Euler-Bernoulli plus the Timoshenko shear term for nu = 0, shear coefficient 5/6).
  const double L = 1.0, b = 0.1, E = 1.0e6, h = 0.01, q = 1e-3;
  const double I = h * b * b * b / 12;
  const double w_ref = q * b * L * L * L * L / (8 * E * I) * (1 + 0.8 * (b / L) * (b / L));
  std::vector<double> w_n;
  for (int n : {16, 32, 64}) {
    const double dx = L / n;
    auto f = [](double v) { return tendril::format_double(v); };
    ShellModel m("bodies:\n  - name: strip\n    element: loop_shell\n"
                 "    mesh: {generator: rectangle, size: [1, 0.1], elements: [" + std::to_string(n) + ", " +
                 std::to_string(n / 8) + "]}\n"
                 "    material: {E: 1.0e6, nu: 0.0}\n    thickness: 0.01\n"
                 "    body_force: [0, " + f(q) + ", 0]\n    boundary:\n"
                 "      - {plane: {axis: x, at: " + f(0.5 * dx) + ", tol: " + f(0.51 * dx) + "}, fix: all}\n");
    const auto ref = m.limit_points();
    m.newton(1.0, 1e-8, w_ref);
    const double tip_point[3] = {L, b / 2, 0};
    const int tip = m.model.nearest_node(tip_point);
    w_n.push_back(m.limit_points()[tip][1] - ref[tip][1]);
    std::printf("in-plane cantilever %dx%d: tip / beam theory = %.5f\n", n, n / 8, w_n.back() / w_ref);
  }
  const double r = (w_ref - w_n[1]) / (w_ref - w_n[2]);
  EXPECT_GT(r, 1.7);
  EXPECT_LT(r, 3.0);
  EXPECT_NEAR((2 * w_n[2] - w_n[1]) / w_ref, 1.0, 0.015);
}

TEST(SimplySupportedPlate, CentreDeflectionConvergesToNavierSolution) {
  // Square plate, edges held in z only (extrapolated ghosts make the limit surface's
  // deflection vanish along them): Navier series w_c = 0.00406235 q L^4 / D for nu = 0.3
  // (Timoshenko & Woinowsky-Krieger, Table 8).
  const double L = 1.0, E = 1.0e6, nu = 0.3, h = 0.01, q = 1e-5;
  const double D = E * h * h * h / (12 * (1 - nu * nu));
  const double w_ref = 0.00406235 * q * L * L * L * L / D;
  std::vector<double> err, w_n;
  for (int n : {8, 16, 32}) {
    const double dx = L / n;
    auto f = [](double v) { return tendril::format_double(v); };
    std::string s = "bodies:\n  - name: plate\n    element: loop_shell\n"
                    "    mesh: {generator: rectangle, size: [1, 1], elements: [" + std::to_string(n) + ", " +
                    std::to_string(n) + "]}\n"
                    "    material: {E: 1.0e6, nu: 0.3}\n    thickness: 0.01\n"
                    "    body_force: [0, 0, " + f(-q) + "]\n    boundary:\n";
    for (const char* axis : {"x", "y"})
      for (double at : {0.0, L})
        s += std::string("      - {plane: {axis: ") + axis + ", at: " + f(at) + ", tol: " + f(0.01 * dx) + "}, fix: [uz]}\n";
    s += "      - {near: [0, 0, 0], fix: [ux, uy]}\n      - {near: [1, 0, 0], fix: [uy]}\n";
    ShellModel m(s);
    m.newton(1.0, 1e-8, w_ref);
    const double c[3] = {L / 2, L / 2, 0};
    const double w = -m.limit_points()[m.model.nearest_node(c)][2];
    err.push_back(std::abs(w - w_ref) / w_ref);
    w_n.push_back(w);
    EXPECT_LT(w, w_ref);  // the ghost rule stiffens the edges slightly
    std::printf("simply supported plate %dx%d: w_c D/(q L^4) = %.7f (reference 0.00406235), error %.3e\n", n, n,
                w * D / (q * L * L * L * L), err.back());
  }
  // First order (the extrapolated ghosts also tie the in-plane and corner behaviour), and
  // the Richardson extrapolation of the two finest meshes matches the series solution.
  EXPECT_LT(err[1], 0.65 * err[0]);
  EXPECT_LT(err[2], 0.65 * err[1]);
  EXPECT_NEAR((2 * w_n[2] - w_n[1]) / w_ref, 1.0, 0.01);
}

TEST(SimplySupportedStrip, FreeEdgesAllowAnticlasticBending) {
  // A narrow strip (b/L = 0.1, nu = 0.3) simply supported at its ends, long edges free: the
  // free edges must let the strip curve anticlastically, so the deflection approaches the
  // beam value 5 q L^4 / (384 E h^3/12), not the plate-strip value (1 - nu^2) times it.
  const double L = 1.0, E = 1.0e6, h = 0.01, q = 1e-5, nu = 0.3;
  const double w_beam = 5 * q * L * L * L * L / (384 * E * h * h * h / 12);
  std::vector<double> ratio;
  for (int n : {16, 32}) {
    const double dx = L / n;
    auto f = [](double v) { return tendril::format_double(v); };
    ShellModel m("bodies:\n  - name: strip\n    element: loop_shell\n"
                 "    mesh: {generator: rectangle, size: [1, 0.1], elements: [" + std::to_string(n) + ", " +
                 std::to_string(n / 10 + 2) + "]}\n"
                 "    material: {E: 1.0e6, nu: 0.3}\n    thickness: 0.01\n"
                 "    body_force: [0, 0, " + f(-q) + "]\n    boundary:\n"
                 "      - {plane: {axis: x, at: 0, tol: " + f(0.01 * dx) + "}, fix: [uz]}\n"
                 "      - {plane: {axis: x, at: 1, tol: " + f(0.01 * dx) + "}, fix: [uz]}\n"
                 "      - {near: [0, 0, 0], fix: [ux, uy]}\n      - {near: [1, 0, 0], fix: [uy]}\n");
    m.newton(1.0, 1e-8, w_beam);
    const double p[3] = {L / 2, 0, 0};
    ratio.push_back(-m.limit_points()[m.model.nearest_node(p)][2] / w_beam);
    std::printf("simply supported strip n=%d: free-edge deflection / beam theory = %.5f (plate strip: %.4f)\n", n,
                ratio.back(), 1 - nu * nu);
  }
  EXPECT_GT(ratio[1], ratio[0]);
  EXPECT_NEAR(ratio[1], 1.0, 0.02);
}
