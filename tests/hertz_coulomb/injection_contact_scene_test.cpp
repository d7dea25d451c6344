// hertz_coulomb follows a filament that inserts nodes as it grows (reissner_beam `injection:`):
// a stuck contact on the injection element keeps its friction spring when that element is
// split, because the history moves to the piece the contact point lies on
// (HertzCoulomb::on_layout_change). A rod lies across a fixed bar, pressed into it by an overlap,
// and is pulled sideways by less than it takes to slip: the stick force is then the stretch of
// the spring, and after the split it is the same force (dropping the anchor would give zero).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril/system.hpp>
#include <tendril/timers.hpp>

namespace {

// Bar along y at x = 0.015 (fixed); rod along x from the site x = 0 with elements of h = 0.02,
// 1e-5 deep in the bar (capsule radii 0.005). The injection element [0, 1] has the contact near
// its far end; it reaches 2h at t = 1/3 (l = 1 + t, L = 0.06 l - 0.04), where the new node goes
// to x = 0.02 (L - h)/L < 0.015: the contact lies on the far piece [n, 1].
std::string scene(double mu) {
  return R"(
bodies:
  - name: bar
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0.015, -0.05, 0], [0.015, 0.05, 0]], cells: [[0, 1]]}
    material: {E: 1.0e9}
    section: {r: 0.005}
    boundary:
      - {all: true, fix: all}
  - name: rod
    element: reissner_beam
    mesh: {generator: line, start: [0, 0, 0.00999], end: [0.06, 0, 0.00999], elements: 3}
    material: {E: 1.0e9}
    section: {r: 0.005}
    reference: straight
    growth: {type: linear, value0: 1, slope: 1}
    injection: {node: 0, sides: one}
    boundary:
      - {all: true, fix: all}
interactions:
  - {type: hertz_coulomb, pairs: [filament-filament], friction: {mu_s: )" + std::to_string(mu) + R"(}}
integrator: {type: static, t_end: 1, steps: 1}
)";
}

struct Contact {
  int primitive_b = -1;
  double force[3] = {0, 0, 0}, normal_force = 0;
  bool slipping = true;
};

Contact the_contact(const tendril::Model& m) {
  const auto& model = dynamic_cast<const tendril::ContactModel&>(*m.interactions().at(0).model);
  const auto records = model.contacts(m.view());
  EXPECT_EQ(records.size(), 1u);
  Contact c;
  if (records.empty()) return c;
  c.primitive_b = records[0].primitive_b;
  for (int k = 0; k < 3; ++k) c.force[k] = records[0].tangential_force[k];
  c.normal_force = records[0].normal_force;
  c.slipping = records[0].slipping;
  return c;
}

TEST(HertzCoulombInjection, AStuckContactKeepsItsSpringWhenItsElementIsSplit) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  auto s = tendril::load_scene_text(scene(0.5), "injection contact", tendril::SceneOptions{}, loader);
  tendril::Model& m = s->model;
  tendril::Timers timers;
  tendril::System sys(m, timers);
  sys.set_time(0.0);
  // Step 1 at the start: the contact appears, stuck where it is (no stretch).
  sys.begin_step();
  sys.evaluate(false);
  sys.accept_step();
  // Step 2: the rod moves 1e-7 along y (far below the slip distance at mu = 0.5): a stick force.
  sys.begin_step();
  const int rod = m.bodies().at(1).first_node;
  for (int n = rod; n < m.num_nodes(); ++n) m.state().x[3 * n + 1] += 1e-7;
  sys.evaluate(false);
  sys.accept_step();
  const Contact before = the_contact(m);
  ASSERT_FALSE(before.slipping);
  ASSERT_GT(std::abs(before.force[1]), 0.0);
  EXPECT_LT(std::abs(before.force[1]), 0.5 * before.normal_force);
  EXPECT_EQ(before.primitive_b, 1);  // the rod's first capsule, [0, 1] (the bar's is 0)

  // The split: [0, 1] becomes [0, n] (capsule 1) and [n, 1] (capsule 2), where the contact is.
  sys.set_time(0.4);
  ASSERT_TRUE(sys.remesh());
  EXPECT_EQ(m.num_nodes(), 2 + 4 + 1);
  sys.begin_step();
  sys.evaluate(false);
  const Contact after = the_contact(m);
  EXPECT_EQ(after.primitive_b, 2);
  EXPECT_FALSE(after.slipping);
  EXPECT_NEAR(after.normal_force, before.normal_force, 1e-9 * before.normal_force);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(after.force[k], before.force[k], 1e-9 * std::abs(before.force[1])) << k;
}

TEST(HertzCoulombInjection, IsAcceptedWithInjectionAndFollowsWithoutFriction) {
  // mu = 0 keeps no anchors: only the capsules are rebuilt, and the contact is found again.
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  auto s = tendril::load_scene_text(scene(0.0), "injection contact", tendril::SceneOptions{}, loader);
  tendril::Model& m = s->model;
  tendril::Timers timers;
  tendril::System sys(m, timers);
  sys.begin_step();
  sys.evaluate(false);
  sys.accept_step();
  const Contact before = the_contact(m);
  sys.set_time(0.4);
  ASSERT_TRUE(sys.remesh());
  sys.begin_step();
  sys.evaluate(false);
  const Contact after = the_contact(m);
  EXPECT_EQ(before.primitive_b, 1);
  EXPECT_EQ(after.primitive_b, 2);
  EXPECT_NEAR(after.normal_force, before.normal_force, 1e-9 * before.normal_force);
}

}  // namespace
