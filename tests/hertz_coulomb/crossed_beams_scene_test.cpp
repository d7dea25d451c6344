// The plugin in a run: a beam pressed down by 2F onto a crossing fixed beam comes to rest
// at the Hertz overlap delta = (2F / k)^(2/3), k = 4/3 E* sqrt(r) (crossed cylinders of equal
// radius), with one contact record carrying 2F; without friction and sheets the quantities show
// no friction evaluation and no sheet–sheet search.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tendril/output.hpp"
#include "tendril/plugin_loader.hpp"
#include "tendril/scene.hpp"
#include "tendril/sink.hpp"
#include "tendril/system.hpp"
#include "tendril/timers.hpp"

#include "deep_barrier_law.hpp"

namespace {

const double r = 0.05, E = 1.0e7, nu = 0.3, F = 2.0;

// The upper beam at height z over the fixed lower one, pressed down by `force` per node times the
// time function `scale`; `options` end the interaction's map.
std::string crossed(const std::string& z, double force, const std::string& scale, const std::string& options) {
  return R"(
bodies:
  - name: lower
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0, 0]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: all}
  - name: upper
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0, -0.5, )" + z + "], [0, 0.5, " + z + R"(]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: [ux, uy, rx, ry, rz]}
    loads:
      - {all: true, force: [0, 0, -)" + tendril::format_double(force) + "], scale: " + scale + R"(}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]})" + options + "}\n";
}

std::string scene(const std::string& pairs = "{sheet_sheet: false}", const std::string& extra = "") {
  return crossed("0.09999", F, "{type: linear, slope: 1}", ", pairs: " + pairs + extra) + R"(
integrator: {type: static, method: load, steps: 5, tolerance: 1e-12}
# (The beams' own stiffness sets the solver's round-off floor, 1e-12 * max K_ii: E = 1e8 keeps it
# at 2e-7 of the load. Their bending does not enter: a capsule is the chord between nodes.)
)";
}

TEST(HertzCoulombScene, CrossedBeamsRestAtTheHertzOverlap) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  tendril::SceneOptions opt;
  opt.output_dir = (std::filesystem::temp_directory_path() / "tendril_hertz_coulomb_scene").string();
  auto s = tendril::load_scene_text(scene(), "crossed beams", opt, loader);
  tendril::run_scene(*s, loader, false);
  const double Estar = E / (2 * (1 - nu * nu));
  const double k = 4.0 / 3.0 * Estar * std::sqrt(r);
  const double load = 2 * F * s->model.state().t;  // the loads scale with t (= 1 at the end)
  const double delta = std::pow(load / k, 2.0 / 3.0);
  const auto& x = s->model.state().x;
  for (int node : {2, 3}) EXPECT_NEAR(2 * r - x[3 * node + 2], delta, 1e-6 * delta) << node;
  const auto& contact = *s->model.interactions()[0].model;
  const auto records = contact.contacts(s->model.view());
  ASSERT_EQ(records.size(), 1u);
  EXPECT_NEAR(records[0].normal_force, 2 * F, 1e-6 * F);
  EXPECT_NEAR(records[0].gap, -delta, 1e-6 * delta);
  EXPECT_FALSE(records[0].slipping);
  // On the lower beam's axis at the crossing, normal up towards the upper beam.
  EXPECT_NEAR(records[0].point[0], 0.0, 1e-12);
  EXPECT_NEAR(records[0].point[2], 0.0, 1e-12);
  EXPECT_NEAR(records[0].normal[2], 1.0, 1e-12);
  double friction = -1, ss = -1, ff = -1;
  for (const auto& [name, v] : contact.quantities(s->model.view())) {
    if (name == "friction_evaluations") friction = v;
    if (name == "searches_sheet_sheet") ss = v;
    if (name == "searches_filament_filament") ff = v;
  }
  EXPECT_EQ(friction, 0.0);
  EXPECT_EQ(ss, 0.0);
  EXPECT_GE(ff, 5.0);  // one search per step at least

  // The observers reuse the results accept_step computed at the accepted state, and only
  // there: pressed a further delta / 2, the records and the energy 2/5 k delta^(5/2) are the
  // deeper state's, and back at the accepted state they are its own again.
  auto energy_at = [&](const tendril::StateView& v) {
    for (const auto& [name, e] : contact.quantities(v))
      if (name == "contact_energy") return e;
    return -1.0;
  };
  const tendril::StateView accepted = s->model.view();
  std::vector<double> deeper(x.begin(), x.end());
  for (int node : {2, 3}) deeper[3 * node + 2] -= 0.5 * delta;
  tendril::StateView pressed = accepted;
  pressed.x = deeper.data();
  const double hertz = 0.4 * k * std::pow(delta, 2.5);
  EXPECT_NEAR(energy_at(pressed), 0.4 * k * std::pow(1.5 * delta, 2.5), 1e-5 * hertz);
  ASSERT_EQ(contact.contacts(pressed).size(), 1u);
  EXPECT_NEAR(contact.contacts(pressed)[0].gap, -1.5 * delta, 1e-6 * delta);
  EXPECT_NEAR(energy_at(accepted), hertz, 1e-5 * hertz);
  EXPECT_NEAR(contact.contacts(accepted)[0].gap, -delta, 1e-6 * delta);
}

}  // namespace

namespace {

// The upper beam, pressed down by 2F at the Hertz overlap, is dragged along the lower one by D
// in 20 load steps (its nodes' ux prescribed). The contact point slides along the lower beam,
// the contact keeps its stick spring across steps, and the friction dissipated is
// mu_d F_n (D - mu_d F_n / k_t) with F_n = 2F, k_t = 8 G* sqrt(r delta) (Mindlin).
TEST(HertzCoulombScene, DraggedBeamDissipatesMuDTimesNormalForceTimesSlip) {
  const double Estar = E / (2 * (1 - nu * nu));
  const double k = 4.0 / 3.0 * Estar * std::sqrt(r);
  const double delta = std::pow(2 * F / k, 2.0 / 3.0);
  const double D = 0.2, mu_s = 0.5, mu_d = 0.45;
  const std::string text = R"(
bodies:
  - name: lower
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0, 0]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: all}
  - name: upper
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.1, -0.5, )" + tendril::format_double(2 * r - delta) + R"(], [-0.1, 0.5, )" +
                           tendril::format_double(2 * r - delta) + R"(]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: [uy, rx, ry, rz]}
      - {all: true, prescribe: {dof: ux, value: {type: linear, slope: )" + tendril::format_double(D) + R"(}}}
    loads:
      - {all: true, force: [0, 0, -)" + tendril::format_double(F) + R"(], scale: 1.0}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}, friction: {mu_s: 0.5}}
integrator: {type: static, method: load, steps: 20, adaptive: false, tolerance: 1e-12}
)";
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  tendril::SceneOptions opt;
  opt.output_dir = (std::filesystem::temp_directory_path() / "tendril_hertz_coulomb_drag").string();
  auto s = tendril::load_scene_text(text, "dragged beam", opt, loader);
  tendril::run_scene(*s, loader, false);
  ASSERT_NEAR(s->model.state().x[3 * 2], -0.1 + D, 1e-12);
  const auto& contact = *s->model.interactions()[0].model;
  double dissipated = -1, slip = -1, evaluations = -1;
  for (const auto& [name, v] : contact.quantities(s->model.view())) {
    if (name == "dissipated_friction") dissipated = v;
    if (name == "slip") slip = v;
    if (name == "friction_evaluations") evaluations = v;
  }
  const double G = E / (2 * (1 + nu)), Gstar = G / (2 * (2 - nu));
  const double kt = 8 * Gstar * std::sqrt(r * delta), Fn = 2 * F;
  ASSERT_LT(mu_s * Fn / kt, D / 20) << "the contact must slip in the first step";
  EXPECT_NEAR(dissipated, mu_d * Fn * (D - mu_d * Fn / kt), 1e-6 * mu_d * Fn * D);
  EXPECT_EQ(slip, 1.0);
  EXPECT_GT(evaluations, 20.0);
}

// Takes what a contribution adds and drops it (the test looks at the committed history only).
class DiscardingSink : public tendril::LocalSink {
 public:
  DiscardingSink() { request_.tangent = true; }
  void add(int, const double*, const double*) override {}
  void add_energy(int, double) override {}
};

// accept_step reuses the results of the step's last evaluation when that was at the accepted
// state, and evaluates the pairs there otherwise. Beams in contact at the Hertz overlap, the
// upper one slid in a trial by `far` (past the stick limit mu_s F_n / k_t) or by `mid` (between
// mu_d F_n / k_t and it), two evaluations in either order and the accept at one of them: the
// dissipation is mu_d F_n times the slip beyond mu_d F_n / k_t whenever the contact slipped in
// an evaluation of the step (the slip latch), also when that evaluation was the last, at the
// accepted state; and nothing at `mid` when it never slipped.
TEST(HertzCoulombScene, AcceptReusesTheLastEvaluationOnlyAtTheAcceptedState) {
  const double Estar = E / (2 * (1 - nu * nu));
  const double k = 4.0 / 3.0 * Estar * std::sqrt(r);
  const double delta = std::pow(2 * F / k, 2.0 / 3.0);
  const double G = E / (2 * (1 + nu)), Gstar = G / (2 * (2 - nu));
  const double kt = 8 * Gstar * std::sqrt(r * delta), Fn = 2 * F, mu_s = 0.5, mu_d = 0.25;
  // (The states are set by hand: the upper beam's free uz and its zero load are never solved for.)
  const std::string text = crossed(tendril::format_double(2 * r - delta), 0.0, "1.0", ", friction: {mu_s: 0.5, mu_d: 0.25}") +
                           "integrator: {type: static, method: load, steps: 1}\n";
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  tendril::SceneOptions opt;
  opt.output_dir = (std::filesystem::temp_directory_path() / "tendril_hertz_coulomb_accept_reuse").string();
  auto s = tendril::load_scene_text(text, "beams in contact", opt, loader);
  auto& contact = *s->model.interactions()[0].model;
  const tendril::StateView start = s->model.view();
  const double far = 0.05, mid = 0.5 * (mu_s + mu_d) * Fn / kt;
  auto slid_by = [&](double d) {
    std::vector<double> x(start.x, start.x + 3 * start.num_nodes);
    for (int node : {2, 3}) x[3 * node] += d;
    return x;
  };
  const std::vector<double> x_far = slid_by(far), x_mid = slid_by(mid);
  tendril::StateView at_far = start, at_mid = start;
  at_far.x = x_far.data();
  at_mid.x = x_mid.data();
  DiscardingSink sink;
  const std::vector<double> before = contact.save_history();
  auto dissipated = [&](const tendril::StateView& first, const tendril::StateView& second, const tendril::StateView& accepted) {
    contact.load_history(before);
    contact.begin_step(start, tendril::StepContext{});
    contact.evaluate(first, sink);
    contact.evaluate(second, sink);
    contact.accept_step(accepted);
    std::map<std::string, double> q;
    for (const auto& [name, v] : contact.quantities(accepted)) q[name] = v;
    EXPECT_EQ(q["contacts_filament_filament"], 1.0);
    EXPECT_EQ(q["stick"] + q["slip"], 1.0);
    return q["dissipated_friction"];
  };
  const double sliding = mu_d * Fn;
  const double slid_far = sliding * (far - sliding / kt), slid_mid = sliding * (mid - sliding / kt);
  EXPECT_NEAR(dissipated(at_far, at_far, at_far), slid_far, 1e-6 * slid_far);    // reused
  EXPECT_NEAR(dissipated(start, at_far, at_far), slid_far, 1e-6 * slid_far);     // reused, latched by itself
  EXPECT_NEAR(dissipated(at_far, start, at_far), slid_far, 1e-6 * slid_far);     // evaluated anew
  EXPECT_NEAR(dissipated(at_far, at_mid, at_mid), slid_mid, 1e-6 * slid_mid);    // reused, latched before
  EXPECT_NEAR(dissipated(at_mid, at_far, at_mid), slid_mid, 1e-6 * slid_mid);    // evaluated anew, latched
  EXPECT_EQ(dissipated(start, at_mid, at_mid), 0.0);                             // reused, stuck
  EXPECT_EQ(dissipated(at_mid, start, at_mid), 0.0);                             // evaluated anew, stuck
}

// `pairs` as a list of pair types: the same rest state as the map form, and only the listed
// types searched; bad entries are input errors at the entry's line and key.
TEST(HertzCoulombScene, PairsAsAListSelectTheSearchedTypes) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  tendril::SceneOptions opt;
  opt.output_dir = (std::filesystem::temp_directory_path() / "tendril_hertz_coulomb_pairs").string();
  auto listed = tendril::load_scene_text(scene("[filament-filament]"), "listed", opt, loader);
  tendril::run_scene(*listed, loader, false);
  auto mapped = tendril::load_scene_text(scene(), "mapped", opt, loader);
  tendril::run_scene(*mapped, loader, false);
  EXPECT_EQ(listed->model.state().x, mapped->model.state().x);
  std::map<std::string, double> q;
  for (const auto& [name, v] : listed->model.interactions()[0].model->quantities(listed->model.view())) q[name] = v;
  EXPECT_EQ(q["searches_sheet_sheet"], 0.0);
  EXPECT_EQ(q["searches_filament_sheet"], 0.0);
  EXPECT_GE(q["searches_filament_filament"], 5.0);

  auto error_of = [&](const std::string& pairs) -> std::string {
    try {
      tendril::load_scene_text(scene(pairs), "bad.yaml", opt, loader);
    } catch (const tendril::InputError& e) {
      return e.where().file + ":" + std::to_string(e.where().line) + " " + e.where().key + ": " + e.reason();
    }
    return "no error";
  };
  const std::string unknown = error_of("[filament-filament, sheet_sheet]");
  EXPECT_EQ(unknown.rfind("bad.yaml:20 interactions.0.pairs: entry 1: 'sheet_sheet' is not allowed", 0), 0u) << unknown;
  const std::string twice = error_of("[filament-sheet, filament-sheet]");
  EXPECT_NE(twice.find("interactions.0.pairs: entry 1: 'filament-sheet' is listed twice"), std::string::npos) << twice;
  const std::string scalar = error_of("filament-sheet");
  EXPECT_NE(scalar.find("interactions.0.pairs: expected a list of strings"), std::string::npos) << scalar;
}

}  // namespace

// In implicit dynamics the velocities move with the positions, v = v_0 + c (x - x_0) with
// c = gamma/(beta h) (StateView::velocity_per_displacement): the interaction's tangent is the
// derivative of its force along that path, the dashpot's -df/dv times c included.
TEST(HertzCoulombScene, DashpotEntersTheTangentWithTheIntegratorsVelocityFactor) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  tendril::SceneOptions opt;
  opt.output_dir = (std::filesystem::temp_directory_path() / "tendril_hertz_coulomb_dashpot").string();
  auto s = tendril::load_scene_text(scene("{sheet_sheet: false}", ", damping: {coefficient: 50}"), "dashpot", opt, loader);
  tendril::Model& m = s->model;
  tendril::State& st = m.state();
  st.v.assign(m.num_dofs(), 0.0);
  st.a.assign(m.num_dofs(), 0.0);
  for (int node : {2, 3}) {
    st.x[3 * node + 2] = 0.0998;                  // overlap 2e-4
    st.v[m.node_first_dof(node) + 2] = -0.01;     // approaching: the dashpot pushes back
  }
  auto tangent_and_fd = [&](double c, double& K, double& fd) {
    st.velocity_per_displacement = c;
    tendril::Timers timers;
    tendril::System sys(m, timers);
    sys.begin_step();
    sys.evaluate(true);
    const int dof = m.node_first_dof(2) + 2, e = m.equation(dof);
    const tendril::SparseMatrix& T = sys.tangent();
    K = T.value[T.find(e, e)];
    const double eps = 1e-9;
    std::vector<double> g[2];
    for (int side = 0; side < 2; ++side) {
      const double d = side ? -eps : eps;
      st.x[3 * 2 + 2] += d, st.v[dof] += c * d;
      sys.evaluate(false);
      g[side] = sys.internal_force();
      st.x[3 * 2 + 2] -= d, st.v[dof] -= c * d;
    }
    fd = (g[0][e] - g[1][e]) / (2 * eps);
  };
  double K0, fd0, K1, fd1;
  tangent_and_fd(0.0, K0, fd0);
  tangent_and_fd(2.0e3, K1, fd1);
  EXPECT_NEAR(K0, fd0, 1e-5 * std::abs(fd0));
  EXPECT_NEAR(K1, fd1, 1e-5 * std::abs(fd1));
  // The dashpot's part is not small here (eta c = 1e5 N/m against a Hertz stiffness of ~3e4).
  EXPECT_GT(K1 - K0, 0.5 * K0);
  std::filesystem::remove_all(opt.output_dir);
}

// A skin_max below the skin is an input error at skin_max's line and key.
TEST(HertzCoulombScene, ASkinMaxBelowTheSkinIsAnInputError) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  std::string where;
  try {
    tendril::load_scene_text(scene("[filament-filament]", ", skin: 0.01, skin_max: 0.001"), "bad.yaml",
                             tendril::SceneOptions{}, loader);
  } catch (const tendril::InputError& e) {
    where = e.where().file + ":" + std::to_string(e.where().line) + " " + e.where().key + ": " + e.reason();
  }
  EXPECT_EQ(where.rfind("bad.yaml:20 interactions.0.skin_max: skin_max (0.001000 m) is smaller than skin", 0), 0u) << where;
}

namespace {

// Pressed by three times the load Hertz's law holds with the centre lines touching (overlap
// 2r), the upper beam comes to rest short of the lower one's axis, where Hertz's force and the
// deep barrier's carry the load (deep_barrier_law.hpp: the barrier from overlap r/2 on). The
// load grows from what the starting overlap r/2 holds. Without the barrier this load has no
// rest state: the beams would pass through each other.
TEST(HertzCoulombScene, CrossedBeamsPressedBeyondHertzsReachRestOnTheDeepBarrier) {
  const double Estar = E / (2 * (1 - nu * nu)), k = 4.0 / 3.0 * Estar * std::sqrt(r);
  const hc_test::DeepLaw law{k, 2 * r, 0.5 * r};
  const double load = 3 * k * std::pow(law.offset, 1.5), delta = law.overlap_for(load);
  ASSERT_GT(delta, law.delta0);  // on the barrier
  const double start = law.force(law.delta0) / load;  // the load factor at the starting overlap

  const std::string text = crossed("0.075", 0.5 * load,
                                   "{type: linear, value0: " + tendril::format_double(start) +
                                       ", slope: " + tendril::format_double(1 - start) + "}",
                                   ", admissibility: {check: false}") +
                           R"(
integrator: {type: static, method: load, steps: 20, tolerance: 1e-12}
)";
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  tendril::SceneOptions opt;
  opt.output_dir = (std::filesystem::temp_directory_path() / "tendril_hertz_coulomb_deep").string();
  auto s = tendril::load_scene_text(text, "deep crossed beams", opt, loader);
  tendril::run_scene(*s, loader, false);
  ASSERT_NEAR(s->model.state().t, 1.0, 1e-12);
  const auto& x = s->model.state().x;
  for (int node : {2, 3}) EXPECT_NEAR(law.offset - x[3 * node + 2], delta, 1e-6 * delta) << node;
  EXPECT_GT(x[3 * 2 + 2], 0.05 * law.d_hat()) << "the axes stay apart";
  const auto records = s->model.interactions()[0].model->contacts(s->model.view());
  ASSERT_EQ(records.size(), 1u);
  EXPECT_NEAR(records[0].normal_force, load, 1e-6 * load);
}

}  // namespace
