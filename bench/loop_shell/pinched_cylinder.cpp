// Pinched cylinder with rigid diaphragms: mesh-convergence table of the linear solution
// under the loads (which act at the limit points of the loaded nodes) against 1.8248e-5,
// with the time each mesh cost.
//   loop_shell_pinched_cylinder [quadrature=3] [largest n_axial=96]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "benchmark_scenes.hpp"
#include "shell_fixture.hpp"

int main(int argc, char** argv) {
  const int quadrature = argc > 1 ? std::atoi(argv[1]) : 3;
  const int largest = argc > 2 ? std::atoi(argv[2]) : 96;
  std::printf("# pinched cylinder, quadrature %d; reference %.5g\n# n_axial n_around dofs w_load w/ref seconds\n", quadrature,
              shell_test::kPinchedCylinder);
  for (int n : {8, 16, 24, 32, 48, 64, 96, 128}) {
    if (n > largest) break;
    const auto t0 = std::chrono::steady_clock::now();
    shell_test::ShellModel m(shell_test::pinched_cylinder_scene(n, quadrature));
    const auto ref = m.limit_points();
    m.linear_solve(1.0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double p[3] = {300, 0, 300};
    const int top = m.model.nearest_node(p);
    const double w = ref[top][2] - m.limit_points()[top][2];
    std::printf("%3d %3d %6d %.5e %.4f %7.3f\n", n, 2 * n, m.system->num_equations(), w, w / shell_test::kPinchedCylinder,
                seconds);
  }
  return 0;
}
