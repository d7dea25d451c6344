// A filament pushed against a thin sheet at the paper's growth rates never passes through it.
// The paper's ring grows as l = exp(lambda t) inside its sheet (scenes/paper/ring_in_sheet.yaml:
// lambda = 1/s, r = 0.5 mm, sigma = 20, gamma = 400, epsilon = 1e4); its centre line then
// moves outwards at dR/dt = lambda R_f l, R_f = sigma r = 10 mm, fastest at the template's
// l_end = 3: v = 30 mm/s. Here a straight filament of the paper's material (r = 0.5 mm,
// E_f = 1 GPa) is driven at that speed into a flat sheet of the paper's (h = R/sqrt(gamma) =
// 0.5 mm, E_s = E_f/epsilon = 1e5 Pa) held at its edges, with Newmark's first step of 0.05 s
// carrying the filament 1.5 mm, twice the contact offset
// r + h/2, so a step can jump over the sheet. With the step admissibility (the default) the
// signed gap between the filament's centre line and the sheet's middle surface, minus r + h/2,
// never falls below -max_penetration min(r, h) = -0.25 mm, and the filament stays on its side
// while it pushes the sheet 1.5 mm (three thicknesses) ahead of it in 0.05 s. Measured: the
// first step is refused (1 refusal), the deepest overlap is 0.094 mm (0.19 min(r, h)).
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <tendril_test/recording_run.hpp>

#include "paper_sheet_patch.hpp"

namespace {

constexpr double r = 0.0005, h = 0.0005, v = 1.0 * 0.01 * 3;  // lambda R_f l_end

std::string scene(const std::string& admissibility) {
  return "\nbodies:" + hc_test::paper_sheet_patch_yaml() + R"(  - name: filament
    element: reissner_beam
    mesh: {generator: line, start: [-0.005, 0.0003, 0.0008], end: [0.005, -0.0002, 0.0008], elements: 4}
    material: {E: 1.0e9, nu: 0.3333333333, rho: 1000}
    section: {r: 0.0005}
    boundary:
      - {all: true, fix: [ux, uy, rx, ry, rz]}
      - {all: true, prescribe: {dof: uz, value: {type: linear, value0: 0, slope: -0.03}}}
interactions:
  - {type: hertz_coulomb, pairs: [filament-sheet], damping: {restitution: 0.5}, admissibility: )" +
         admissibility + R"(}
integrator: {type: newmark, dt: 0.05, t_end: 0.05}
)";
}

struct Track {
  double min_signed_gap = INFINITY;  // over the contacts of every accepted state
  double final_signed_gap = NAN;     // of the deepest contact at the end
  double final_z = NAN;              // the filament's height at the end
  int refused = 0;
};

Track run(const std::string& admissibility) {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  auto s = tendril::load_scene_text(scene(admissibility), "push.yaml", tendril::SceneOptions{}, loader);
  const auto& contact = *s->model.interactions()[0].model;
  const int first = s->model.bodies()[1].first_node;
  Track t;
  tendril::testing::RecordingRun rec(s->model, [&](const tendril::Model& m, const tendril::StepInfo&) {
    // A record's normal points from the filament (a) towards the sheet (b): down while the
    // filament is above the sheet. The signed centre distance along z is -n_z d, d = gap + r + h/2.
    double deepest = INFINITY;
    for (const auto& c : contact.contacts(m.view())) {
      const double d = c.gap + r + 0.5 * h;
      deepest = std::min(deepest, -c.normal[2] * d - (r + 0.5 * h));
    }
    t.min_signed_gap = std::min(t.min_signed_gap, deepest);
    t.final_signed_gap = deepest;
    t.final_z = m.state().x[3 * first + 2];
  });
  s->integrator->run(rec);
  t.refused = rec.stats().refused_steps;
  EXPECT_NEAR(s->model.state().t, 0.05, 1e-9);
  return t;
}

TEST(GrowthPush, AFilamentDrivenAtThePapersGrowthSpeedNeverPassesThroughAThinSheet) {
  const Track on = run("{}");
  EXPECT_GT(on.refused, 0);  // the 1.5 mm steps were refused and retried smaller
  EXPECT_GE(on.min_signed_gap, -0.5 * std::min(r, h));
  EXPECT_LT(on.final_signed_gap, 0.0);  // still pressing the sheet at the end
  // Driven 1.5 mm down from 0.8 mm: the sheet's middle surface is pushed ahead, below the filament.
  EXPECT_NEAR(on.final_z, 0.0008 - v * 0.05, 1e-12);
}

}  // namespace
