// Speed of the shell's element evaluation and of the kernel's assembly on the pressurised
// icosphere, by level: medians of several repeats of
//   - element evaluation alone (energy, force, tangent into a sink that drops the blocks),
//     on one thread (CPU time) and on two (wall time);
//   - assembly through the kernel (element + scatter into the sparse tangent) on two threads
//     (wall time), and on one (CPU time; less the element's: the kernel's share).
//   loop_shell_assembly_speed [repeats=7] [levels...=3 4 5 6]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include <omp.h>

#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril/system.hpp>

#include "bench_tools.hpp"
#include "pressurised_sphere.hpp"

namespace {
using shell_bench::median;
using shell_bench::NullSink;
double wall() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double thread_cpu() { return shell_bench::cpu_seconds(CLOCK_THREAD_CPUTIME_ID); }
}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 7;
  std::vector<int> levels;
  for (int i = 2; i < argc; ++i) levels.push_back(std::atoi(argv[i]));
  if (levels.empty()) levels = {3, 4, 5, 6};
  std::printf("# medians of %d repeats, seconds; elem: element alone, asm: assembly through the kernel "
              "(element + scatter into the sparse tangent); 1t: one thread, CPU time; 2t: two threads, wall "
              "time; kernel_1t = asm_1t - elem_1t\n", repeats);
  std::printf("%6s %9s %10s %12s %12s %12s %12s %12s %14s\n", "level", "elements", "equations", "elem_1t",
              "elem_2t", "asm_1t", "asm_2t", "kernel_1t", "us/element_1t");
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  for (int level : levels) {
    tendril::Model model = tendril::build_model_text(shell_bench::pressurised_sphere(level), "assembly_speed", loader);
    tendril::Timers timers;
    tendril::System system(model, timers);
    system.set_time(1.0);
    system.evaluate(true);  // builds the sparsity pattern and scatter map
    auto& element = *model.bodies()[0].element;
    const int elements = element.couplings().size();
    std::vector<double> e1, e2, a1, a2;
    for (int r = 0; r < repeats; ++r) {
      NullSink null;
      omp_set_num_threads(1);
      double c0 = thread_cpu();
      element.evaluate(model.view(), null);
      e1.push_back(thread_cpu() - c0);
      omp_set_num_threads(2);
      double t0 = wall();
      element.evaluate(model.view(), null);
      e2.push_back(wall() - t0);
      t0 = wall();
      system.evaluate(true);
      a2.push_back(wall() - t0);
      omp_set_num_threads(1);
      c0 = thread_cpu();
      system.evaluate(true);
      a1.push_back(thread_cpu() - c0);
      omp_set_num_threads(2);
    }
    std::printf("%6d %9d %10d %12.4f %12.4f %12.4f %12.4f %12.4f %14.2f\n", level, elements, system.num_equations(),
                median(e1), median(e2), median(a1), median(a2), median(a1) - median(e1), 1e6 * median(e1) / elements);
    std::fflush(stdout);
  }
  return 0;
}
