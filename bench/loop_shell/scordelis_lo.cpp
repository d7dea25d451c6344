// Scordelis-Lo roof: mesh-convergence table of the geometrically linear solution (one Newton
// iteration from the reference, as the published values are linear), with the time it cost,
// against the Kirchhoff-Love value 0.3006 and MacNeal & Harder's 0.3024. The last column is
// the fully nonlinear solution at the same load (the roof deflects by ~h, so it differs).
// Two tables: extrapolated ghosts (diaphragms hold the end rows), and explicit ghost rows with
// the diaphragms as mirror ties (benchmark_scenes.hpp).
//   loop_shell_scordelis_lo [quadrature=3] [largest n=128]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "benchmark_scenes.hpp"
#include "shell_fixture.hpp"

int main(int argc, char** argv) {
  const int quadrature = argc > 1 ? std::atoi(argv[1]) : 3;
  const int largest = argc > 2 ? std::atoi(argv[2]) : 128;
  std::printf("# Scordelis-Lo roof, quadrature %d; w = vertical deflection at the middle of a free edge\n", quadrature);
  const double t = 40 * M_PI / 180, edge[3] = {25, -25 * std::sin(t), 25 * std::cos(t)}, crown[3] = {25, 0, 25};
  for (bool tied : {false, true}) {
    std::printf("# %s\n", tied ? "explicit ghost rows, diaphragms as mirror ties [1, -1, -1], free ghost rows at the free edges"
                                 : "extrapolated ghosts, diaphragms hold uy, uz of the end rows");
    std::printf("# n   dofs  w_linear  w/%.4f  w/%.4f  crown   seconds  w_nonlinear\n", shell_test::kScordelisLoKirchhoffLove,
                shell_test::kScordelisLoMacNealHarder);
    for (int n = 4; n <= largest; n *= 2) {
      const auto t0 = std::chrono::steady_clock::now();
      shell_test::ShellModel m(shell_test::scordelis_lo_scene(n, quadrature, tied));
      const auto ref = m.limit_points();
      m.linear_solve(1.0);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const int a = m.model.nearest_node(edge), c = m.model.nearest_node(crown);
      const auto cur = m.limit_points();
      const double w = ref[a][2] - cur[a][2], wc = ref[c][2] - cur[c][2];
      double w_nl = NAN;
      if (n <= 32) {
        shell_test::ShellModel nl(shell_test::scordelis_lo_scene(n, quadrature, tied));
        nl.newton(1.0, 1e-8, 0.3);
        w_nl = ref[a][2] - nl.limit_points()[a][2];
      }
      std::printf("%3d %6d %.5f  %.4f   %.4f  %.5f %7.3f  %.5f\n", n, m.system->num_equations(), w,
                  w / shell_test::kScordelisLoKirchhoffLove, w / shell_test::kScordelisLoMacNealHarder, wc, seconds, w_nl);
    }
  }
  return 0;
}
