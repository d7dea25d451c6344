// Step control: rejected steps (local error, failed factorization, divergent Newton) restore
// the state exactly, dt_min stops the run with a clear message, stop conditions, and a run
// resumed from a checkpoint continues to the bit.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <tendril/error.hpp>

#include "dynamics_harness.hpp"
#include <tendril_test/dynamics_scenes.hpp>

namespace {

using tendril::dyntest::Scene;
using tendril::dyntest::test_dir;
std::string str(double v) { return tendril::format_double(v); }

// The precessing rod of rotation_test.cpp: rotations, velocities and accelerations all change.
std::string rod(const std::string& integrator) {
  return R"(
bodies:
  - name: rod
    element: reissner_beam
    mesh: {generator: line, start: [-0.5, 0, 0], end: [0.5, 0, 0], elements: 4}
    section: {type: general, EA: 1.0e4, EI1: 100, EI2: 100, GJ: 100, kGA: 1.0e4, rhoA: 1.0, rhoI: 0.02}
integrator: {type: newmark, initial: {angular_velocity: [3, 0, 6.283185307179586]}, )" + integrator + "}\n";
}

void expect_same_state(const tendril::State& a, const tendril::State& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.a, b.a);
}

TEST(NewmarkStepControl, RejectedStepLeavesNoTrace) {
  // dt = 0.1 is far too coarse for error_tolerance 1e-5: the first attempt is rejected and
  // retried with a smaller dt h1. A run that starts directly with h1 must then reach the
  // same state to the bit, which it can only if the rejection restored x, q, v, a exactly.
  // (indefinite: reject, so that the coarse first attempt cannot switch the solver to LDL^T
  // for the rest of run A: the comparison is about the state, not the solver.)
  const std::string common =
      "error_tolerance: 1.0e-5, dt_min: 1.0e-6, dt_max: 0.1, max_steps: 1, t_end: 10, indefinite: reject";
  Scene a(rod("dt: 0.1, " + common));
  auto run_a = a.run(test_dir("reject_a"));
  ASSERT_GE(run_a->stats().rejected_steps, 1);
  ASSERT_GE(run_a->steps.size(), 2u);
  const double h1 = run_a->steps[1].dt;
  ASSERT_LT(h1, 0.1);

  Scene b(rod("dt: " + str(h1) + ", " + common));
  auto run_b = b.run(test_dir("reject_b"));
  EXPECT_EQ(run_b->stats().rejected_steps, 0);
  ASSERT_EQ(run_b->steps.size(), 2u);
  EXPECT_EQ(run_b->steps[1].dt, h1);
  expect_same_state(a.model().state(), b.model().state());
}

TEST(NewmarkStepControl, DivergentNewtonIsRejectedAndDtMinStopsTheRun) {
  // One Newton iteration can never converge on this nonlinear problem: every attempt is
  // rejected and halved until dt falls below dt_min.
  Scene s(rod("dt: 0.01, dt_min: 0.001, max_iterations: 1, tolerance: 1.0e-12, increment_tolerance: 0"));
  tendril::dyntest::ProbeRun run(s.model(), test_dir("dt_min"), {});
  try {
    s.scene->integrator->run(run);
    FAIL() << "expected the run to stop below dt_min";
  } catch (const tendril::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("dt_min"), std::string::npos) << what;
    EXPECT_NE(what.find("no convergence"), std::string::npos) << what;
  }
  EXPECT_EQ(run.stats().rejected_steps, 4);  // 0.005, 0.0025, 0.00125, 0.000625 < dt_min
  EXPECT_EQ(run.stats().stop_reason, "dt below dt_min");
  EXPECT_EQ(s.model().state().t, 0.0);  // back at the last accepted state
}

TEST(NewmarkStepControl, ARunOfRejectionsLogsAtMostALinePerSecond) {
  // The divergent-Newton run above: four rejections within milliseconds. The first is logged,
  // the others fall within the same second and are only counted.
  Scene s(rod("dt: 0.01, dt_min: 0.001, max_iterations: 1, tolerance: 1.0e-12, increment_tolerance: 0"));
  tendril::dyntest::ProbeRun run(s.model(), test_dir("reject_log"), {});
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(s.scene->integrator->run(run), tendril::Error);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(run.stats().rejected_steps, 4);
  int lines = 0;
  for (const auto& l : run.log_lines) lines += l.find("rejected") != std::string::npos;
  EXPECT_GE(lines, 1);
  if (seconds < 1.0) EXPECT_EQ(lines, 1);
}

TEST(NewmarkStepControl, AStopRequestEndsARunOfRejections) {
  // Every attempt is rejected; a stop requested (as SIGTERM does through the kernel) ends the
  // run after the first rejection with the reason "stopped on request", not after all of them.
  Scene s(rod("dt: 0.01, dt_min: 0.001, max_iterations: 1, tolerance: 1.0e-12, increment_tolerance: 0"));
  tendril::dyntest::ProbeRun run(s.model(), test_dir("reject_stop"), {});
  run.stop_after = 0;  // the initial state is recorded: a stop is requested from then on
  EXPECT_NO_THROW(s.scene->integrator->run(run));
  EXPECT_EQ(run.stats().rejected_steps, 1);
  EXPECT_EQ(run.stats().stop_reason, "stopped on request");
  EXPECT_EQ(s.model().state().t, 0.0);
}

// Two bars squeezed between fixed ends by growth l = 1.2 (the middle node's transverse
// stiffness N/L is negative), with a dt large enough to make K + M/(beta h^2) indefinite.
std::string squeezed_pair(const std::string& settings) {
  return R"(
bodies:
  - name: pair
    element: truss
    mesh: {generator: explicit, nodes: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], cells: [[0, 1], [1, 2]]}
    material: {E: 100, density: 1.0}
    section: {A: 1.0}
    growth: 1.2
    boundary:
      - {nodes: [0, 2], fix: all}
      - {nodes: [1], fix: [uz]}
integrator: {type: newmark, dt: 10, t_end: 20, adaptive: false, )" + settings + "initial: {velocity: [0, 1.0e-6, 0]}}\n";
}

TEST(NewmarkStepControl, IndefiniteEffectiveTangentIsARejectedStep) {
  // Two bars squeezed between fixed ends by growth l = 1.2: compressed, so the transverse
  // stiffness of the middle node is N/L < 0. With a large dt, K + M/(beta h^2) is indefinite
  // and Cholesky fails; the step must be retried smaller (until M/(beta h^2) wins), not crash.
  // This is the default: a step that long cannot follow the instability (docs/dynamics.md).
  Scene s(squeezed_pair(""));
  auto run = s.run(test_dir("indefinite"));
  EXPECT_GE(run->stats().rejected_steps, 1);
  bool logged = false;
  for (const auto& l : run->log_lines) logged = logged || l.find("not positive definite") != std::string::npos;
  EXPECT_TRUE(logged);
  EXPECT_NEAR(s.model().state().t, 20.0, 1e-12);
}

TEST(NewmarkStepControl, IndefiniteEffectiveTangentSwitchesToLDLTWhenAsked) {
  // The same squeezed pair with `indefinite: ldlt`: no rejection, the step is solved with LDL^T
  // (the middle node then starts to buckle sideways, as it physically must).
  Scene s(squeezed_pair("indefinite: ldlt, "));
  auto run = s.run(test_dir("indefinite_ldlt"));
  EXPECT_EQ(run->stats().rejected_steps, 0);
  EXPECT_EQ(s.scene->model.num_equations(), 2);
  bool logged = false;
  for (const auto& l : run->log_lines) logged = logged || l.find("LDL^T") != std::string::npos;
  EXPECT_TRUE(logged);
  EXPECT_NEAR(s.model().state().t, 20.0, 1e-12);
}

TEST(NewmarkStepControl, StopWhenATimeFunctionReachesAValue) {
  Scene s(rod("dt: 0.01, adaptive: false, stop_when: {function: {type: linear, value0: 1, slope: 2}, reaches: 1.5}"));
  auto run = s.run(test_dir("stop_when"));
  // 1 + 2 t >= 1.5 first at t = 0.25, i.e. after 25 steps of 0.01 (up to round-off in t).
  EXPECT_EQ(run->stats().stop_reason, "stop_when reached");
  EXPECT_NEAR(s.model().state().t, 0.25, 0.0100001);
  EXPECT_GE(1 + 2 * s.model().state().t, 1.5);
  EXPECT_LT(1 + 2 * (s.model().state().t - 0.01), 1.5);
}

TEST(NewmarkStepControl, ResumedRunContinuesToTheBit) {
  // Adaptive steps, so the step size carried in the checkpoint matters too.
  const std::string common = "dt: 0.01, error_tolerance: 1.0e-4, max_steps: 40, t_end: 10";
  Scene a(rod(common));
  auto run_a = a.run(test_dir("resume_whole"));
  ASSERT_EQ(run_a->stats().stop_reason, "max_steps reached");

  // Interrupted by a stop request after 17 steps (checkpoint written at the stop) ...
  Scene b(rod(common));
  auto run_b = b.run(test_dir("resume_first"), {}, 17);
  ASSERT_EQ(run_b->stats().stop_reason, "stopped on request");
  const std::string cp = test_dir("resume_first") + "/checkpoint.txt";
  ASSERT_TRUE(std::filesystem::exists(cp));

  // ... and resumed up to the same step count.
  Scene c(rod(common + ", resume_from: " + cp));
  auto run_c = c.run(test_dir("resume_second"));
  EXPECT_EQ(run_c->stats().stop_reason, "max_steps reached");
  EXPECT_EQ(run_c->steps.back().step, 40);
  expect_same_state(a.model().state(), c.model().state());
  ASSERT_GE(run_a->steps.size(), 41u);
  EXPECT_EQ(run_a->steps[40].dt, run_c->steps.back().dt);
}

double error_estimate(const tendril::StepInfo& s) {
  for (const auto& [name, value] : s.scalars)
    if (name == "error_estimate") return value;
  return -1;
}

TEST(NewmarkStepControl, StopInsideARunOfRejectionsResumesToTheBit) {
  // The step after a rejected attempt may not grow. A stop request that lands in a rejection
  // must carry that rule into the checkpoint, else the resumed run's next step grows where the
  // uninterrupted one's does not. Stop at each of the run's rejections in turn and resume.
  // (max_iterations: 3 makes Newton fail now and then; the halved retry's error is then small
  // enough that only the rule keeps the next dt from growing. Without the fix this fails.)
  const std::string common = "dt: 0.01, error_tolerance: 1.0e-4, dt_min: 1.0e-6, max_steps: 60, t_end: 10, indefinite: reject, max_iterations: 3";
  Scene a(rod(common));
  auto run_a = a.run(test_dir("reject_stop_whole"));
  ASSERT_EQ(run_a->stats().stop_reason, "max_steps reached");
  const int rejections = run_a->stats().rejected_steps;
  ASSERT_GE(rejections, 3);
  ASSERT_EQ(run_a->steps.size(), 61u);

  int rule_held_growth = 0;  // stops after which the step's error alone would have let dt grow
  for (int k = 1; k <= rejections; ++k) {
    SCOPED_TRACE("stopped at rejection " + std::to_string(k));
    const std::string dir = test_dir("reject_stop_" + std::to_string(k));
    Scene b(rod(common));
    auto run_b = b.run(dir, {}, -1, k);
    ASSERT_EQ(run_b->stats().stop_reason, "stopped on request");
    ASSERT_EQ(run_b->stats().rejected_steps, k);
    const int s = run_b->steps.back().step;  // the last accepted step before the stop
    if (s + 2 <= 60 && error_estimate(run_a->steps[s + 1]) < std::pow(0.9, 3)) {
      ++rule_held_growth;
      EXPECT_LE(run_a->steps[s + 2].dt, run_a->steps[s + 1].dt);
    }

    Scene c(rod(common + ", resume_from: " + dir + "/checkpoint.txt"));
    auto run_c = c.run(dir + "_resumed");
    EXPECT_EQ(run_c->stats().stop_reason, "max_steps reached");
    ASSERT_EQ(run_c->steps.front().step, s);
    ASSERT_EQ(run_c->steps.back().step, 60);
    for (std::size_t i = 1; i < run_c->steps.size(); ++i)
      EXPECT_EQ(run_c->steps[i].dt, run_a->steps[s + i].dt) << "step " << s + i;
    expect_same_state(a.model().state(), c.model().state());
  }
  // The rule must have mattered somewhere, or this test could not catch its loss.
  EXPECT_GE(rule_held_growth, 1);
}

TEST(NewmarkStepControl, WallTimeStopsWithACheckpoint) {
  Scene s(rod("dt: 0.01, adaptive: false, wall_time: 1.0e-9"));
  auto run = s.run(test_dir("wall_time"));
  EXPECT_EQ(run->stats().stop_reason, "wall_time reached");
  EXPECT_EQ(run->steps.size(), 1u);  // the limit has passed before the first step
  EXPECT_TRUE(std::filesystem::exists(test_dir("wall_time") + "/checkpoint.txt"));
}

TEST(NewmarkStepControl, ResumeChecksTheCheckpointAgainstTheScene) {
  Scene a(rod("dt: 0.01, max_steps: 2"));
  a.run(test_dir("resume_mismatch"));
  const std::string cp = test_dir("resume_mismatch") + "/checkpoint.txt";
  Scene b(R"(
bodies:
  - name: rod
    element: reissner_beam
    mesh: {generator: line, start: [-0.5, 0, 0], end: [0.5, 0, 0], elements: 3}
    section: {type: general, EA: 1.0e4, EI1: 100, EI2: 100, GJ: 100, rhoA: 1.0, rhoI: 0.02}
integrator: {type: newmark, dt: 0.01, resume_from: )" + cp + "}\n");
  try {
    b.run(test_dir("resume_mismatch_b"));
    FAIL() << "expected a layout mismatch";
  } catch (const tendril::Error& e) {
    EXPECT_NE(std::string(e.what()).find("nodes"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// Ties are not carried by the dynamics integrators' inertia yet: both refuse them instead of
// losing the slaves' mass.
TEST(DynamicsIntegrators, RefuseScenesWithTies) {
  for (const std::string type : {"newmark", "explicit"}) {
    std::string text = tendril::testing::two_bar_oscillator(type, "dt: 0.1, t_end: 1");
    text += "ties:\n  - slave: {body: pair, node: 1, dof: ux}\n    masters: [{body: pair, node: 0, dof: ux, weight: 0.5}]\n";
    Scene scene(text);
    try {
      scene.run(test_dir("ties_" + type));
      ADD_FAILURE() << type << " ran a scene with ties";
    } catch (const tendril::Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(type), std::string::npos) << msg;
      EXPECT_NE(msg.find("ties"), std::string::npos) << msg;
    }
  }
}

}  // namespace
