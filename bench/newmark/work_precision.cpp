// Work-precision study: a flexible pendulum (Reissner beam, pinned at one end, released
// horizontally under gravity) swings through large rotations. Every run is compared with a
// reference run at a much smaller fixed step; the error is the tip position at t_end
// relative to the beam length. Rows: newmark CAA (rho_infinity: 1) at fixed dt (several), newmark
// CAA and generalized-alpha (rho_infinity: 0.9) adaptive (several error tolerances), newmark with gamma = 0.6 (numerically damped), modified Newton,
// and the explicit scheme at its estimated stable step. Output: work_precision.csv.
//
//   bench_newmark_work_precision [output folder] [reference dt]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>

namespace {

const char* kBeam = R"(
bodies:
  - name: pendulum
    element: reissner_beam
    mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 10}
    section: {type: general, EA: 1.0e6, EI1: 10, EI2: 10, GJ: 10, kGA: 1.0e6, rhoA: 1.0, rhoI: 1.0e-4}
    boundary:
      - {nodes: [0], fix: [ux, uy, uz]}
    loads:
      - {all: true, force: [0, -0.981, 0]}
)";
constexpr double t_end = 1.0;

struct Result {
  std::string method;
  std::string setting;
  double tip[3] = {0, 0, 0};
  double wall = 0;
  tendril::RunStats stats;
};

Result run(const std::string& method, const std::string& setting, const std::string& integrator, const std::string& dir) {
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  tendril::SceneOptions options;
  options.output_dir = dir;
  const std::string yaml = std::string(kBeam) + "integrator: {t_end: " + tendril::format_double(t_end) +
                           ", history: false, " + integrator + "}\n";
  auto scene = tendril::load_scene_text(yaml, "pendulum.yaml", options, loader);
  Result r{method, setting};
  const auto start = std::chrono::steady_clock::now();
  r.stats = tendril::run_scene(*scene, loader, false);
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& x = scene->model.state().x;
  const int tip = scene->model.num_nodes() - 1;
  for (int k = 0; k < 3; ++k) r.tip[k] = x[3 * tip + k];
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "work_precision_out";
  const double h_ref = argc > 2 ? std::stod(argv[2]) : 2.5e-5;
  tendril::make_directories(out);
  std::vector<Result> rows;
  auto add = [&](const std::string& m, const std::string& s, const std::string& integrator) {
    rows.push_back(run(m, s, integrator, out + "/run" + std::to_string(rows.size())));
    const Result& r = rows.back();
    std::fprintf(stderr, "%-22s %-16s %8.3f s  steps %7d  rejected %5d  factorizations %7d  tip (%.6f, %.6f)\n", m.c_str(),
                 s.c_str(), r.wall, r.stats.steps, r.stats.rejected_steps, r.stats.factorizations, r.tip[0], r.tip[1]);
  };
  add("reference", "dt=" + tendril::format_double(h_ref),
      "type: newmark, rho_infinity: 1, adaptive: false, tolerance: 1.0e-12, dt: " + tendril::format_double(h_ref));
  for (double dt : {1e-2, 5e-3, 2.5e-3, 1.25e-3, 6.25e-4, 3.125e-4})
    add("newmark_fixed", "dt=" + tendril::format_double(dt), "type: newmark, rho_infinity: 1, adaptive: false, dt: " + tendril::format_double(dt));
  for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    add("newmark_adaptive", "tol=" + tendril::format_double(tol),
        "type: newmark, rho_infinity: 1, dt: 1.0e-3, dt_max: 0.05, error_tolerance: " + tendril::format_double(tol));
    add("newmark_genalpha0.9", "tol=" + tendril::format_double(tol),
        "type: newmark, rho_infinity: 0.9, dt: 1.0e-3, dt_max: 0.05, error_tolerance: " + tendril::format_double(tol));
  }
  for (double tol : {1e-3, 1e-4, 1e-5})
    add("newmark_gamma0.6", "tol=" + tendril::format_double(tol),
        "type: newmark, beta: 0.3025, gamma: 0.6, dt: 1.0e-3, dt_max: 0.05, error_tolerance: " + tendril::format_double(tol));
  for (double dt : {2.5e-3, 6.25e-4})
    add("newmark_modified", "dt=" + tendril::format_double(dt),
        "type: newmark, rho_infinity: 1, newton: modified, max_iterations: 40, adaptive: false, dt: " + tendril::format_double(dt));
  add("explicit", "auto dt", "type: explicit");

  const Result& ref = rows.front();
  std::string csv = "method,setting,tip_error_rel,wall_s,steps,rejected,factorizations,newton_iterations\n";
  std::printf("| method | setting | tip error / L | wall (s) | steps | rejected | factorizations |\n|---|---|---|---|---|---|---|\n");
  for (const Result& r : rows) {
    const double e = std::sqrt(std::pow(r.tip[0] - ref.tip[0], 2) + std::pow(r.tip[1] - ref.tip[1], 2) +
                               std::pow(r.tip[2] - ref.tip[2], 2));
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%.6e,%.4f,%d,%d,%d,%d\n", r.method.c_str(), r.setting.c_str(), e, r.wall,
                  r.stats.steps, r.stats.rejected_steps, r.stats.factorizations, r.stats.newton_iterations);
    csv += line;
    std::printf("| %s | %s | %.2e | %.3f | %d | %d | %d |\n", r.method.c_str(), r.setting.c_str(), e, r.wall, r.stats.steps,
                r.stats.rejected_steps, r.stats.factorizations);
  }
  tendril::write_file_atomic(out + "/work_precision.csv", csv);
  std::fprintf(stderr, "wrote %s/work_precision.csv\n", out.c_str());
  return 0;
}
