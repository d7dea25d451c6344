// The contact search's skin adapts to the motion. A filament pressed lightly onto a sheet is
// dragged along it at 0.1 m/s in steps of 1 ms: 0.1 mm per step, where the default skin
// (half of min(r, h/2) = 0.125 mm) covers 0.0625 mm per coordinate. With a fixed skin
// (skin_max = skin) every step leaves it and is redone with a swept search; with the adaptive
// default only the first is, after which the skin is 4 x 0.1 mm. The two runs follow the same
// trajectory (the candidates differ, the contacts do not). With adaptive steps the skin also
// covers a step longer than the last.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <tendril_test/recording_run.hpp>

#include "paper_sheet_patch.hpp"

namespace {

const std::string steady = "{type: linear, value0: 0, slope: 0.1}";

std::string scene(const std::string& skin, const std::string& steps, const std::string& motion) {
  return "\nbodies:" + hc_test::paper_sheet_patch_yaml() + R"(  - name: filament
    element: reissner_beam
    mesh: {generator: line, start: [-0.004, 0.0003, 0.00073], end: [0.004, -0.0002, 0.00073], elements: 4}
    material: {E: 1.0e9, nu: 0.3333333333, rho: 1000}
    section: {r: 0.0005}
    boundary:
      - {all: true, fix: [uy, uz, rx, ry, rz]}
      - {all: true, prescribe: {dof: ux, value: )" + motion + R"(}}
interactions:
  - {type: hertz_coulomb, pairs: [filament-sheet], damping: {restitution: 0.5})" +
         skin + R"(}
integrator: {type: newmark, )" + steps + R"(, t_end: 0.02}
)";
}

struct Outcome {
  tendril::RunStats stats;
  std::vector<double> x;
  double contacts = 0, skin = 0;
  std::vector<double> dt;  // of the accepted steps
};

Outcome run(const std::string& skin, const std::string& steps = "dt: 0.001, dt_max: 0.001",
            const std::string& motion = steady) {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  auto s = tendril::load_scene_text(scene(skin, steps, motion), "drag.yaml", tendril::SceneOptions{}, loader);
  const auto& contact = *s->model.interactions()[0].model;
  Outcome o;
  tendril::testing::RecordingRun rec(s->model, [&](const tendril::Model& m, const tendril::StepInfo& info) {
    o.dt.push_back(info.dt);
    for (const auto& [k, v] : contact.quantities(m.view())) {
      if (k == "contacts_filament_sheet") o.contacts = std::max(o.contacts, v);
      if (k == "contact_skin") o.skin = v;
    }
  });
  s->integrator->run(rec);
  EXPECT_NEAR(s->model.state().t, 0.02, 1e-12);
  o.stats = rec.stats();
  o.x = s->model.state().x;
  return o;
}

TEST(AdaptiveSkin, AFastSlideLeavesTheSkinOnceNotAtEveryStep) {
  const Outcome fixed = run(", skin: 0.000125, skin_max: 0.000125");
  const Outcome adaptive = run("");
  ASSERT_GE(fixed.stats.steps, 20);
  EXPECT_GT(fixed.contacts, 0);  // it slides in contact, not above the sheet
  EXPECT_GE(fixed.stats.search_redos, fixed.stats.steps - 1);
  EXPECT_LE(adaptive.stats.search_redos, 1);
  EXPECT_EQ(adaptive.stats.steps, fixed.stats.steps);
  // Four times the last step's travel at 0.1 m/s (per coordinate, of the fastest vertex): that
  // step, stretched to t_end, is 1.066 ms, and the skin is sized for it.
  ASSERT_GT(adaptive.dt.back(), 1.05e-3);
  EXPECT_NEAR(adaptive.skin, 4 * 0.1 * adaptive.dt.back(), 1e-9);
  EXPECT_NEAR(fixed.skin, 0.000125, 1e-15);
  ASSERT_EQ(adaptive.x.size(), fixed.x.size());
  double diff = 0;
  for (std::size_t i = 0; i < fixed.x.size(); ++i) diff = std::max(diff, std::abs(adaptive.x[i] - fixed.x[i]));
  EXPECT_LT(diff, 1e-9);  // m: the same trajectory to well below Newton's tolerance
}

// The slide speeding up, ux = 2 mm (exp(50 t) - 1) (0.1 m/s at the start, 0.27 at the end), in
// adaptive steps from 0.1 ms: the controller doubles the step while the error stays small, so a
// step travels more than twice as far as the last. The skin, sized from the last step's speed
// over the coming step (StepContext::dt), covers that; sized from the last step's travel alone
// (4 x, a step staying within half of it) it did not, and steps past the base skin's reach left
// it (2 steps were redone).
TEST(AdaptiveSkin, AStepTwiceAsLongAsTheLastStaysInsideTheSkin) {
  const Outcome o = run("", "dt: 0.0001, dt_max: 0.0016", "{type: exponential, amplitude: 0.002, rate: 50, offset: -0.002}");
  int doubled = 0;  // steps twice as long as the one before, travelling beyond the base skin's reach
  for (std::size_t k = 1; k < o.dt.size(); ++k)
    if (o.dt[k] > 1.99 * o.dt[k - 1] && 0.1 * o.dt[k] > 0.5 * 0.000125) ++doubled;
  ASSERT_GE(doubled, 1);
  EXPECT_GT(o.contacts, 0);
  EXPECT_EQ(o.stats.search_redos, 0);
}

}  // namespace
