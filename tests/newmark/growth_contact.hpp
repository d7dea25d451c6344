#pragma once
// The default scene's ring (128 elements, reference: straight) growing as l = e^{2t} in a
// rigid sphere, run to its first self-contact: the l at which two far-apart centreline
// segments come within 2r (linear between the accepted steps around it), with the run's
// counters. Shared by the growth test and bench/price_list.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril_test/recording_run.hpp>

#include "../reissner_beam/self_contact.hpp"

namespace tendril::growth {

constexpr double kRadius = 5e-4, kCavity = 0.010, kRate = 2.0;

// `integrator` is the integrator block's inside (without braces); `elements` the ring's.
inline std::string ring_scene(const std::string& integrator, int elements = 128) {
  // The default scene's boundary rows are node numbers for 128 elements; scale them.
  auto node = [&](int k) { return std::to_string(k * elements / 128); };
  return R"(
bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333, rho: 1000}
    section: {r: 0.0005}
    reference: straight
    growth: {type: exponential, rate: 2}
    mesh: {generator: ring, radius: 0.0095001, elements: )" + std::to_string(elements) + R"(}
    boundary:
      - {nodes: [0], fix: [uy, uz, ry]}
      - {nodes: [)" + node(64) + R"(], fix: [uy, uz]}
      - {nodes: [)" + node(32) + ", " + node(96) + R"(], fix: [ux, uz]}
    loads:
      - {nodes: [)" + node(16) + ", " + node(80) + R"(], force: [0, 0, 1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
      - {nodes: [)" + node(48) + ", " + node(112) + R"(], force: [0, 0, -1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
interactions:
  - {type: rigid_cavity, radius: 0.010, wall: {E: 1.0e9}}
integrator: {)" + integrator + R"(}
)";
}

// The static path of the default scene and the dynamic run the growth issue measured.
inline const char* kStatic =
    "type: static, method: arc_length, load_rate: finite_difference, t_end: 0.4, arc_length: {initial: 0.004}, "
    "max_increment: 0.2, max_steps: 5000";
inline std::string newmark(const std::string& extra = "") {
  return "type: newmark, t_end: 0.4, dt: 1.0e-4, damping: {ratio: 0.1}, max_steps: 200000, checkpoint: false" +
         (extra.empty() ? std::string() : ", " + extra);
}

struct Contact {
  double l = 0;  // l at first self-contact (0: none before t_end)
  RunStats stats;
  double wall = 0;  // s
  std::vector<StepInfo> steps;
};

inline Contact first_contact(const std::string& integrator, int elements = 128, const char* step_log = nullptr) {
  Registry registry;
  PluginLoader loader(registry);
  auto scene = load_scene_text(ring_scene(integrator, elements), "growth.yaml", SceneOptions{}, loader);
  double last_l = 1, last_d = 1e300, l_star = 0;
  std::unique_ptr<testing::RecordingRun> run;
  std::FILE* log = step_log ? std::fopen(step_log, "w") : nullptr;
  if (log) std::fprintf(log, "step,t,dt,iterations,error_estimate,factorizations,rejected\n");
  run = std::make_unique<testing::RecordingRun>(scene->model, [&](const Model& m, const StepInfo& info) {
    const double l = std::exp(kRate * m.state().t), d = testing::far_segment_distance(m.state().x, elements);
    if (log) {
      double err = 0;
      for (const auto& [k, v] : info.scalars)
        if (k == "error_estimate") err = v;
      std::fprintf(log, "%d,%.9g,%.6g,%d,%.6g,%d,%d\n", info.step, m.state().t, info.dt, info.newton_iterations, err,
                   run->stats().factorizations, run->stats().rejected_steps);
    }
    if (d < 2 * kRadius && l_star == 0) {
      l_star = last_l + (last_d - 2 * kRadius) / (last_d - d) * (l - last_l);
      run->stop_after = 0;
    }
    last_l = l, last_d = d;
  });
  const auto start = std::chrono::steady_clock::now();
  scene->integrator->run(*run);
  Contact c;
  c.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.l = l_star;
  c.stats = run->stats();
  c.steps = run->steps;
  if (log) {
    for (const auto& line : run->log_lines) std::fprintf(log, "# %s\n", line.c_str());
    std::fclose(log);
  }
  return c;
}

}  // namespace tendril::growth
