// Self contact after buckling: the ring of scenes/shrinking_cavity.yaml (sigma falls from 20,
// the ring buckles into the m = 2 saddle) with hertz_coulomb self contact, shrunk past first
// contact (to t = 0.99, l = 2.08). Without contact the strands first touch at l* = 2.03
// (sigma = 10.4; tests/reissner_beam/ring_in_sphere_test.cpp); here the contacts appear there,
// and the strands never come closer than 2r - 0.5 r (the smallest distance between far-apart
// centreline segments, computed independently of the contact code).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <tendril_test/recording_run.hpp>

#include "../reissner_beam/self_contact.hpp"

namespace {

const char* scene = R"(
bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}                       # filament radius r (m)
    reference: straight                         # the paper's filament: a straight rod closed into a ring
    mesh: {generator: ring, radius: 0.0095001, elements: 128}   # R0 - r, touching the wall
    boundary:                                   # as in default.yaml (128 elements): no node pinned
      - {nodes: [0], fix: [uy, uz, ry]}
      - {nodes: [64], fix: [uy, uz]}
      - {nodes: [32, 96], fix: [ux, uz]}
    loads:                                      # the fading m = 2 imperfection of default.yaml
      - {nodes: [16, 80], force: [0, 0, 1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
      - {nodes: [48, 112], force: [0, 0, -1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}

interactions:
  - type: rigid_cavity
    radius: 0.010                               # R0 (m)
    radius_scale: {type: linear, value0: 1, slope: -0.5}   # R(t) / R0
    wall: {E: 1.0e9}
  - {type: hertz_coulomb, bodies: [filament], material: {E: [1.0e9]}, pairs: [filament-filament]}

integrator:
  type: static
  method: arc_length              # path following in (shape, t): passes the buckling point
  load_rate: finite_difference    # the path is driven by the wall, not by loads
  t_end: 0.99
  arc_length: {initial: 0.004}    # short first arcs through the buckling point
  max_increment: 0.2
  max_steps: 5000
)";

TEST(RingSelfContact, ABuckledRingTouchesItselfAtFirstContactAndDoesNotPassThrough) {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  auto s = tendril::load_scene_text(scene, "ring_self.yaml", tendril::SceneOptions{}, loader);
  const double R0 = 0.010, r = 0.0005, L = 2 * M_PI * 0.0095001;
  auto l_at = [&](double t) { return L / (2 * M_PI * (R0 * (1 - 0.5 * t) - r)); };
  const auto& self = *s->model.interactions()[1].model;
  const int n = s->model.bodies()[0].num_nodes;
  double l_before = 0, l_first = NAN, closest = INFINITY, deepest = 0;
  tendril::testing::RecordingRun run(s->model, [&](const tendril::Model& m, const tendril::StepInfo& info) {
    const auto records = self.contacts(m.view());
    if (records.empty() && std::isnan(l_first)) l_before = l_at(info.time);
    if (!records.empty() && std::isnan(l_first)) l_first = l_at(info.time);
    for (const auto& c : records) deepest = std::min(deepest, c.gap);
    closest = std::min(closest, tendril::testing::far_segment_distance(m.state().x, n));
  });
  s->integrator->run(run);
  EXPECT_GE(s->model.state().t, 0.99);
  EXPECT_LE(l_before, 2.03 * 1.01);
  EXPECT_GE(l_first, 2.03 * 0.99);
  EXPECT_LE(l_first, 2.03 * 1.02);
  EXPECT_GE(deepest, -0.5 * r);
  EXPECT_GE(closest, 2 * r - 0.5 * r);
  EXPECT_LT(closest, 2 * r);  // it did touch
}

}  // namespace
