// Growth by injection (docs/reissner-beam.md): a beam body whose whole growth enters at one
// node, with elements of a fixed size inserted between steps through the kernel's layout
// change (System::remesh). Through scene runs: the total reference length follows the growth
// law and every element stays between h and 2h; a free ring stays the circle that stores
// pi EI / (l R0); the energy is continuous across an insertion (exactly for the parts of a
// uniformly strained segment, derived below); a ring growing by injection in a rigid sphere
// first touches itself at the l* of uniform growth; bad input is refused.
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <tendril/error.hpp>
#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril_test/recording_run.hpp>

#include "reissner_beam_element.hpp"
#include "self_contact.hpp"

namespace {

using tendril::beam::ReissnerBeamElement;
constexpr double kPi = std::numbers::pi;

const ReissnerBeamElement& beam_of(const tendril::Model& m) {
  const auto* b = dynamic_cast<const ReissnerBeamElement*>(m.bodies().at(0).element.get());
  if (!b) throw std::runtime_error("body 0 is not a reissner_beam");
  return *b;
}

double part(const tendril::System& sys, const std::string& name) {
  for (const auto& [n, v] : sys.energy_parts())
    if (n == name) return v;
  ADD_FAILURE() << "no energy part " << name;
  return 0;
}

// A free ring of radius R0 = 0.1 m, 32 elements, naturally straight, growing as l = 1 + t
// with injection at node 0 (both sides), node 0 held (the expanding circle keeps it and its
// triad: the ring's mirror plane xz passes through it).
std::string free_ring(double t_end, int steps, const std::string& extra = "") {
  return R"(
bodies:
  - name: ring
    element: reissner_beam
    mesh: {generator: ring, radius: 0.1, elements: 32}
    material: {E: 1.0e9}
    section: {r: 0.002}
    reference: straight
    growth: {type: linear, value0: 1, slope: 1}
    injection: {node: 0)" + extra + R"(}
    boundary:
      - {nodes: [0], fix: all}
integrator: {type: static, method: load, t_end: )" + tendril::format_double(t_end) + R"(, steps: )" +
         std::to_string(steps) + R"(}
)";
}

struct Loaded {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  std::unique_ptr<tendril::LoadedScene> scene;
  explicit Loaded(const std::string& text) {
    scene = tendril::load_scene_text(text, "injection.yaml", tendril::SceneOptions{}, loader);
  }
};

TEST(Injection, LengthFollowsTheGrowthLawAndElementsStayBetweenHAnd2H) {
  Loaded s(free_ring(1.95, 39));
  const double R0 = 0.1, n0 = 32;
  const double h = 2 * R0 * std::sin(kPi / n0), L0 = n0 * h;  // the mesh's chords
  const double EI = 1e9 * kPi * std::pow(0.002, 4) / 4;
  int checked = 0, last_cells = 0;
  double worst_bending = 0;
  std::unique_ptr<tendril::testing::RecordingRun> run;
  run = std::make_unique<tendril::testing::RecordingRun>(s.scene->model, [&](const tendril::Model& m, const tendril::StepInfo&) {
    const auto& beam = beam_of(m);
    const double t = m.state().t, l = 1 + t;
    double total = 0;
    for (int c = 0; c < beam.num_cells(); ++c) {
      const double Lc = beam.reference_length(c, t);
      total += Lc;
      EXPECT_GE(Lc, h * (1 - 1e-12)) << "cell " << c << " at l = " << l;
      EXPECT_LE(Lc, 2 * h * (1 + 1e-12)) << "cell " << c << " at l = " << l;
    }
    EXPECT_NEAR(total, l * L0, 1e-12 * l * L0) << "l = " << l;
    // Split while the two injection elements, (l L0 - (30 + 2k) h) / 2 each, exceed 2h:
    // k = ceil(16 l - 17) pairs inserted (up to round-off where 16 l - 17 is an integer).
    const int k = (beam.num_cells() - 32) / 2;
    EXPECT_EQ(beam.num_cells() % 2, 0);
    EXPECT_EQ(m.num_nodes(), beam.num_cells());  // a closed ring
    EXPECT_GE(k, 16 * l - 17 - 1e-9) << "l = " << l;
    EXPECT_LT(k, std::max(0.0, 16 * l - 17) + 1 + 1e-9) << "l = " << l;
    // The free ring is the circle of circumference l L0 and stores pi EI / (l R0) of bending.
    const double Ub = part(run->system(), "ring.bending"), expected = kPi * EI / (l * L0 / (2 * kPi));
    worst_bending = std::max(worst_bending, std::abs(Ub / expected - 1));
    last_cells = beam.num_cells();
    ++checked;
  });
  s.scene->integrator->run(*run);
  EXPECT_GE(checked, 40);
  EXPECT_NEAR(s.scene->model.state().t, 1.95, 1e-12);
  EXPECT_EQ(last_cells, 32 + 2 * 31);  // l = 2.95: k = ceil(16 * 2.95 - 17) = 31
  // Elements of unequal length (h and up to 2h) on a circle: the chord of each is shorter than
  // its arc by (phi^2 / 24) of its length, phi = its turning angle <= 2 (2 pi / 32): the
  // axial strains differ by less than that and bend the ring off the circle at that order.
  EXPECT_LT(worst_bending, (2 * 2 * kPi / 32) * (2 * 2 * kPi / 32) / 24);
  std::printf("free ring to l = 2.95: %d cells, worst relative deviation of U_b from pi EI/(l R0): %.3g\n", last_cells,
              worst_bending);
}

// A cantilever along x, 10 elements of h = 0.1 m, naturally straight, injection at its fixed
// end (node 0: one injection element, [0, 1]), growing as l = 1 + t; a dead end moment M
// about z (uniform bending) or an end force F along x (uniform tension), ramped in t.
std::string cantilever(const std::string& load, double t_end) {
  return R"(
bodies:
  - name: rod
    element: reissner_beam
    mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 10}
    material: {E: 1.0e9}
    section: {r: 0.002}
    reference: straight
    growth: {type: linear, value0: 1, slope: 1}
    injection: {node: 0}
    boundary:
      - {nodes: [0], fix: all}
    loads:
      - {nodes: [10], )" + load + R"(, scale: {type: linear, value0: 0, slope: 10}}
integrator: {type: static, method: load, t_end: )" + tendril::format_double(t_end) + R"(, steps: 100}
)";
}

// Energy parts of the beam at the state, by part index (bending, torsion, axial, shear).
std::vector<double> beam_parts(tendril::System& sys) {
  sys.evaluate(false);
  return {part(sys, "rod.bending"), part(sys, "rod.torsion"), part(sys, "rod.axial"), part(sys, "rod.shear")};
}

// Runs the cantilever to just before its first split (the injection element l L0 - 0.9 m
// reaches 2h = 0.2 m at t = 0.1), moves the time just past it (the growth changes by 2e-7
// relatively: the state is the equilibrium to that order) and inserts the element there.
struct Split {
  std::vector<double> before, after;
  double L = 0, chord = 0, phi = 0;  // the injection element before the split
  int cells_before = 0, cells_after = 0;
};
Split split_cantilever(const std::string& load) {
  Loaded s(cantilever(load, 0.1 * (1 - 1e-6)));
  tendril::testing::RecordingRun run(s.scene->model, nullptr);
  s.scene->integrator->run(run);
  tendril::System& sys = run.system();
  const tendril::Model& m = sys.model();
  const auto& beam = beam_of(m);
  Split r;
  r.cells_before = beam.num_cells();
  sys.set_time(0.1 * (1 + 1e-6));
  r.before = beam_parts(sys);
  const int c = beam.injection_cells().at(0);
  const int a = beam.cells()[2 * c], b = beam.cells()[2 * c + 1];
  r.L = beam.reference_length(c, m.state().t);
  const double* xa = m.state().x.data() + 3 * a;
  const double* xb = m.state().x.data() + 3 * b;
  r.chord = std::hypot(xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]);
  // Turning angle of the element: the angle of the relative rotation of its end triads.
  const double* qa = m.state().q.data() + 4 * a;
  const double* qb = m.state().q.data() + 4 * b;
  const double dot = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
  r.phi = 2 * std::acos(std::min(1.0, std::abs(dot)));
  EXPECT_TRUE(sys.remesh());
  r.cells_after = beam.num_cells();
  r.after = beam_parts(sys);
  return r;
}

TEST(Injection, BendingOfAUniformlyBentSegmentIsContinuousAcrossAnInsertion) {
  // Under a uniform moment every element is an arc of turning angle phi = M L / EI with
  // symmetric end rotations (no shear). The new node goes on that arc at the fraction xi of
  // the turning (its triad R_a exp(xi Omega)): the parts keep the curvature phi / L over
  // lengths xi L and (1 - xi) L, so the bending energy 1/2 EI (xi phi)^2 / (xi L) + ... =
  // 1/2 EI phi^2 / L is the same, to round-off; torsion and shear stay zero. The axial part
  // is not: the element's chord c = 2 rho sin(phi / 2) gives each part the chord
  // 2 rho sin(xi phi / 2) for the length xi L, so u_i = 2 rho sin(xi_i phi / 2) - xi_i L
  // (a discretisation effect: for xi = 1/2, EA L phi^4 / 2048 in all, i.e. (phi L / r)^2 / 256
  // of the element's bending energy for a circular section), computed here and compared.
  const double EI = 1e9 * kPi * std::pow(0.002, 4) / 4, EA = 1e9 * kPi * 0.002 * 0.002;
  const Split r = split_cantilever("moment: [0, 0, " + tendril::format_double(EI) + "]");  // kappa = 1 at t = 0.1
  EXPECT_EQ(r.cells_after, r.cells_before + 1);
  EXPECT_GT(r.before[0], 0.0);
  EXPECT_NEAR(r.after[0], r.before[0], 1e-10 * r.before[0]) << "bending";
  EXPECT_NEAR(r.phi, r.L, 1e-5 * r.phi);  // M L / EI = L, to the 1e-6 shifts of t
  const double rho = r.chord / (2 * std::sin(r.phi / 2)), h = 0.1;
  double axial = r.before[2] - 0.5 * EA * std::pow(r.chord - r.L, 2) / r.L;  // the other elements'
  for (const double Li : {r.L - h, h}) {
    const double u = 2 * rho * std::sin(Li / r.L * r.phi / 2) - Li;
    axial += 0.5 * EA * u * u / Li;
  }
  EXPECT_NEAR(r.after[2], axial, 1e-6 * r.before[0]) << "axial, against the arc's chords";
  std::printf("split of a bent element (phi = %.4f): bending %.15g -> %.15g, axial %.6g -> %.6g (expected %.6g)\n",
              r.phi, r.before[0], r.after[0], r.before[2], r.after[2], axial);
  EXPECT_NEAR(r.after[1], r.before[1], 1e-12 * r.before[0]) << "torsion";
  EXPECT_NEAR(r.after[3], r.before[3], 1e-9 * r.before[0]) << "shear";
}

TEST(Injection, AxialEnergyOfAUniformlyStretchedSegmentIsContinuousAcrossAnInsertion) {
  // Uniform tension N: every element has u = N L / EA; a straight element is split on its
  // chord (Omega = 0), the parts get u_i = xi_i u and 1/2 EA (xi u)^2 / (xi L) + ... = 1/2 EA u^2 / L.
  const Split r = split_cantilever("force: [1000, 0, 0]");
  EXPECT_EQ(r.cells_after, r.cells_before + 1);
  EXPECT_GT(r.before[2], 0.0);
  EXPECT_NEAR(r.after[2], r.before[2], 1e-10 * r.before[2]) << "axial";
  std::printf("split of a stretched element: axial %.15g -> %.15g\n", r.before[2], r.after[2]);
  EXPECT_NEAR(r.after[0], r.before[0], 1e-12 * r.before[2]) << "bending";
  EXPECT_NEAR(r.after[3], r.before[3], 1e-12 * r.before[2]) << "shear";
}

std::string dynamic_ring();

// Couples nothing and keeps nothing, but says it cannot follow inserted nodes.
class FixedLayout final : public tendril::ContactModel {
 public:
  const tendril::CouplingList& couplings() const override { return groups_; }
  std::vector<std::string> energy_parts() const override { return {}; }
  void evaluate(const tendril::StateView&, tendril::LocalSink&) override {}

 private:
  tendril::CouplingList groups_;
};

TEST(Injection, RefusesWhatItCannotCarry) {
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  auto scene = [](const std::string& extra_body, const std::string& extra) {
    return R"(
bodies:
  - name: ring
    element: reissner_beam
    mesh: {generator: ring, radius: 0.1, elements: 16}
    material: {E: 1.0e9}
    section: {r: 0.002}
    injection: {node: 0}
)" + extra_body + extra;
  };
  // A mesh reference: inserted elements would need reference triads of their own.
  try {
    tendril::build_model_text(scene("", ""), "bad.yaml", loader);
    ADD_FAILURE() << "a mesh reference was accepted";
  } catch (const tendril::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reference: straight"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
  // An interaction that keeps per-node data it cannot carry across a layout change (every
  // interaction of the tree follows insertions, so the test registers one that does not).
  registry.add_interaction("fixed_layout", "an interaction that does not follow layout changes", tendril::Schema{},
                           [](const tendril::InteractionArgs&) -> std::unique_ptr<tendril::ContactModel> {
                             return std::make_unique<FixedLayout>();
                           });
  try {
    tendril::build_model_text(scene("    reference: straight\n", "interactions:\n  - {type: fixed_layout}\n"),
                              "bad.yaml", loader);
    ADD_FAILURE() << "an interaction that cannot follow the insertions was accepted";
  } catch (const tendril::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot follow"), std::string::npos) << e.what();
  }
  // An integrator that does not insert the elements.
  std::string text = dynamic_ring();
  text.replace(text.find("type: newmark"), 13, "type: explicit");
  text.replace(text.find(" adaptive: false,"), 17, "");
  Loaded s(text);
  tendril::testing::RecordingRun run(s.scene->model, nullptr);
  try {
    s.scene->integrator->run(run);
    ADD_FAILURE() << "the explicit integrator ran a body that inserts elements";
  } catch (const tendril::Error& e) {
    EXPECT_NE(std::string(e.what()).find("growth by injection"), std::string::npos) << e.what();
  }
}

// The ring of tests/reissner_beam/ring_in_sphere_test.cpp (sigma = 20, 128 elements,
// naturally straight, 0.1 um into the wall, l = 1 + t), with the saddle's pattern turned so
// that node 0 sits at one of its crests: a small fading load lifts nodes 0 and 64 and lowers
// 32 and 96. With injection at node 0 (both sides, half the growth each) the material that
// stays on the saddle's symmetry elements is node 0 and its antipode, node 64 (a ring fed
// into both arms keeps them opposite); the supports use only those two, and only what the
// symmetric saddle has anyway: they stay in the mirror plane y = 0 (uy), their triads turn
// about y only (rx, rz; the saddle's mirror plane through them), and ry at both holds the
// free roll of the sections together with the rigid rotation about y (ry = +-roll there).
std::string sphere_ring(bool injection) {
  return R"(
bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}
    reference: straight
    growth: {type: linear, value0: 1, slope: 1}
)" + std::string(injection ? "    injection: {node: 0}\n" : "") + R"(
    mesh: {generator: ring, radius: 0.0095001, elements: 128}
    boundary:
      - {nodes: [0, 64], fix: [uy, rx, ry, rz]}
    loads:
      - {nodes: [0, 64], force: [0, 0, 1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
      - {nodes: [32, 96], force: [0, 0, -1.0e-3], scale: {type: exponential, amplitude: 1, rate: -10}}
interactions:
  - {type: rigid_cavity, radius: 0.01, wall: {E: 1.0e9}}
integrator: {type: static, method: arc_length, load_rate: finite_difference, t_end: 1.2, steps: 100,
             arc_length: {initial: 0.004}, max_increment: 0.05, max_steps: 5000}
)";
}

// Smallest distance between centreline segments farther apart along the ring than an eighth
// of its reference length, the segments taken in the order of the beam's cells.
double far_distance(const tendril::Model& m) {
  const auto& beam = beam_of(m);
  const int n = beam.num_cells();
  std::vector<double> s(n + 1, 0.0);  // reference arclength at the start of each cell
  for (int c = 0; c < n; ++c) s[c + 1] = s[c] + beam.reference_length(c, m.state().t);
  auto node = [&](int c, int end) {
    const double* x = m.state().x.data() + 3 * beam.cells()[2 * c + end];
    return tendril::testing::P3{x[0], x[1], x[2]};
  };
  double best = 1e300;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double d = s[j] - s[i + 1], around = s[n] - (s[j + 1] - s[i]);
      if (std::min(d, around) * 8 <= s[n]) continue;
      best = std::min(best, tendril::testing::segment_distance(node(i, 0), node(i, 1), node(j, 0), node(j, 1)));
    }
  return best;
}

// l = L / (2 pi (R - r)) at the first self-contact (distance 2r, linear between the steps).
double first_contact(bool injection, int* cells = nullptr) {
  Loaded s(sphere_ring(injection));
  const double r = 5e-4, R = 0.01, a = 0.0095001;
  const double L0 = 128 * 2 * a * std::sin(kPi / 128);
  struct Point {
    double l, distance;
  };
  std::vector<Point> path;
  std::unique_ptr<tendril::testing::RecordingRun> run;
  run = std::make_unique<tendril::testing::RecordingRun>(s.scene->model, [&](const tendril::Model& m, const tendril::StepInfo&) {
    path.push_back({(1 + m.state().t) * L0 / (2 * kPi * (R - r)), far_distance(m)});
    if (cells) *cells = beam_of(m).num_cells();
    if (path.back().distance < 2 * r) run->stop_after = 0;
  });
  s.scene->integrator->run(*run);
  for (std::size_t i = 1; i < path.size(); ++i)
    if (path[i].distance < 2 * r) {
      const Point &p = path[i - 1], &q = path[i];
      return p.l + (p.distance - 2 * r) / (p.distance - q.distance) * (q.l - p.l);
    }
  ADD_FAILURE() << "no self-contact up to l = " << path.back().l;
  return 0;
}

TEST(InjectionInSphere, FirstSelfContactAtTheLengthOfUniformGrowth) {
  // The ring's shape depends on its length only (a uniform, naturally straight rod whose
  // material points carry no labels in the energy), so growth by injection must reach the
  // first self-contact at the l* of uniform growth; they differ by the discretisation: the
  // injected ring has up to twice as many elements near the site (lengths h to 2h).
  int cells = 0;
  const double uniform = first_contact(false), injected = first_contact(true, &cells);
  std::printf("first self-contact at sigma = 20: uniform growth l* = %.4f, injection l* = %.4f (%d elements)\n",
              uniform, injected, cells);
  EXPECT_GT(uniform, 1.9);
  EXPECT_GT(cells, 128 + 100);
  EXPECT_NEAR(injected, uniform, 5e-3 * uniform);
}

// The free ring with mass, growing by injection under Newmark (l = 1 + t), 300 steps of
// 0.5 ms: each step feeds 2.5 % of an element into each arm (much more would compress the
// injection elements past their buckling strain within one step); pairs of elements are
// inserted at l = 1.0625 and 1.125.
std::string dynamic_ring() {
  return R"(
bodies:
  - name: ring
    element: reissner_beam
    mesh: {generator: ring, radius: 0.1, elements: 32}
    material: {E: 1.0e9, rho: 1000}
    section: {r: 0.002}
    reference: straight
    growth: {type: linear, value0: 1, slope: 1}
    injection: {node: 0}
    boundary:
      - {nodes: [0], fix: all}
integrator: {type: newmark, dt: 0.0005, adaptive: false, max_steps: 300, t_end: 10}
)";
}

std::string fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("tendril_injection_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

TEST(InjectionDynamics, ResumedRunIsBitIdenticalAcrossAnInsertion) {
  Loaded a(dynamic_ring());
  tendril::testing::RecordingRun run_a(a.scene->model, fresh_dir("whole"), nullptr);
  a.scene->integrator->run(run_a);
  ASSERT_EQ(run_a.stats().stop_reason, "max_steps reached");
  const int cells_end = beam_of(a.scene->model).num_cells();
  EXPECT_EQ(cells_end, 32 + 4);

  // Stopped after 180 steps, when an insertion has happened (its checkpoint holds the mesh) ...
  Loaded b(dynamic_ring());
  tendril::testing::RecordingRun run_b(b.scene->model, fresh_dir("first"), nullptr);
  run_b.stop_after = 180;
  b.scene->integrator->run(run_b);
  ASSERT_EQ(run_b.stats().stop_reason, "stopped on request");
  const int cells_stop = beam_of(b.scene->model).num_cells();
  EXPECT_EQ(cells_stop, 32 + 2) << "one insertion (a pair) before the stop";
  EXPECT_LT(cells_stop, cells_end) << "no insertion after the stop";

  // ... and resumed from it in a freshly loaded scene (the mesh as meshed) to the same step.
  std::string text = dynamic_ring();
  text.replace(text.find("t_end: 10"), 9, "t_end: 10, resume_from: " + run_b.output_dir() + "/checkpoint.txt");
  Loaded c2(text);
  tendril::testing::RecordingRun run_c(c2.scene->model, fresh_dir("second"), nullptr);
  c2.scene->integrator->run(run_c);
  EXPECT_EQ(run_c.steps.back().step, 300);
  const tendril::State &sa = a.scene->model.state(), &sc = c2.scene->model.state();
  EXPECT_EQ(sa.t, sc.t);
  EXPECT_EQ(sa.x, sc.x);
  EXPECT_EQ(sa.q, sc.q);
  EXPECT_EQ(sa.v, sc.v);
  EXPECT_EQ(sa.a, sc.a);
  EXPECT_EQ(beam_of(a.scene->model).cells(), beam_of(c2.scene->model).cells());
  EXPECT_EQ(a.scene->model.reference_positions(), c2.scene->model.reference_positions());
}

}  // namespace
