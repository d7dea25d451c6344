// One Newton iteration on the pressurised icosphere shell (pressurised_sphere.hpp): model
// build, assembly of force + tangent, CHOLMOD factorization and solve, each timed separately,
// and the iteration of modified Newton (static integrator, tangent: reuse), which keeps the
// factorization: assembly of the force alone + solve. Medians of the repeats.
//   sphere_newton [level=5] [repeats=5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include <tendril/linear_solver.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril/system.hpp>

#include "bench_tools.hpp"
#include "pressurised_sphere.hpp"

namespace {
using shell_bench::cpu_seconds;
using shell_bench::median;
using shell_bench::NullSink;
using shell_bench::seconds_since;
}  // namespace

int main(int argc, char** argv) {
  const int level = argc > 1 ? std::atoi(argv[1]) : 5;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  auto t0 = std::chrono::steady_clock::now();
  tendril::Model model = tendril::build_model_text(shell_bench::pressurised_sphere(level), "sphere_newton", loader);
  const double t_build = seconds_since(t0);
  tendril::Timers timers;
  tendril::System system(model, timers);
  system.set_time(1.0);
  std::printf("level %d: %d nodes, %d equations; %s\n", level, model.num_nodes(), system.num_equations(),
              tendril::LinearSolver::backend_description().c_str());
  std::printf("model build (mesh, shape tables, parallel split): %.3f s\n", t_build);
  t0 = std::chrono::steady_clock::now();
  system.evaluate(true);
  std::printf("first assembly (sparsity pattern and scatter map): %.3f s\n", seconds_since(t0));
  std::vector<double> dq;
  std::vector<double> elem, elem_cpu, assembly, assembly_cpu, factor, factor_cpu, solve, force;
  for (int r = 0; r < repeats; ++r) {
    NullSink null;
    t0 = std::chrono::steady_clock::now();
    double c0 = cpu_seconds();
    model.bodies()[0].element->evaluate(model.view(), null);
    elem.push_back(seconds_since(t0));
    elem_cpu.push_back(cpu_seconds() - c0);
    t0 = std::chrono::steady_clock::now();
    c0 = cpu_seconds();
    system.evaluate(true);
    assembly.push_back(seconds_since(t0));
    assembly_cpu.push_back(cpu_seconds() - c0);
    const auto res = system.residual();
    t0 = std::chrono::steady_clock::now();
    c0 = cpu_seconds();
    const auto fr = system.factorize(system.tangent());
    factor.push_back(seconds_since(t0));
    factor_cpu.push_back(cpu_seconds() - c0);
    if (!fr.ok) { std::printf("factorization failed: %s\n", fr.message.c_str()); return 1; }
    t0 = std::chrono::steady_clock::now();
    system.solve(res, dq);
    solve.push_back(seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    system.evaluate(false);
    force.push_back(seconds_since(t0));
  }
  const double a = median(assembly), f = median(factor), s = median(solve), g = median(force);
  std::printf("medians of %d repeats (wall s; cpu s in brackets):\n", repeats);
  std::printf("  element evaluation alone (energy, force, tangent): %.4f (%.4f)\n", median(elem), median(elem_cpu));
  std::printf("  assembly, force + tangent (element + scatter):     %.4f (%.4f)\n", a, median(assembly_cpu));
  std::printf("  factorization:                                     %.4f (%.4f)\n", f, median(factor_cpu));
  std::printf("  solve:                                             %.4f\n", s);
  std::printf("  assembly, force only:                              %.4f\n", g);
  std::printf("full Newton iteration: %.4f s (without the factorization: %.4f s); nnz %d\n", a + f + s, a + s,
              system.tangent().nnz());
  std::printf("iteration with a reused factorization (force assembly + solve): %.4f s\n", g + s);
  return 0;
}
