// Two free rings (R = 50 mm, r = 5 mm) thrown against each other at 1 m/s with Kelvin–Voigt
// damping (restitution 0.5), Newmark with its adaptive default: no interpenetration beyond the
// admissible 0.5 r in any accepted state, and the energy balance closes without external work:
// kinetic + internal (bending, stretching and contact elastic) + damping work = the initial
// kinetic energy m v^2 / 2 (m = rho pi r^2 L, L = 64 R sin(pi/32) of the 32 chords), within 1 % of
// it (the run ends at -0.45 %).
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <tendril_test/recording_run.hpp>

namespace {

const char* scene = R"(
bodies:
  - name: a
    element: reissner_beam
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.005}
    mesh: {generator: ring, radius: 0.05, elements: 32}
  - name: b
    element: reissner_beam
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.005}
    mesh: {generator: ring, radius: 0.05, elements: 32, center: [0.112, 0.04, 0], normal: [0.3, 0, 1]}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e8]}, pairs: [filament-filament], damping: {restitution: 0.5}}
integrator: {type: newmark, dt: 1.0e-3, t_end: 0.08, initial: {velocity: [-1, 0, 0], body: b}}
)";

TEST(RingsScene, TwoRingsCollideWithoutInterpenetrationAndTheEnergyBalanceCloses) {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  auto s = tendril::load_scene_text(scene, "rings.yaml", tendril::SceneOptions{}, loader);
  const auto& contact = *s->model.interactions()[0].model;
  const double r = 0.005, R = 0.05;
  const double T0 = 0.5 * 1000 * M_PI * r * r * 64 * R * std::sin(M_PI / 32) * 1.0;  // the 32-chord polygon's length
  double min_gap = INFINITY, worst = 0, T_start = NAN, damping_work = 0;
  int contact_steps = 0;
  tendril::testing::RecordingRun run(s->model, [&](const tendril::Model& m, const tendril::StepInfo& info) {
    const auto records = contact.contacts(m.view());
    contact_steps += !records.empty();
    for (const auto& c : records) min_gap = std::min(min_gap, c.gap);
    double T = NAN, U = NAN;
    for (const auto& [name, v] : info.scalars) {
      if (name == "kinetic") T = v;
      if (name == "internal") U = v;
    }
    for (const auto& [name, v] : contact.quantities(m.view()))
      if (name == "dissipated_damping") damping_work = v;
    if (info.step == 0) T_start = T;
    worst = std::max(worst, std::abs(T + U + damping_work - T0));
  });
  s->integrator->run(run);
  EXPECT_NEAR(T_start, T0, 1e-9 * T0);
  EXPECT_GT(contact_steps, 10);
  EXPECT_GE(min_gap, -0.5 * r);
  EXPECT_GT(damping_work, 0.0);
  EXPECT_LE(worst, 1e-2 * T0);
}

}  // namespace
