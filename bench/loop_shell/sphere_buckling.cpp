// Buckling of a closed sphere under external pressure: the classical critical pressure
// p_c = 2 E (h/R)^2 / sqrt(3 (1 - nu^2)) against the first pressure at which the tangent
// along the symmetric (pre-buckling) branch loses positive definiteness. Bisection on p; at
// each p the symmetric equilibrium is found by Newton with LDL^T (valid past p_c too) and the
// negative pivots of the converged tangent are counted.
//   loop_shell_sphere_buckling [level=4] [R/h=50]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "shell_fixture.hpp"

namespace {

// Negative pivots of the tangent at the symmetric equilibrium for pressure p (< 0: external).
int negative_pivots(int level, double R_over_h, double p) {
  const double R = 1.0, h = R / R_over_h, E = 1.0e7, nu = 0.3;
  std::string s = "bodies:\n  - name: sphere\n    element: loop_shell\n"
                  "    mesh: {generator: icosphere, radius: 1.0, level: " + std::to_string(level) + "}\n"
                  "    material: {E: " + tendril::format_double(E) + ", nu: " + tendril::format_double(nu) + "}\n"
                  "    thickness: " + tendril::format_double(h) + "\n    pressure: " + tendril::format_double(p) + "\n" +
                  shell_test::sphere_supports(R);
  shell_test::ShellModel m(s);
  m.system->solver().set_kind(tendril::Factorization::LDLT);
  m.system->set_time(1.0);
  std::vector<double> dq;
  for (int it = 0; it < 30; ++it) {
    m.system->evaluate(true);
    const auto fr = m.system->factorize(m.system->tangent());
    if (!fr.ok) return -1;
    m.system->solve(m.system->residual(), dq);
    m.system->apply_increment(dq);
    double mx = 0;
    for (double v : dq) mx = std::max(mx, std::abs(v));
    if (mx < 1e-12) break;
  }
  m.system->evaluate(true);
  return m.system->factorize(m.system->tangent()).negative_pivots;
}

}  // namespace

int main(int argc, char** argv) {
  const int level = argc > 1 ? std::atoi(argv[1]) : 4;
  const double R_over_h = argc > 2 ? std::atof(argv[2]) : 50;
  const double E = 1.0e7, nu = 0.3;
  const double pc = 2 * E / (R_over_h * R_over_h) / std::sqrt(3 * (1 - nu * nu));
  double lo = 0.2 * pc, hi = 2.0 * pc;
  std::printf("# level %d, R/h = %g, classical p_c = %.6g\n", level, R_over_h, pc);
  if (negative_pivots(level, R_over_h, -hi) <= 0) { std::printf("no instability below %.3g p_c\n", hi / pc); return 0; }
  for (int i = 0; i < 12; ++i) {
    const double mid = 0.5 * (lo + hi);
    const int neg = negative_pivots(level, R_over_h, -mid);
    std::printf("p/p_c = %.4f: %d negative pivots\n", mid / pc, neg);
    (neg > 0 ? hi : lo) = mid;
  }
  std::printf("critical pressure: %.4f p_c (bisection interval %.4f..%.4f)\n", 0.5 * (lo + hi) / pc, lo / pc, hi / pc);
  return 0;
}
