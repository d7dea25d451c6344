// One full Newton iteration on a pressurised icosphere shell: model build, assembly of
// force + tangent, CHOLMOD factorization and solve, each timed separately.
//   sphere_newton [level=5] [repeats=3]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include <tendril/linear_solver.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril/system.hpp>

namespace {
double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
// Receives blocks and drops them: times the element alone, without the kernel's scatter.
class NullSink : public tendril::LocalSink {
 public:
  NullSink() { request_ = {true, true, true}; }
  void add(int, const double* f, const double* K) override { if (f && K) sink_ += f[0] + K[0]; }
  void add_energy(int, double v) override { sink_ += v; }
  double sink_ = 0;
};
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  const int level = argc > 1 ? std::atoi(argv[1]) : 5;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::string scene = R"(
bodies:
  - name: sphere
    element: loop_shell
    mesh: {generator: icosphere, radius: 1.0, level: )" + std::to_string(level) + R"(}
    material: {E: 1.0e7, nu: 0.3}
    thickness: 0.01
    pressure: 1.0
    boundary:
      - {near: [0, 0, 1], fix: [ux, uy]}
      - {near: [0, 0, -1], fix: [ux, uy]}
      - {plane: {axis: y, at: 0, tol: 1e-9}, fix: [uy]}
      - {near: [0.9510565163, 0.3090169944, 0], fix: [uz]}
)";
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  auto t0 = std::chrono::steady_clock::now();
  tendril::Model model = tendril::build_model_text(scene, "sphere_newton", loader);
  const double t_build = seconds_since(t0);
  tendril::Timers timers;
  tendril::System system(model, timers);
  system.set_time(1.0);
  std::printf("level %d: %d nodes, %d equations; %s\n", level, model.num_nodes(), system.num_equations(),
              tendril::LinearSolver::backend_description().c_str());
  std::printf("model build (mesh, shape tables, parallel split): %.3f s\n", t_build);
  std::vector<double> dq;
  for (int r = 0; r < repeats; ++r) {
    NullSink null;
    t0 = std::chrono::steady_clock::now();
    double c0 = cpu_seconds();
    model.bodies()[0].element->evaluate(model.view(), null);
    std::printf("element evaluation alone (energy, force, tangent): %.4f s wall, %.4f s cpu\n", seconds_since(t0),
                cpu_seconds() - c0);
    t0 = std::chrono::steady_clock::now();
    c0 = cpu_seconds();
    system.evaluate(true);
    const double t_asm = seconds_since(t0), c_asm = cpu_seconds() - c0;
    const auto res = system.residual();
    t0 = std::chrono::steady_clock::now();
    c0 = cpu_seconds();
    const auto fr = system.factorize(system.tangent());
    const double t_fac = seconds_since(t0), c_fac = cpu_seconds() - c0;
    if (!fr.ok) { std::printf("factorization failed: %s\n", fr.message.c_str()); return 1; }
    t0 = std::chrono::steady_clock::now();
    system.solve(res, dq);
    const double t_sol = seconds_since(t0);
    std::printf("iteration %d: assembly %.4f s, factorization %.4f s, solve %.4f s, total %.4f s wall "
                "(cpu: assembly %.4f s, factorization %.4f s; nnz %d)\n",
                r, t_asm, t_fac, t_sol, t_asm + t_fac + t_sol, c_asm, c_fac, system.tangent().nnz());
  }
  return 0;
}
