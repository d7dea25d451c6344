// Model (DOF numbering, constraints) and System (time, loads, increments, save/restore,
// assembly and pattern reuse), on hand-built models of linear springs whose force and
// tangent are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tendril/model.hpp"
#include "tendril/so3.hpp"
#include "tendril/system.hpp"
#include "test_contributions.hpp"

using namespace tendril;
using namespace tendril::test;

namespace {

// A straight chain of `n` nodes with spacing 1 along x, starting at `y` on the y axis.
Mesh chain(int n, double y = 0.0) {
  Mesh m;
  for (int i = 0; i < n; ++i) m.nodes.push_back({double(i), y, 0.0});
  for (int i = 0; i + 1 < n; ++i) m.cells.insert(m.cells.end(), {i, i + 1});
  return m;
}

// Adds a chain body of springs with stiffness k and rest vector (1, 0, 0).
SpringElement* add_chain(Model& model, const std::string& name, int n, double k, int dofs, double y = 0.0) {
  static const Params no_params;
  const Mesh m = chain(n, y);
  auto el = std::make_unique<SpringElement>(ElementArgs{no_params, m, model.num_nodes(), name}, k, Vec3{1, 0, 0}, dofs);
  SpringElement* p = el.get();
  model.add_body(name, "spring", m, std::move(el));
  return p;
}

double entry(const SparseMatrix& K, int i, int j) {
  const int p = K.find(std::min(i, j), std::max(i, j));
  return p < 0 ? std::nan("") : K.value[p];
}

}  // namespace

TEST(Model, DofNumberingEliminatesConstraints) {
  Model m;
  add_chain(m, "a", 2, 1.0, 3);  // nodes 0, 1: DOFs 0..5
  add_chain(m, "b", 2, 1.0, 6);  // nodes 2, 3: DOFs 6..11, 12..17
  m.add_constraint({1, nullptr});   // node 0 uy
  m.add_constraint({9, nullptr});   // node 2 rx
  m.add_constraint({17, nullptr});  // node 3 rz
  m.finalize();
  EXPECT_EQ(m.num_nodes(), 4);
  EXPECT_EQ(m.num_dofs(), 18);
  EXPECT_EQ(m.num_equations(), 15);
  const int first[4] = {0, 3, 6, 12}, dofs[4] = {3, 3, 6, 6};
  for (int n = 0; n < 4; ++n) {
    EXPECT_EQ(m.node_first_dof(n), first[n]);
    EXPECT_EQ(m.node_dofs(n), dofs[n]);
  }
  EXPECT_EQ(m.dof_node(7), 2);
  EXPECT_EQ(m.dof_node(12), 3);
  // Free DOFs are numbered in DOF order, skipping the constrained ones.
  int expected = 0;
  for (int d = 0; d < 18; ++d) {
    if (d == 1 || d == 9 || d == 17) {
      EXPECT_EQ(m.equation(d), -1) << d;
    } else {
      EXPECT_EQ(m.equation(d), expected) << d;
      EXPECT_EQ(m.equation_dof(expected), d);
      ++expected;
    }
  }
  EXPECT_EQ(m.find_body("b"), 1);
  EXPECT_EQ(m.find_body("c"), -1);
  EXPECT_EQ(m.bodies()[1].first_node, 2);
  // Reference orientations default to identity; positions to the mesh.
  for (int n = 0; n < 4; ++n) EXPECT_EQ(m.reference_orientations()[4 * n], 1.0);
  EXPECT_EQ(m.reference_positions()[3 * 3], 1.0);
}

TEST(Model, LaterConstraintOnTheSameDofReplacesTheEarlier) {
  Model m;
  add_chain(m, "a", 2, 1.0, 3);
  m.add_constraint({3, nullptr});
  m.add_constraint({3, make_constant(0.25)});
  m.finalize();
  ASSERT_EQ(m.constraints().size(), 1u);
  EXPECT_EQ(m.num_equations(), 5);
  Timers timers;
  System sys(m, timers);
  sys.set_time(1.0);
  EXPECT_EQ(m.state().x[3], 1.25);
}

TEST(Model, NearestNodeWithinABody) {
  Model m;
  add_chain(m, "a", 3, 1.0, 3);
  add_chain(m, "b", 3, 1.0, 3, 0.5);
  m.finalize();
  const double p[3] = {1.1, 0.3, 0.0};
  EXPECT_EQ(m.nearest_node(p), 4);      // (1, 0.5, 0) in body b
  EXPECT_EQ(m.nearest_node(p, 0), 1);   // (1, 0, 0) in body a
}

TEST(System, PrescribedDisplacementFollowsItsTimeFunction) {
  Model m;
  add_chain(m, "a", 3, 1.0, 3);
  m.add_constraint({0, nullptr});
  m.add_constraint({7, make_linear(0.0, 0.5)});                      // node 2 uy = 0.5 t
  m.add_constraint({8, make_table({{0.0, 0.0}, {1.0, -0.2}, {3.0, 0.2}})});  // node 2 uz
  m.finalize();
  Timers timers;
  System sys(m, timers);
  for (double t : {0.0, 0.5, 2.0, 4.0}) {
    sys.set_time(t);
    EXPECT_EQ(sys.time(), t);
    EXPECT_EQ(m.state().x[0], 0.0);
    EXPECT_DOUBLE_EQ(m.state().x[7], 0.5 * t);
    const double uz = t <= 1 ? -0.2 * t : (t >= 3 ? 0.2 : -0.2 + 0.2 * (t - 1));
    EXPECT_NEAR(m.state().x[8], uz, 1e-15) << t;
    EXPECT_EQ(m.state().x[6], 2.0);  // free DOFs untouched
  }
}

TEST(System, PrescribedRotationFollowsItsTimeFunction) {
  Model m;
  add_chain(m, "a", 2, 1.0, 6);
  m.add_constraint({11, make_linear(0.0, 0.3)});  // node 1 rz = 0.3 t
  m.finalize();
  Timers timers;
  System sys(m, timers);
  for (double t : {1.0, 2.5, 0.5}) {
    sys.set_time(t);
    const auto q = so3::exp({0.0, 0.0, 0.3 * t});
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(m.state().q[4 + k], q[k], 1e-15) << t;
  }
}

TEST(System, LoadsScaleWithTime) {
  Model m;
  add_chain(m, "a", 3, 1.0, 3);
  m.add_constraint({0, nullptr});
  m.add_constraint({1, nullptr});
  m.add_load({3, 10.0, make_linear(0.0, 3.0)});   // node 1 ux: 30 t
  m.add_load({3, -2.0, nullptr});                  // node 1 ux: -2, constant
  m.add_load({8, 4.0, make_exponential(1.0, 0.5)});  // node 2 uz: 4 exp(t/2)
  m.add_load({1, 99.0, nullptr});                  // on a constrained DOF: no external force
  m.finalize();
  Timers timers;
  System sys(m, timers);
  for (double t : {0.0, 1.0, 2.0}) {
    sys.set_time(t);
    const auto& f = sys.external_force();
    ASSERT_EQ(int(f.size()), m.num_equations());
    for (int e = 0; e < m.num_equations(); ++e) {
      const int d = m.equation_dof(e);
      const double expect = d == 3 ? 30 * t - 2 : d == 8 ? 4 * std::exp(0.5 * t) : 0.0;
      EXPECT_NEAR(f[e], expect, 1e-14 * (1 + std::fabs(expect))) << "dof " << d << " t " << t;
    }
    const auto rate = sys.external_force_rate();
    EXPECT_DOUBLE_EQ(rate[m.equation(3)], 30.0);
    EXPECT_NEAR(rate[m.equation(8)], 2 * std::exp(0.5 * t), 1e-14);
    EXPECT_EQ(rate[m.equation(4)], 0.0);
  }
}

TEST(System, AssembledForceTangentAndEnergyMatchHandValues) {
  // Chain 0-1-2, k = 3, rest vector (1, 0, 0), node 0 clamped.
  Model m;
  add_chain(m, "a", 3, 3.0, 3);
  for (int d = 0; d < 3; ++d) m.add_constraint({d, nullptr});
  m.finalize();
  Timers timers;
  System sys(m, timers);
  auto& x = m.state().x;
  x[3] = 1.1, x[4] = 0.2, x[5] = 0.0;   // node 1
  x[6] = 2.0, x[7] = 0.5, x[8] = -0.1;  // node 2
  sys.evaluate(true);
  // r01 = (0.1, 0.2, 0), r12 = (-0.1, 0.3, -0.1); E = k/2 (|r01|^2 + |r12|^2) = 1.5 (0.05 + 0.11)
  EXPECT_NEAR(sys.energy(), 0.24, 1e-15);
  ASSERT_EQ(sys.energy_parts().size(), 1u);
  EXPECT_EQ(sys.energy_parts()[0].first, "a.spring");
  // g1 = k (r01 - r12), g2 = k r12
  const double g[6] = {0.6, -0.3, 0.3, -0.3, 0.9, -0.3};
  ASSERT_EQ(sys.internal_force().size(), 6u);
  for (int e = 0; e < 6; ++e) EXPECT_NEAR(sys.internal_force()[e], g[e], 1e-15) << e;
  // Reaction at the clamped node: g0 = -k r01.
  EXPECT_NEAR(sys.internal_force_all_dofs()[0], -0.3, 1e-15);
  EXPECT_NEAR(sys.internal_force_all_dofs()[1], -0.6, 1e-15);
  // K = k [[2I, -I], [-I, I]] over the free equations.
  const SparseMatrix& K = sys.tangent();
  EXPECT_EQ(K.n, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j) {
      double expect = 0;
      if (i == j) expect = i < 3 ? 6.0 : 3.0;
      else if (j == i + 3) expect = -3.0;
      EXPECT_EQ(entry(K, i, j), expect) << i << "," << j;
    }
  // The residual is f_ext - g; no loads here.
  const auto r = sys.residual();
  for (int e = 0; e < 6; ++e) EXPECT_EQ(r[e], -sys.internal_force()[e]);
}

TEST(System, PatternAndSymbolicAnalysisAreReused) {
  Model m;
  add_chain(m, "a", 5, 2.0, 3);
  for (int d = 0; d < 3; ++d) m.add_constraint({d, nullptr});
  m.finalize();
  Timers timers;
  System sys(m, timers);
  for (int it = 0; it < 4; ++it) {
    m.state().x[4] += 0.01;  // a new state every time
    sys.evaluate(true);
    const auto res = sys.factorize(sys.tangent());
    ASSERT_TRUE(res.ok) << res.message;
    std::vector<double> dq;
    sys.solve(sys.residual(), dq);
    sys.apply_increment(dq);
  }
  EXPECT_EQ(sys.pattern_rebuilds(), 1);
  EXPECT_EQ(sys.tangent().pattern_id, 1u);
  EXPECT_EQ(sys.solver().symbolic_analyses(), 1);
  // The linear chain is solved exactly by one Newton step: back at the rest configuration.
  for (int n = 1; n < 5; ++n) EXPECT_NEAR(m.state().x[3 * n], double(n), 1e-12);
  EXPECT_NEAR(m.state().x[4], 0.0, 1e-12);
}

TEST(System, ChangedTopologyRebuildsThePatternOnce) {
  Model m;
  add_chain(m, "a", 3, 3.0, 3);
  for (int d = 0; d < 3; ++d) m.add_constraint({d, nullptr});
  auto pairs = std::make_unique<PairSprings>(5.0);
  PairSprings* contact = pairs.get();
  m.add_interaction({"contact", "pairs", {0}, std::move(pairs)});
  m.finalize();
  Timers timers;
  System sys(m, timers);
  auto& x = m.state().x;
  x[6] = 2.0, x[7] = 0.5, x[8] = -0.1;  // node 2 off its rest position
  sys.evaluate(true);
  ASSERT_TRUE(sys.factorize(sys.tangent()).ok);
  EXPECT_EQ(sys.pattern_rebuilds(), 1);
  // Node 0 and node 1 are not yet coupled to node 2 directly: (ux1, ux2) is in the pattern
  // (spring 1-2) but the pair 0-2 only adds to node 2's block.
  const double k22_before = entry(sys.tangent(), 3, 3);
  EXPECT_EQ(k22_before, 3.0);

  contact->add_pair(0, 2);  // like a contact pair appearing
  sys.evaluate(true);
  EXPECT_EQ(sys.pattern_rebuilds(), 2);
  EXPECT_EQ(sys.tangent().pattern_id, 2u);
  EXPECT_EQ(entry(sys.tangent(), 3, 3), 3.0 + 5.0);
  // g2 = k r12 + k_c (x2 - x0), r12 = (0, 0.5, -0.1) with x1 at rest
  EXPECT_NEAR(sys.internal_force()[3], 3 * 0.0 + 5 * 2.0, 1e-15);
  EXPECT_NEAR(sys.internal_force()[4], 3 * 0.5 + 5 * 0.5, 1e-15);
  EXPECT_NEAR(sys.internal_force()[5], 3 * -0.1 + 5 * -0.1, 1e-15);
  ASSERT_EQ(sys.energy_parts().size(), 2u);
  EXPECT_EQ(sys.energy_parts()[1].first, "contact.pair");
  EXPECT_NEAR(sys.energy_parts()[1].second, 0.5 * 5 * (4.0 + 0.25 + 0.01), 1e-15);
  ASSERT_TRUE(sys.factorize(sys.tangent()).ok);
  EXPECT_EQ(sys.solver().symbolic_analyses(), 2);

  // Unchanged topology: no further rebuild or analysis.
  for (int it = 0; it < 3; ++it) {
    sys.evaluate(true);
    ASSERT_TRUE(sys.factorize(sys.tangent()).ok);
  }
  EXPECT_EQ(sys.pattern_rebuilds(), 2);
  EXPECT_EQ(sys.solver().symbolic_analyses(), 2);
}

TEST(System, EvaluateWithoutTangentLeavesForcesRight) {
  Model m;
  add_chain(m, "a", 2, 4.0, 3);
  for (int d = 0; d < 3; ++d) m.add_constraint({d, nullptr});
  m.finalize();
  Timers timers;
  System sys(m, timers);
  m.state().x[3] = 1.5;
  sys.evaluate(false);
  EXPECT_EQ(sys.internal_force()[0], 2.0);
  EXPECT_EQ(sys.energy(), 0.5);
}

TEST(System, ApplyIncrementUpdatesPositionsAdditivelyAndRotationsByExp) {
  Model m;
  add_chain(m, "a", 2, 1.0, 6);
  m.add_constraint({3, nullptr});  // node 0 rx
  m.finalize();
  Timers timers;
  System sys(m, timers);
  const so3::Quat q0 = so3::exp({0.1, -0.2, 0.3});
  for (int k = 0; k < 4; ++k) m.state().q[k] = m.state().q[4 + k] = q0[k];
  std::vector<double> dq(m.num_equations());
  for (int e = 0; e < m.num_equations(); ++e) dq[e] = 0.01 * (e + 1);
  const std::vector<double> x_before = m.state().x;
  sys.apply_increment(dq, 2.0);
  for (int d = 0; d < m.num_dofs(); ++d) {
    const int node = m.dof_node(d), local = d - m.node_first_dof(node);
    if (local < 3) EXPECT_DOUBLE_EQ(m.state().x[3 * node + local], x_before[3 * node + local] + 2.0 * dq[m.equation(d)]);
  }
  // Node 0: rx constrained, so the increment is (0, 2 dq(ry), 2 dq(rz)).
  const so3::Vec3 th0{0.0, 2.0 * dq[m.equation(4)], 2.0 * dq[m.equation(5)]};
  const so3::Vec3 th1{2.0 * dq[m.equation(9)], 2.0 * dq[m.equation(10)], 2.0 * dq[m.equation(11)]};
  const so3::Quat e0 = so3::multiply(so3::exp(th0), q0), e1 = so3::multiply(so3::exp(th1), q0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(m.state().q[k], e0[k], 1e-15);
    EXPECT_NEAR(m.state().q[4 + k], e1[k], 1e-15);
  }
  EXPECT_THROW(sys.apply_increment(std::vector<double>(3, 0.0)), Error);
}

TEST(System, SaveAndRestoreRoundTripToTheBit) {
  Model m;
  SpringElement* el = add_chain(m, "a", 3, 1.0, 6);
  m.add_constraint({0, nullptr});
  m.add_constraint({1, make_linear(0.0, 0.1)});   // a prescribed translation
  m.add_constraint({5, make_linear(0.0, 0.7)});   // and a prescribed rotation
  m.add_load({6, 1.0, make_linear(0.0, 2.0)});
  m.finalize();
  Timers timers;
  System sys(m, timers);
  sys.set_time(0.3);
  std::vector<double> dq(m.num_equations());
  for (int e = 0; e < m.num_equations(); ++e) dq[e] = std::sin(1.0 + e);
  sys.apply_increment(dq, 0.1);
  m.state().v.assign(m.num_dofs(), 0.125);
  m.state().a.assign(m.num_dofs(), -3.5);
  el->history = {1.0, 2.0, 3.0};
  const State saved = sys.save();
  const std::vector<double> f_saved = sys.external_force();

  sys.set_time(0.9);
  sys.apply_increment(dq, 0.5);
  m.state().v.assign(m.num_dofs(), 9.0);
  el->history = {7.0};
  sys.restore(saved);

  const State& now = m.state();
  EXPECT_EQ(now.t, saved.t);
  ASSERT_EQ(now.x.size(), saved.x.size());
  ASSERT_EQ(now.q.size(), saved.q.size());
  EXPECT_EQ(std::memcmp(now.x.data(), saved.x.data(), sizeof(double) * now.x.size()), 0);
  EXPECT_EQ(std::memcmp(now.q.data(), saved.q.data(), sizeof(double) * now.q.size()), 0);
  EXPECT_EQ(now.v, saved.v);
  EXPECT_EQ(now.a, saved.a);
  EXPECT_EQ(el->history, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(sys.external_force(), f_saved);
}

TEST(System, SetTimeTwiceAtTheSameTimeChangesNothing) {
  Model m;
  add_chain(m, "a", 2, 1.0, 6);
  m.add_constraint({5, make_linear(0.0, 0.7)});
  m.finalize();
  Timers timers;
  System sys(m, timers);
  sys.set_time(0.3);
  const std::vector<double> q = m.state().q;
  for (int i = 0; i < 10; ++i) sys.set_time(0.3);
  EXPECT_EQ(std::memcmp(q.data(), m.state().q.data(), sizeof(double) * q.size()), 0);
}

TEST(System, PrescribedRotationWithANonZeroInitialValueIsApplied) {
  // rz = 0.5 rad from the start (constant), and rx = 0.2 + 0.1 t on the other node: the value
  // at t is the rotation from the reference, as for prescribed translations (x = X + u(t)).
  Model m;
  add_chain(m, "a", 2, 1.0, 6);
  m.add_constraint({5, make_constant(0.5)});
  m.add_constraint({9, make_linear(0.2, 0.1)});
  m.finalize();
  Timers timers;
  System sys(m, timers);
  for (double t : {0.0, 1.0}) {
    sys.set_time(t);
    const auto q0 = so3::exp({0.0, 0.0, 0.5});
    const auto q1 = so3::exp({0.2 + 0.1 * t, 0.0, 0.0});
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(m.state().q[k], q0[k], 1e-15) << "t = " << t;
      EXPECT_NEAR(m.state().q[4 + k], q1[k], 1e-15) << "t = " << t;
    }
  }
}

TEST(System, GroupListingANodeTwiceAssemblesTheFullLocalTangent) {
  // A spring from node 2 to itself has E = 0 whatever the state: its local tangent
  // k [[I, -I], [-I, I]] sums to zero on node 2's block. Assembly must add all four blocks of
  // a group whose nodes repeat (the diagonal slot collects K_ii + K_jj + K_ij + K_ji).
  Model m;
  add_chain(m, "a", 3, 3.0, 3);
  for (int d = 0; d < 3; ++d) m.add_constraint({d, nullptr});
  auto pairs = std::make_unique<PairSprings>(5.0);
  pairs->add_pair(2, 2);
  m.add_interaction({"self", "pairs", {0}, std::move(pairs)});
  m.finalize();
  Timers timers;
  System sys(m, timers);
  m.state().x[6] = 2.5;
  sys.evaluate(true);
  EXPECT_EQ(sys.energy_parts()[1].second, 0.0);
  EXPECT_EQ(sys.internal_force()[3], 3.0 * 0.5);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(entry(sys.tangent(), i, i), 3.0) << i;  // the chain's k only
}

TEST(System, InteractionGroupsAreMappedWhenTheyFirstAddAndMatchGroupsThatAddedFromTheStart) {
  // An interaction's groups (contact candidates) get their scatter map at their first add,
  // since most candidates never touch. A group that starts adding at a later evaluation, with
  // no change of couplings, must land in the same slots as in a system where it added from the
  // first evaluation on; a group that stops adding leaves its slots at zero.
  const std::vector<std::pair<int, int>> pairs = {{0, 3}, {1, 4}, {2, 5}, {1, 5}, {4, 2}};
  auto build = [&](Model& m, PairSprings*& contact) {
    add_chain(m, "a", 6, 3.0, 3);
    for (int d = 0; d < 3; ++d) m.add_constraint({d, nullptr});
    auto springs = std::make_unique<PairSprings>(5.0);
    for (const auto& [a, b] : pairs) springs->add_pair(a, b);
    contact = springs.get();
    m.add_interaction({"contact", "pairs", {0}, std::move(springs)});
    m.finalize();
    for (std::size_t i = 0; i < m.state().x.size(); ++i) m.state().x[i] += 0.01 * double(i % 7) - 0.02;
  };
  Model late_model, early_model;
  PairSprings *late = nullptr, *early = nullptr;
  build(late_model, late);
  build(early_model, early);
  Timers timers;
  System late_sys(late_model, timers), early_sys(early_model, timers);

  for (std::size_t p = 0; p < pairs.size(); ++p) late->set_active(int(p), false);
  late_sys.evaluate(true);  // no pair adds: the chain's springs alone, the pairs' slots zero
  const SparseMatrix& K = late_sys.tangent();
  // Node 0 is held, so node 1's DOFs are equations 0-2 and node 4's 9-11.
  EXPECT_EQ(entry(K, 0, 9), 0.0);  // (ux1, ux4): coupled only by the pair 1-4
  EXPECT_EQ(entry(K, 0, 0), 6.0);  // node 1 between two chain springs

  late->set_active(1, true);  // pair 1-4 touches
  late_sys.evaluate(true);
  EXPECT_EQ(entry(K, 0, 9), -5.0);
  EXPECT_EQ(entry(K, 0, 0), 6.0 + 5.0);
  for (std::size_t p = 0; p < pairs.size(); ++p) late->set_active(int(p), true);
  late_sys.evaluate(true);
  early_sys.evaluate(true);
  EXPECT_EQ(late_sys.pattern_rebuilds(), 1);
  // The springs are linear, k [[I, -I], [-I, I]] per spring (chain k = 3, pairs k = 5), so
  // the whole tangent is known: every slot against it (node n's DOF d is equation 3 (n - 1) + d).
  std::vector<double> dense(15 * 15, 0.0);
  auto spring = [&](int a, int b, double k) {
    for (int d = 0; d < 3; ++d) {
      const int ia = a > 0 ? 3 * (a - 1) + d : -1, ib = 3 * (b - 1) + d;
      if (ia >= 0) dense[ia * 15 + ia] += k, dense[ia * 15 + ib] -= k, dense[ib * 15 + ia] -= k;
      dense[ib * 15 + ib] += k;
    }
  };
  for (int n = 0; n + 1 < 6; ++n) spring(n, n + 1, 3.0);
  for (const auto& [a, b] : pairs) spring(std::min(a, b), std::max(a, b), 5.0);
  for (int j = 0; j < K.n; ++j)
    for (int p = K.col_ptr[j]; p < K.col_ptr[j + 1]; ++p)
      EXPECT_EQ(K.value[p], dense[K.row[p] * 15 + j]) << "(" << K.row[p] << ", " << j << ")";
  const SparseMatrix& E = early_sys.tangent();
  ASSERT_EQ(K.row, E.row);
  ASSERT_EQ(K.col_ptr, E.col_ptr);
  for (int k = 0; k < K.nnz(); ++k) EXPECT_EQ(K.value[k], E.value[k]) << "slot " << k;
  for (int e = 0; e < late_model.num_equations(); ++e)
    EXPECT_EQ(late_sys.internal_force()[e], early_sys.internal_force()[e]) << e;

  late->set_active(1, false);
  late_sys.evaluate(true);
  EXPECT_EQ(entry(K, 0, 9), 0.0);
}
