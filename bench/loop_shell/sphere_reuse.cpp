// Time to solution of the static integrator on the pressurised icosphere shell
// (pressurised_sphere.hpp, the pressure ramped to p_end in load steps), full Newton against
// modified Newton with automatic refresh (tangent: reuse): wall time, steps, Newton
// iterations, factorizations and the time by phase, medians of the repeats.
//   sphere_reuse [level=5] [repeats=3] [p_end=5000] [steps=5] ["more integrator settings"]
// (the last, e.g. "tangent_reuse: {contraction: 0.5}", is added to the reuse run).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril_test/recording_run.hpp>

#include "bench_tools.hpp"
#include "pressurised_sphere.hpp"

namespace {

using shell_bench::median;

struct Result {
  double wall = 0, assembly = 0, factorization = 0, solve = 0, u_mean = 0;
  tendril::RunStats stats;
};

Result run_to(int level, double p_end, int steps, const std::string& tangent, const std::string& extra) {
  std::string yaml = shell_bench::pressurised_sphere(level);
  const std::string constant = "    pressure: 1.0\n";
  yaml.replace(yaml.find(constant), constant.size(),
               "    pressure: {type: linear, slope: " + tendril::format_double(p_end) + "}\n");
  yaml += "integrator: {type: static, method: load, steps: " + std::to_string(steps) +
          ", tolerance: 1e-8, tangent: " + tangent + (extra.empty() ? "" : ", " + extra) + "}\n";
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  auto scene = tendril::load_scene_text(yaml, "sphere_reuse.yaml", {}, loader);
  tendril::testing::RecordingRun run(scene->model, {});
  const auto t0 = std::chrono::steady_clock::now();
  scene->integrator->run(run);
  Result r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.assembly = run.timers().get("assembly");
  r.factorization = run.timers().get("factorization");
  r.solve = run.timers().get("solve");
  r.stats = run.stats();
  const auto& X = scene->model.reference_positions();
  const auto& x = scene->model.state().x;
  const std::size_t nodes = x.size() / 3;
  for (std::size_t a = 0; a < nodes; ++a)
    r.u_mean += (std::hypot(x[3 * a], x[3 * a + 1], x[3 * a + 2]) - std::hypot(X[3 * a], X[3 * a + 1], X[3 * a + 2])) /
                double(nodes);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const int level = argc > 1 ? std::atoi(argv[1]) : 5;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const double p_end = argc > 3 ? std::atof(argv[3]) : 5000.0;
  const int steps = argc > 4 ? std::atoi(argv[4]) : 5;
  const std::string extra = argc > 5 ? argv[5] : "";
  std::printf("# level %d, pressure 0 -> %g in %d load steps, tolerance 1e-8; medians of %d runs (wall s) %s\n",
              level, p_end, steps, repeats, extra.c_str());
  std::printf("%7s %8s %6s %11s %15s %9s %14s %7s %12s\n", "tangent", "time", "steps", "iterations", "factorizations",
              "assembly", "factorization", "solve", "mean u / R");
  for (const char* tangent : {"full", "reuse"}) {
    std::vector<double> wall, assembly, factorization, solve;
    Result last;
    for (int r = 0; r < repeats; ++r) {
      last = run_to(level, p_end, steps, tangent, std::string(tangent) == "reuse" ? extra : "");
      wall.push_back(last.wall);
      assembly.push_back(last.assembly);
      factorization.push_back(last.factorization);
      solve.push_back(last.solve);
    }
    std::printf("%7s %8.2f %6d %11d %15d %9.2f %14.2f %7.2f %12.6e\n", tangent, median(wall), last.stats.steps,
                last.stats.newton_iterations, last.stats.factorizations, median(assembly), median(factorization),
                median(solve), last.u_mean);
    std::fflush(stdout);
  }
  return 0;
}
