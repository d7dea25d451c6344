// Ties in Model and System on hand-built spring models: the tied system's force, tangent,
// loads and reactions must be T^T of the untied model's (T written out from the ties), slaves
// must follow their masters, and bad ties must be refused with a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "test_contributions.hpp"
#include "tendril/error.hpp"
#include "tendril/model.hpp"
#include "tendril/system.hpp"
#include "tie_algebra.hpp"

using namespace tendril;
using namespace tendril::test;
using namespace tie_test;

namespace {

Mesh chain(int n, double y) {
  Mesh m;
  for (int i = 0; i < n; ++i) m.nodes.push_back({double(i), y, 0.0});
  for (int i = 0; i + 1 < n; ++i) m.cells.insert(m.cells.end(), {i, i + 1});
  return m;
}

void add_chain(Model& model, const std::string& name, int n, double k, int dofs, double y) {
  static const Params none;
  const Mesh m = chain(n, y);
  model.add_body(name, "spring", m, std::make_unique<SpringElement>(ElementArgs{none, m, model.num_nodes(), name}, k, Vec3{1, 0, 0}, dofs));
}

// Bodies a (nodes 0-2), b (3-5), both 3 DOFs, c (6-7) with rotations. Held: a's node 0,
// c's rotations (they carry no energy) and node 7 ux, uy; the ties below hold the rest.
// DOF of (node, component): nodes 0-5 have 3 DOFs, 6-7 six.
Model springs() {
  Model m;
  add_chain(m, "a", 3, 2.0, 3, 0.0);
  add_chain(m, "b", 3, 3.0, 3, 1.0);
  add_chain(m, "c", 2, 5.0, 6, 2.0);
  for (int k = 0; k < 3; ++k) m.add_constraint({k, nullptr});
  for (int k = 3; k < 6; ++k) {
    m.add_constraint({18 + k, nullptr});
    m.add_constraint({24 + k, nullptr});
  }
  m.add_constraint({24, nullptr});
  m.add_constraint({25, nullptr});
  return m;
}

int dof(int node, int k) { return node < 6 ? 3 * node + k : 18 + 6 * (node - 6) + k; }

// Weights, a chain (node 4 uy through node 3 uy), a fixed master (node 0 uz), an offset, and
// a translation of a node with rotations.
void add_ties(Model& m) {
  m.add_tie({{3, 0}, {{1, 0, 0.5}, {2, 0, 0.5}}, nullptr, {}});
  m.add_tie({{3, 1}, {{1, 1, 1.0}}, nullptr, {}});
  m.add_tie({{4, 1}, {{3, 1, -1.0}, {2, 1, 0.3}}, nullptr, {}});
  m.add_tie({{6, 2}, {{0, 2, 2.0}, {7, 2, 0.25}}, nullptr, {}});
  m.add_tie({{5, 2}, {{2, 2, 1.0}}, make_linear(0.0, 0.1), {}});
}

struct Pair {
  Model untied = springs(), tied = springs();
  Timers tu, tt;
  std::unique_ptr<System> su, st;
  Pair() {
    add_ties(tied);
    untied.finalize();
    tied.finalize();
    su = std::make_unique<System>(untied, tu);
    st = std::make_unique<System>(tied, tt);
    // A general state of the tied model, copied to the untied one (its slaves included).
    std::vector<double> dq(tied.num_equations());
    for (int e = 0; e < int(dq.size()); ++e) dq[e] = 0.1 * std::sin(1.3 * e + 0.4);
    st->apply_increment(dq);
    st->set_time(0.7);
    su->set_time(0.7);
    untied.state().x = tied.state().x;
    untied.state().q = tied.state().q;
  }
};

double u(const Model& m, int node, int k) { return m.state().x[3 * node + k] - m.reference_positions()[3 * node + k]; }

}  // namespace

TEST(TieSystem, SlavesHaveNoEquationAndFollowTheirMasters) {
  Pair p;
  const Model& m = p.tied;
  EXPECT_EQ(m.num_equations(), p.untied.num_equations() - 5);
  for (const auto& [node, k] : {std::pair{3, 0}, {3, 1}, {4, 1}, {6, 2}, {5, 2}}) {
    EXPECT_EQ(m.equation(dof(node, k)), -1);
    EXPECT_GE(m.slave_tie(dof(node, k)), 0);
  }
  EXPECT_EQ(m.slave_tie(dof(1, 0)), -1);
  // The chain is substituted: node 4 uy = -node 1 uy + 0.3 node 2 uy.
  const auto& r = m.resolved_ties()[m.slave_tie(dof(4, 1))];
  ASSERT_EQ(r.masters.size(), 2u);
  EXPECT_EQ(r.masters[0], (std::pair{dof(1, 1), -1.0}));
  EXPECT_EQ(r.masters[1], (std::pair{dof(2, 1), 0.3}));
  EXPECT_NEAR(u(m, 3, 0), 0.5 * u(m, 1, 0) + 0.5 * u(m, 2, 0), 1e-15);
  EXPECT_NEAR(u(m, 3, 1), u(m, 1, 1), 1e-15);
  EXPECT_NEAR(u(m, 4, 1), -u(m, 1, 1) + 0.3 * u(m, 2, 1), 1e-15);
  EXPECT_NEAR(u(m, 6, 2), 0.25 * u(m, 7, 2), 1e-15);  // node 0 uz is held at zero
  EXPECT_NEAR(u(m, 5, 2), u(m, 2, 2) + 0.07, 1e-15);  // offset 0.1 t at t = 0.7
  EXPECT_NE(u(m, 1, 0), 0.0);
  // Moving time moves the offset only.
  const double before = u(m, 5, 2);
  p.st->set_time(1.2);
  EXPECT_NEAR(u(m, 5, 2), before + 0.05, 1e-15);
  // save/restore keeps the slaves consistent.
  const State s = p.st->save();
  std::vector<double> dq(m.num_equations(), 0.01);
  p.st->apply_increment(dq, -2.0);
  EXPECT_NEAR(u(m, 3, 0), 0.5 * u(m, 1, 0) + 0.5 * u(m, 2, 0), 1e-15);
  p.st->restore(s);
  EXPECT_NEAR(u(m, 5, 2), before + 0.05, 1e-15);
}

TEST(TieSystem, ForceTangentAndEnergyAreTheUntiedOnesTransformedByT) {
  Pair p;
  p.su->evaluate(true);
  p.st->evaluate(true);
  const Dense T = tie_matrix(p.untied, p.tied);
  EXPECT_NEAR(p.st->energy(), p.su->energy(), 1e-14);
  const auto g = tt_times(T, p.su->internal_force());
  ASSERT_EQ(g.size(), p.st->internal_force().size());
  for (std::size_t e = 0; e < g.size(); ++e) EXPECT_NEAR(p.st->internal_force()[e], g[e], 1e-13) << e;
  expect_matrix_near(dense(p.st->tangent()), tt_a_t(T, dense(p.su->tangent())), 1e-14, "T^T K T");
  // Reactions: the fixed master node 0 uz also carries twice the slave's force.
  const auto& gu = p.su->internal_force_all_dofs();
  const auto& gt = p.st->internal_force_all_dofs();
  EXPECT_NEAR(gt[dof(0, 2)], gu[dof(0, 2)] + 2.0 * gu[dof(6, 2)], 1e-13);
  EXPECT_EQ(gt[dof(6, 2)], 0.0);
}

TEST(TieSystem, LoadsOnSlavesGoToTheMasters) {
  Model untied = springs(), tied = springs();
  add_ties(tied);
  for (Model* m : {&untied, &tied}) {
    m->add_load({dof(3, 0), 10.0, nullptr});
    m->add_load({dof(4, 1), 7.0, make_linear(0.0, 1.0)});
    m->add_load({dof(6, 2), 3.0, nullptr});
    m->add_load({dof(1, 0), 1.0, nullptr});
    m->finalize();
  }
  Timers t1, t2;
  System su(untied, t1), st(tied, t2);
  su.set_time(2.0);
  st.set_time(2.0);
  const Dense T = tie_matrix(untied, tied);
  const auto f = tt_times(T, su.external_force());
  const auto fr = tt_times(T, su.external_force_rate());
  const auto rate = st.external_force_rate();
  for (std::size_t e = 0; e < f.size(); ++e) {
    EXPECT_NEAR(st.external_force()[e], f[e], 1e-14) << e;
    EXPECT_NEAR(rate[e], fr[e], 1e-14) << e;
  }
  // By hand: node 1 ux has its own 1 and half of the 10; node 1 uy gets -1 x (7 t) through
  // the chain node 4 uy = -node 3 uy + ..., node 3 uy = node 1 uy.
  EXPECT_NEAR(st.external_force()[tied.equation(dof(1, 0))], 6.0, 1e-14);
  EXPECT_NEAR(st.external_force()[tied.equation(dof(1, 1))], -14.0, 1e-14);
}

TEST(TieSystem, NewtonOnTheTiedSystemSolvesItInOneStep) {
  // Linear springs: one Newton step from any state must reach equilibrium under the loads,
  // which checks that residual, tangent and the slave update belong together.
  Model m = springs();
  add_ties(m);
  m.add_load({dof(5, 0), 4.0, nullptr});
  m.add_load({dof(3, 0), -2.0, nullptr});
  m.add_load({dof(7, 1), 1.5, nullptr});
  m.finalize();
  Timers t;
  System s(m, t);
  s.set_time(0.5);
  s.evaluate(true);
  ASSERT_TRUE(s.factorize(s.tangent()).ok);
  std::vector<double> dq;
  s.solve(s.residual(), dq);
  s.apply_increment(dq);
  s.evaluate(false);
  for (double r : s.residual()) EXPECT_NEAR(r, 0.0, 1e-12);
}

// --- refused ties ---

namespace {

std::string finalize_error(void (*edit)(Model&)) {
  Model m = springs();
  edit(m);
  try {
    m.finalize();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(TieSystem, RefusesRotationsFixedSlavesDoubleSlavesCyclesAndEmptyTies) {
  EXPECT_NE(finalize_error([](Model& m) { m.add_tie({{7, 3}, {{6, 0, 1.0}}, nullptr, {}}); }).find("translations only"), std::string::npos);
  EXPECT_NE(finalize_error([](Model& m) { m.add_tie({{1, 0}, {{6, 4, 1.0}}, nullptr, {}}); }).find("translations only"), std::string::npos);
  const std::string fixed = finalize_error([](Model& m) { m.add_tie({{0, 1}, {{1, 1, 1.0}}, nullptr, {}}); });
  EXPECT_NE(fixed.find("body 'a' node 0 uy is both the slave of a tie and fixed or prescribed"), std::string::npos) << fixed;
  const std::string twice = finalize_error([](Model& m) {
    m.add_tie({{1, 0}, {{2, 0, 1.0}}, nullptr, {}});
    m.add_tie({{1, 0}, {{3, 0, 1.0}}, nullptr, {}});
  });
  EXPECT_NE(twice.find("slave of two ties"), std::string::npos) << twice;
  const std::string cycle = finalize_error([](Model& m) {
    m.add_tie({{1, 0}, {{2, 0, 1.0}}, nullptr, {}});
    m.add_tie({{2, 0}, {{4, 0, 0.5}}, nullptr, {}});
    m.add_tie({{4, 0}, {{1, 0, 1.0}, {5, 0, 1.0}}, nullptr, {}});
  });
  EXPECT_NE(cycle.find("cycle"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("body 'a' node 1 ux"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("body 'b' node 1 ux"), std::string::npos) << cycle;
  const std::string self = finalize_error([](Model& m) { m.add_tie({{1, 0}, {{1, 0, 0.5}}, nullptr, {}}); });
  EXPECT_NE(self.find("cycle"), std::string::npos) << self;
  EXPECT_NE(finalize_error([](Model& m) { m.add_tie({{1, 0}, {}, nullptr, {}}); }).find("at least one master"), std::string::npos);
  EXPECT_NE(finalize_error([](Model& m) { m.add_tie({{1, 0}, {{99, 0, 1.0}}, nullptr, {}}); }).find("outside the model"), std::string::npos);
}
