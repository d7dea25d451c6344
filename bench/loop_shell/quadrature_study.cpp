// Quadrature convergence study: the same problems with 1, 3 and 6 Gauss points per triangle.
//  - pressurised sphere (h/R = 1/20), max and mean radial error vs u = pR^2(1-nu)/(2Eh)
//  - clamped and simply supported square plates, centre deflection vs the Kirchhoff values
//  - CPU time of one element evaluation (energy, force, tangent) on the level-4 sphere
//   loop_shell_quadrature_study
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "shell_fixture.hpp"

namespace {

double cpu() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

class NullSink : public tendril::LocalSink {
 public:
  NullSink() { request_ = {true, true, true}; }
  void add(int, const double* f, const double*) override { if (f) s += f[0]; }
  void add_energy(int, double v) override { s += v; }
  double s = 0;
};

std::string plate(int n, int q, bool clamped) {
  const double dx = 1.0 / n;
  auto f = [](double v) { return tendril::format_double(v); };
  std::string s = "bodies:\n  - name: plate\n    element: loop_shell\n"
                  "    mesh: {generator: rectangle, size: [1, 1], elements: [" + std::to_string(n) + ", " + std::to_string(n) + "]}\n"
                  "    material: {E: 1.0e6, nu: 0.3}\n    thickness: 0.01\n    quadrature: " + std::to_string(q) +
                  "\n    body_force: [0, 0, -1e-5]\n    boundary:\n";
  for (const char* axis : {"x", "y"})
    for (double at : clamped ? std::vector<double>{0.5 * dx, 1 - 0.5 * dx} : std::vector<double>{0.0, 1.0})
      s += std::string("      - {plane: {axis: ") + axis + ", at: " + f(at) + ", tol: " + f((clamped ? 0.51 : 0.01) * dx) +
           "}, fix: " + (clamped ? "all" : "[uz]") + "}\n";
  if (!clamped) s += "      - {near: [0, 0, 0], fix: [ux, uy]}\n      - {near: [1, 0, 0], fix: [uy]}\n";
  return s;
}

}  // namespace

int main() {
  const double E = 1.0e7, nu = 0.3, h = 0.05, p = 1.0;
  std::printf("# sphere h/R = 1/20: level, quadrature, max |error|, mean error, element evaluation cpu [s]\n");
  for (int level = 2; level <= 4; ++level)
    for (int q : {1, 3, 6}) {
      shell_test::ShellModel m("bodies:\n  - name: sphere\n    element: loop_shell\n"
                               "    mesh: {generator: icosphere, radius: 1.0, level: " + std::to_string(level) + "}\n"
                               "    material: {E: 1.0e7, nu: 0.3}\n    thickness: 0.05\n    quadrature: " +
                               std::to_string(q) + "\n    pressure: 1.0\n" + shell_test::sphere_supports(1.0));
      const auto ref = m.limit_points();
      NullSink sink;
      const double c0 = cpu();
      const_cast<tendril::Element&>(m.body()).evaluate(m.view(), sink);
      const double t = cpu() - c0;
      m.newton(1.0, 1e-8, 1e-6);
      const auto cur = m.limit_points();
      double mx = 0, mean = 0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        const double Ri = shell_test::norm(ref[i]), u = p * Ri * Ri * (1 - nu) / (2 * E * h);
        const double e = (shell_test::norm(cur[i]) - Ri - u) / u;
        mx = std::max(mx, std::abs(e));
        mean += e / ref.size();
      }
      std::printf("%d %d %.4e %.4e %.4f\n", level, q, mx, mean, t);
    }
  const double D = 1.0e6 * 1e-6 / (12 * (1 - nu * nu)), q_load = 1e-5;
  for (bool clamped : {true, false}) {
    const double ref = clamped ? 0.001265319 : 0.00406235;
    std::printf("# %s plate: n, quadrature, w_c D/(q L^4), relative error (reference %.9g)\n",
                clamped ? "clamped" : "simply supported", ref);
    for (int n : {8, 16, 32})
      for (int q : {1, 3, 6}) {
        shell_test::ShellModel m(plate(n, q, clamped));
        m.newton(1.0, 1e-8, 1e-3);
        const double c[3] = {0.5, 0.5, 0};
        const double w = -m.limit_points()[m.model.nearest_node(c)][2] * D / q_load;
        std::printf("%d %d %.7f %.4e\n", n, q, w, (w - ref) / ref);
      }
  }
  return 0;
}
