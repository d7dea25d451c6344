// The energy balance with friction and damping in contact between rings: a ring b (R = 50 mm,
// r = 5 mm, 32 elements) standing upright on the tube of a fixed ring a (R_a = 200 mm, 128
// elements), pressed onto it by its weight, launched rolling along a's tube at v = 0.5 m/s
// with the matching spin v / (R + r) of its outer surface. hertz_coulomb with friction
// (mu_s = 0.5) and Kelvin–Voigt damping (restitution 0.5) under constant average acceleration
// (rho_infinity = 1: no numerical dissipation) at fixed steps. Checked, with E0 the starting
// kinetic energy and W_ext the work of the weight:
//   kinetic + internal + W_friction + W_damping - W_ext = E0
// within the integrator's error. CAA's energy identity is exact for the trapezoidal work of
// each force over a step; the counters are the return mapping's mu_d F_n x slip and the
// dashpot's power by the trapezoid, which differ from it by O(h) at each stick–slip transition
// (the friction force jumps within the step) and O(h^2) elsewhere: the defect must fall at
// least linearly with the step (halving h takes it below 0.6 of what it was) and stay below
// 2e-3 E0 at h = 1.25e-4 s (measured 6.1e-4 E0 there and 2.9e-4 E0 at h/2; 9.0e-4 and 3.6e-4 with
// the single-point capsule law). Rolling is no
// slip: b is a polygon of 32 chords, and it slips only while a vertex rolls over (every 20 ms,
// the contact moving to the next chord, a small impact after which b bounces: it touches in
// about half the steps), in 26, 19 and 16 % of the contact steps at h, h/2, h/4, where counting
// the centre lines' motion as slip would slip in all of them. So the friction work converges to that of those episodes, not to zero: at h = 2.5e-4 ...
// 1.56e-5 s, 1.53, 0.70, 0.47, 0.30, 0.27 x 1e-3 E0 (8.5, 3.9, 2.6, 1.7, 1.5 x 1e-6 J), and
// 1.9, 0.83, 0.38, 0.24, 0.23 x 1e-3 E0 with the single-point capsule law before the blended one
// (capsule_pair.hpp). Checked: the successive differences shrink (h, h/2, h/4), the slipping
// steps stay below a third of the contact steps, the work below 1e-3 E0. Counting the centre lines'
// relative motion as slip, as the contact did before the sections' surface points, slipped
// throughout and left a defect that hardly fell with h: 4.1e-3 E0 at 2.5e-4 s and 3.7e-3 E0 at
// 1.25e-4 s. No pair overlaps by more than the admissible 0.5 r.
//
// Self contact after buckling: an overcurved ring (natural curvature 3/R, R = 50 mm, r = 2 mm,
// 48 elements, reference: straight), whose flat circle is unstable, given a fading m = 2 kick;
// it buckles out of its plane and folds onto itself (first contact near t = 0.237 s), slowed by
// mass-proportional damping (a0 = 3000/s: the integrator's work_damping) so the strands meet
// gently, and comes to rest stuck in self contact. The same balance, now with the Rayleigh work,
// at h = 2e-4 and 1e-4 s: the defect stays below 1e-3 E0 at h and falls at least linearly
// (measured 2.8e-4 and 1.5e-5 E0), with friction and dashpot work both done (1.7e-4 and
// 3.0e-4 E0 at h).
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <tendril/format.hpp>
#include <tendril_test/recording_run.hpp>

namespace {

using tendril::format_double;

constexpr double rho = 1000, r = 0.005, R = 0.05, g = 9.81, v = 0.5;
constexpr int N = 32;

std::string scene(double dt) {
  const double L = 2 * N * R * std::sin(M_PI / N), m = rho * M_PI * r * r * L;
  const double cz = R + 2 * r - 1e-5, omega = -v / (R + r);
  return R"(
bodies:
  - name: a
    element: reissner_beam
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.005}
    mesh: {generator: ring, radius: 0.2, elements: 128, center: [-0.2, 0, 0]}
    boundary:
      - {all: true, fix: [ux, uy, uz, rx, ry, rz]}
  - name: b
    element: reissner_beam
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.005}
    mesh: {generator: ring, radius: 0.05, elements: 32, center: [0, 0, )" + format_double(cz) + R"(], normal: [1, 0, 0]}
    loads:
      - {all: true, force: [0, 0, )" + format_double(-m * g / N) + R"(]}
interactions:
  - {type: hertz_coulomb, pairs: [filament-filament], friction: {mu_s: 0.5}, damping: {restitution: 0.5}}
integrator: {type: newmark, dt: )" + format_double(dt) + R"(, adaptive: false, rho_infinity: 1, t_end: 0.05,
             initial: {velocity: [0, )" + format_double(v) + ", 0], angular_velocity: [" + format_double(omega) +
         R"(, 0, 0], center: [0, 0, )" + format_double(cz) + R"(], body: b}}
)";
}

struct Balance {
  double E0 = NAN, worst = 0, friction = 0, damping = 0, min_gap = INFINITY, kinetic = NAN;
  int contact_steps = 0, final_contacts = 0, slip_steps = 0;
};

double scalar(const tendril::StepInfo& info, const char* name) {
  for (const auto& [n, v] : info.scalars)
    if (n == name) return v;
  return NAN;
}

Balance run(const std::string& yaml, double t_end) {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  auto s = tendril::load_scene_text(yaml, "balance.yaml", tendril::SceneOptions{}, loader);
  const auto& contact = *s->model.interactions()[0].model;
  Balance b;
  tendril::testing::RecordingRun rec(s->model, [&](const tendril::Model& m, const tendril::StepInfo& info) {
    const auto records = contact.contacts(m.view());
    b.contact_steps += !records.empty();
    b.final_contacts = int(records.size());
    b.kinetic = scalar(info, "kinetic");
    for (const auto& c : records) b.min_gap = std::min(b.min_gap, c.gap);
    for (const auto& [name, value] : contact.quantities(m.view())) {
      if (name == "dissipated_friction") b.friction = value;
      if (name == "dissipated_damping") b.damping = value;
      if (name == "slip") b.slip_steps += value > 0;
    }
    const double total = scalar(info, "balance") + b.friction + b.damping;  // balance: T + U + W_damp - W_ext
    if (info.step == 0) b.E0 = total;
    b.worst = std::max(b.worst, std::abs(total - b.E0));
  });
  s->integrator->run(rec);
  EXPECT_NEAR(s->model.state().t, t_end, 1e-9);
  return b;
}

TEST(EnergyBalance, ARingRollingOnARingUnderItsWeightClosesTheBalanceWithFrictionAndDamping) {
  const Balance coarse = run(scene(1.25e-4), 0.05), fine = run(scene(6.25e-5), 0.05), finer = run(scene(3.125e-5), 0.05);
  const double m = rho * M_PI * r * r * 2 * N * R * std::sin(M_PI / N);
  const double E0 = 0.5 * m * v * v + 0.5 * m * R * R * std::pow(v / (R + r), 2);  // hoop: I = m R^2
  EXPECT_NEAR(fine.E0, E0, 1e-2 * E0);  // the 32-chord polygon's inertia against the hoop's
  EXPECT_GT(fine.contact_steps, 100);
  EXPECT_GT(fine.damping, 1e-3 * E0);  // the contact did work through both dissipations
  EXPECT_GT(fine.friction, 0.0);
  EXPECT_LT(coarse.worst, 2e-3 * coarse.E0);
  EXPECT_LT(fine.worst, 0.6 * coarse.worst);
  EXPECT_LT(fine.friction, 1e-3 * fine.E0);
  EXPECT_LT(std::abs(finer.friction - fine.friction), std::abs(fine.friction - coarse.friction));
  for (const Balance* b : {&coarse, &fine, &finer}) EXPECT_LT(3 * b->slip_steps, b->contact_steps);
  EXPECT_GE(std::min(coarse.min_gap, fine.min_gap), -0.5 * r);
}

std::string folding_ring(double dt) {
  return R"(
bodies:
  - name: ring
    element: reissner_beam
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.002}
    reference: straight
    natural_curvature: 60
    mesh: {generator: ring, radius: 0.05, elements: 48}
    loads:
      - {nodes: [12, 36], force: [0, 0, 1.0e-3], scale: {type: exponential, amplitude: 1, rate: -200}}
      - {nodes: [0, 24], force: [0, 0, -1.0e-3], scale: {type: exponential, amplitude: 1, rate: -200}}
interactions:
  - {type: hertz_coulomb, pairs: [filament-filament], friction: {mu_s: 0.3}, damping: {restitution: 0.5}}
integrator: {type: newmark, dt: )" + format_double(dt) + R"(, adaptive: false, rho_infinity: 1, t_end: 0.26, damping: {mass: 3000}}
)";
}

TEST(EnergyBalance, AnOvercurvedRingFoldedIntoSelfContactClosesTheBalanceWithFrictionAndDamping) {
  const Balance coarse = run(folding_ring(2e-4), 0.26), fine = run(folding_ring(1e-4), 0.26);
  // E0: the bending energy of the flat ring, EI/2 (3/R - 1/R)^2 2 pi R = 4 pi EI / R (the
  // 48-chord polygon: within 1 %).
  const double EI = 1.0e8 * M_PI * std::pow(0.002, 4) / 4, E0 = 4 * M_PI * EI / 0.05;
  EXPECT_NEAR(coarse.E0, E0, 1e-2 * E0);
  for (const Balance* b : {&coarse, &fine}) {
    EXPECT_GT(b->contact_steps, 100);
    EXPECT_GE(b->final_contacts, 4);         // at rest in self contact
    EXPECT_LT(b->kinetic, 1e-6 * b->E0);
    EXPECT_GT(b->friction, 0.0);
    EXPECT_GT(b->damping, 0.0);
    EXPECT_GE(b->min_gap, -0.5 * 0.002);
  }
  EXPECT_LT(coarse.worst, 1e-3 * coarse.E0);
  EXPECT_LT(fine.worst, 0.6 * coarse.worst);
}

}  // namespace
