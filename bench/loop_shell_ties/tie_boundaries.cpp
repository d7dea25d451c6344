// Convergence of the square plate's centre deflection (q L^4 / D) with boundaries written as
// kernel mirror ties on one explicit ghost row (tests/loop_shell/tie_plates.hpp): simply
// supported (half-turn ties) against Navier 0.00406235 and clamped (edge row held, even ghost
// ties) against 0.001265319, on lattices with and without mirror lines at the edges and the
// centre lines, and as quarters with two symmetry planes.
// Usage: loop_shell_tie_boundaries [largest n = 64]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "tie_plates.hpp"

using namespace tie_plates;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Solve>
void table(const char* title, double reference, int n_max, Solve solve) {
  std::printf("\n%s (reference %.9f)\n  n    w_c D/(q L^4)   error       order   equations  seconds\n", title, reference);
  double prev = 0;
  for (int n = 8; n <= n_max; n *= 2) {
    int eq = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const double w = solve(n, &eq);
    const double err = w / reference - 1;
    std::printf("  %-4d %.9f   %+.3e  ", n, w, err);
    if (prev != 0) std::printf("%5.2f", std::log2(std::abs(prev / err)));
    else std::printf("   - ");
    std::printf("   %-9d  %.2f\n", eq, seconds_since(t0));
    prev = err;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int n_max = argc > 1 ? std::atoi(argv[1]) : 64;
  for (bool clamp : {false, true}) {
    const double ref = clamp ? 0.001265319 : 0.00406235;  // Taylor & Govindjee 2004; Navier series
    const std::string what = clamp ? "clamped (edge row held, even ghost ties)" : "simply supported (half-turn ghost ties)";
    const std::pair<const char*, Mirror> lattices[] = {{"uniform lattice", Mirror::none},
                                                       {"mirror lines at the edges", Mirror::edges},
                                                       {"mirror lines at the centre lines", Mirror::centre},
                                                       {"mirror lines at the edges and centre lines", Mirror::edges_and_centre}};
    for (const auto& [name, mirror] : lattices)
      table((what + ", full plate, " + name).c_str(), ref, n_max,
            [&, mirror = mirror](int n, int* eq) { return full_plate(clamp, n, mirror, eq); });
    table((what + ", quarter with two symmetry planes (= full, centre lines)").c_str(), ref, n_max,
          [&](int n, int* eq) { return quarter_plate(clamp, n, false, eq); });
    table((what + ", quarter, its edges mirror lines too (= full, edges and centre)").c_str(), ref, n_max,
          [&](int n, int* eq) { return quarter_plate(clamp, n, true, eq); });
  }
  return 0;
}
