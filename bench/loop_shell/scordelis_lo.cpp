// Scordelis-Lo roof study (MacNeal & Harder 1985): cylinder R = 25 around x, L = 50, opening
// 80 degrees, h = 0.25, E = 4.32e8, nu = 0, self-weight 90 per area, rigid diaphragms at
// x = 0 and x = L (uy = uz = 0 on the end rows; extrapolated ghosts), straight edges free.
// Reference: vertical deflection 0.3024 at the middle of a free edge.
//   loop_shell_scordelis_lo [quadrature=3]   -> mesh-convergence table
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "shell_fixture.hpp"

int main(int argc, char** argv) {
  const int quadrature = argc > 1 ? std::atoi(argv[1]) : 3;
  std::printf("# Scordelis-Lo roof, quadrature %d; reference 0.3024\n# n  dofs  w_free_edge  w/0.3024\n", quadrature);
  for (int n : {4, 8, 16, 32}) {
    const double L = 50;
    auto f = [](double v) { return tendril::format_double(v); };
    std::string s = "bodies:\n  - name: roof\n    element: loop_shell\n"
                    "    mesh: {generator: cylinder_patch, radius: 25, length: 50, opening: 80, elements: [" +
                    std::to_string(n) + ", " + std::to_string(n) + "]}\n"
                    "    material: {E: 4.32e8, nu: 0.0}\n    thickness: 0.25\n    quadrature: " +
                    std::to_string(quadrature) + "\n    body_force: [0, 0, -90]\n    boundary:\n";
    for (double at : {0.0, L})
      s += "      - {plane: {axis: x, at: " + f(at) + ", tol: " + f(0.01 * L / n) + "}, fix: [uy, uz]}\n";
    s += "      - {near: [25, 0, 25], fix: [ux]}\n";
    shell_test::ShellModel m(s);
    const auto ref = m.limit_points();
    m.newton(1.0, 1e-8, 0.3);
    // Both free edges (the lattice's diagonals make them differ slightly) and the crown.
    const double t = 40 * M_PI / 180, p[3] = {25, -25 * std::sin(t), 25 * std::cos(t)};
    const double p2[3] = {25, 25 * std::sin(t), 25 * std::cos(t)}, crown[3] = {25, 0, 25};
    const auto cur = m.limit_points();
    const int a = m.model.nearest_node(p), b = m.model.nearest_node(p2), c = m.model.nearest_node(crown);
    const double w = ref[a][2] - cur[a][2], w2 = ref[b][2] - cur[b][2], wc = ref[c][2] - cur[c][2];
    std::printf("%3d %6d %.5f %.4f   other edge %.5f, crown %.5f\n", n, m.system->num_equations(), w, w / 0.3024, w2, wc);
  }
  return 0;
}
