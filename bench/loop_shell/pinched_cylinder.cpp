// Pinched cylinder with rigid end diaphragms (Belytschko et al. 1985; MacNeal & Harder):
// R = 300, L = 600, h = 3, E = 3e6, nu = 0.3, two opposite radial point loads P = 1 at
// mid-length. Reference: radial displacement under the load 1.8248e-5. Full closed cylinder
// (no symmetry planes), diaphragms hold uy, uz on the end rows.
//   loop_shell_pinched_cylinder [quadrature=3]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "shell_fixture.hpp"

int main(int argc, char** argv) {
  const int quadrature = argc > 1 ? std::atoi(argv[1]) : 3;
  std::printf("# pinched cylinder, quadrature %d; reference 1.8248e-5\n# n_axial n_around dofs w_load w/ref\n", quadrature);
  for (int n : {8, 16, 32, 48}) {
    const double L = 600;
    auto f = [](double v) { return tendril::format_double(v); };
    std::string s = "bodies:\n  - name: cyl\n    element: loop_shell\n"
                    "    mesh: {generator: cylinder_patch, radius: 300, length: 600, opening: 360, elements: [" +
                    std::to_string(n) + ", " + std::to_string(2 * n) + "]}\n"
                    "    material: {E: 3.0e6, nu: 0.3}\n    thickness: 3.0\n    quadrature: " + std::to_string(quadrature) +
                    "\n    boundary:\n";
    for (double at : {0.0, L})
      s += "      - {plane: {axis: x, at: " + f(at) + ", tol: " + f(0.01 * L / n) + "}, fix: [uy, uz]}\n";
    s += "      - {near: [300, 300, 0], fix: [ux]}\n";
    s += "    loads:\n      - {near: [300, 0, 300], force: [0, 0, -1]}\n      - {near: [300, 0, -300], force: [0, 0, 1]}\n";
    shell_test::ShellModel m(s);
    const auto ref = m.limit_points();
    m.newton(1.0, 1e-6, 1e-5);
    const double p[3] = {300, 0, 300};
    const int top = m.model.nearest_node(p);
    const double w = ref[top][2] - m.limit_points()[top][2];
    std::printf("%3d %3d %6d %.5e %.4f\n", n, 2 * n, m.system->num_equations(), w, w / 1.8248e-5);
  }
  return 0;
}
