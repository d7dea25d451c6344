// The integrators' step admissibility in runs. A short, tilted filament (r = 10 mm) thrown at
// 2 m/s onto a fixed, thin sheet (h = 2 mm), the first step (dt 0.1 s) long enough to carry all
// of it through the sheet: with the check every accepted state keeps the signed gap of its
// lower end, z - r - h/2, above -max_penetration min(r, h) (the check's own bound) and it stays
// on its side; without the check the first step lands all of it beyond the sheet. A deep starting overlap (1.5 r of 2 r) is pushed apart
// with no energy appearing from nowhere: kinetic + contact never exceeds the starting contact
// energy (2/5) k delta0^(5/2), the closed form of the Hertz spring.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <tendril_test/recording_run.hpp>

#include "deep_barrier_law.hpp"

namespace {

struct Scene {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  std::unique_ptr<tendril::LoadedScene> scene;
  explicit Scene(const std::string& yaml) { scene = tendril::load_scene_text(yaml, "test.yaml", tendril::SceneOptions{}, loader); }
};

const double r = 0.01, h = 0.002;

std::string throw_scene(const std::string& admissibility) {
  return R"(
bodies:
  - name: sheet
    element: loop_shell
    mesh: {generator: rectangle, size: [0.4, 0.4], elements: [4, 4], ghost_layers: 1, origin: [-0.2, -0.2, 0]}
    material: {E: 1.0e9, nu: 0.3, density: 1000}
    thickness: 0.002
    edges: none
    boundary:
      - {all: true, fix: all}
  - name: filament
    element: reissner_beam
    mesh: {generator: line, start: [-0.07, 0.013, 0.05], end: [0.07, 0.031, 0.12], elements: 4}
    material: {E: 1.0e9, nu: 0.3, rho: 1000}
    section: {r: 0.01}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e9]}, pairs: {filament_filament: false, sheet_sheet: false}, admissibility: )" +
         admissibility + R"(}
integrator: {type: newmark, dt: 0.1, t_end: 0.12, initial: {velocity: [0, 0, -2], body: filament}}
)";
}

struct Track {
  double min_gap = INFINITY, final_z = NAN;
  double T0 = NAN, max_balance = 0;  // kinetic energy at the start; largest T + U + damping - external work
};

Track run_throw(const std::string& admissibility, tendril::RunStats* stats = nullptr) {
  Scene s(throw_scene(admissibility));
  const int first = s.scene->model.bodies()[1].first_node, n = s.scene->model.bodies()[1].num_nodes;
  Track t;
  tendril::testing::RecordingRun run(s.scene->model, [&](const tendril::Model& m, const tendril::StepInfo& info) {
    double z = INFINITY;
    for (int k = first; k < first + n; ++k) z = std::min(z, m.state().x[3 * k + 2]);
    t.min_gap = std::min(t.min_gap, z - r - 0.5 * h);
    t.final_z = z;
    for (const auto& [name, v] : info.scalars) {
      if (name == "kinetic" && info.step == 0) t.T0 = v;
      if (name == "balance") t.max_balance = std::max(t.max_balance, v);
    }
  });
  s.scene->integrator->run(run);
  if (stats) *stats = run.stats();
  return t;
}

TEST(StepAdmissibilityScene, AThrownFilamentNeverPassesThroughAThinSheet) {
  tendril::RunStats stats;
  const Track on = run_throw("{}", &stats);
  EXPECT_GE(on.min_gap, -0.5 * std::min(r, h) - 1e-12);
  EXPECT_GT(on.final_z, 0.0);  // on its own side of the sheet
  EXPECT_GT(stats.refused_steps, 0);
  // Rigid translation of the filament: T0 = m v^2 / 2 with m = rho pi r^2 L; the impact (no
  // damping in the scene) creates no energy.
  const double L = std::sqrt(0.14 * 0.14 + 0.018 * 0.018 + 0.07 * 0.07);
  const double T0 = 0.5 * 1000 * M_PI * r * r * L * 4.0;
  EXPECT_NEAR(on.T0, T0, 1e-9 * T0);
  EXPECT_LE(on.max_balance, T0 * (1 + 1e-3));
  const Track off = run_throw("{check: false}");
  EXPECT_LT(off.final_z, -r);  // the first step (dt 0.1) put it all below the sheet
  EXPECT_LT(off.min_gap, -(r + h));
}

// Two crossed beams, the upper one starting at height 0.5 r above the lower one's axis (overlap
// 1.5 r, three times what a step may reach, on the deep barrier), free to move up; the lower one fixed.
std::string overlap_scene(const std::string& integrator) {
  return R"(
bodies:
  - name: lower
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0, 0]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: all}
  - name: upper
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0, -0.5, 0.025], [0, 0.5, 0.025]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: [ux, uy, rx, ry, rz]}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}, pairs: {sheet_sheet: false}}
integrator: )" + integrator + "\n";
}

TEST(StepAdmissibilityScene, ADeepStartingOverlapIsPushedApartWithoutBlowUp) {
  const double E = 1.0e7, nu = 0.3, rb = 0.05, delta0 = 2 * rb - 0.025;
  const double k = 4.0 / 3.0 * E / (2 * (1 - nu * nu)) * std::sqrt(rb);
  // Hertz's energy and, this deep, the deep barrier's (from overlap rb/2 on).
  const double U0 = hc_test::DeepLaw{k, 2 * rb, 0.5 * rb}.energy(delta0);
  // Energy tolerance per run: fixed small steps conserve it to 1e-3; the adaptive default's
  // local-error control lets this violent start gain 2.3 % (1.5 % with Hertz's law alone: the
  // barrier, stiffer and stiffening, is where the trapezoidal rule's gain on a stiffening spring
  // comes from).
  const std::pair<const char*, double> runs[] = {{"{type: newmark, dt: 1.0e-4, t_end: 0.05, adaptive: false}", 1e-3},
                                                 {"{type: newmark, dt: 1.0e-3, t_end: 0.05}", 3e-2},
                                                 {"{type: explicit, dt: 1.0e-5, t_end: 0.01}", 1e-3}};
  for (const auto& [integrator, tolerance] : runs) {
    Scene s(overlap_scene(integrator));
    const auto& contact = *s.scene->model.interactions()[0].model;
    double U_start = NAN, worst = 0, gap_end = NAN;
    tendril::testing::RecordingRun run(s.scene->model, [&](const tendril::Model& m, const tendril::StepInfo& info) {
      double T = NAN, U = 0;
      for (const auto& [name, v] : info.scalars) if (name == "kinetic") T = v;
      for (const auto& [name, v] : contact.quantities(m.view())) if (name == "contact_energy") U = v;
      if (info.step == 0) U_start = U;
      worst = std::max(worst, T + U);
      gap_end = m.state().x[3 * 2 + 2] - 2 * rb;
    });
    s.scene->integrator->run(run);
    EXPECT_NEAR(U_start, U0, 1e-9 * U0) << integrator;
    EXPECT_LE(worst, U0 * (1 + tolerance)) << integrator;  // no energy from nowhere
    EXPECT_GT(gap_end, 0.0) << integrator;            // separated
  }
}

}  // namespace
