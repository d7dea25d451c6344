// The rigid wall's Hertz–Kelvin–Voigt–Coulomb law in scene runs, against closed forms:
//  - a short truss filament lying across an inclined plane under gravity sticks while
//    tan(theta) <= mu_s (its displacement along the slope stays below the stick spring's
//    static stretch m g sin(theta) / k_t, Mindlin's k_t = 8 G* sqrt(r delta)) and slides with
//    the acceleration g (sin(theta) - mu_d cos(theta)) above it (g sin(theta) with mu_s = 0,
//    which runs no friction code);
//  - a filament pressed on a plane and dragged along it dissipates mu_d F_n times its slip
//    (the drag minus the spring's final stretch mu_d F_n / k_t);
//  - a beam pressed into an elastic plane: F = 4/3 E* sqrt(r) delta^(3/2) per node (a sphere
//    of the section radius on a flat wall, R* = r), with E* from the beam's own material;
//  - a sliding run resumed from a checkpoint is bit-identical to the uninterrupted one.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <tendril/error.hpp>
#include <tendril/format.hpp>
#include <tendril_test/recording_run.hpp>

namespace {

using tendril::format_double;

constexpr double g = 9.81;
constexpr double E = 1.0e7, nu = 1.0 / 3.0, rho = 1000, r = 0.01, Le = 0.02;
const double A = M_PI * r * r;
const double m_end = rho * A * Le / 2, m_mid = rho * A * Le;          // lumped node masses
const double k_hertz = 4.0 / 3.0 * E / (1 - nu * nu) * std::sqrt(r);  // rigid wall, R* = r
const double G_star = E / (2 * (1 + nu)) / (2 - nu);                  // Mindlin, rigid wall

struct Scene {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  std::unique_ptr<tendril::LoadedScene> scene;
  explicit Scene(const std::string& yaml) { scene = tendril::load_scene_text(yaml, "test.yaml", tendril::SceneOptions{}, loader); }
  std::unique_ptr<tendril::testing::RecordingRun> run(const std::string& dir, tendril::testing::RecordingRun::Probe probe = nullptr,
                                                       int stop_after = -1) {
    auto rr = std::make_unique<tendril::testing::RecordingRun>(scene->model, dir, std::move(probe));
    rr->stop_after = stop_after;
    scene->integrator->run(*rr);
    return rr;
  }
  double quantity(const std::string& name) const {
    for (const auto& [n, v] : scene->model.interactions()[0].model->quantities(scene->model.view()))
      if (n == name) return v;
    return NAN;
  }
};

std::string dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("tendril_rigid_wall_" + name)).string();
}

std::string vec(double a, double b, double c) {
  return "[" + format_double(a) + ", " + format_double(b) + ", " + format_double(c) + "]";
}

// A 3-bar truss along y resting on the plane through the origin with normal n = (sin t, 0, cos t)
// at the Hertz overlap that carries its weight. The weight's part normal to the plane acts from
// the start; its part down the slope, along d = (cos t, 0, -sin t), ramps up over 0.05 s (slowly
// against the contact's periods of a few ms, so the stick spring is loaded without overshoot)
// and then holds: from then on each node carries its full weight (0, 0, -m g).
std::string incline(double theta, double mu_s, const std::string& integrator) {
  const double s = std::sin(theta), c = std::cos(theta);
  std::string nodes, loads;
  for (int i = 0; i < 4; ++i) {
    const double m = i == 0 || i == 3 ? m_end : m_mid;
    const double h = r - std::pow(m * g * c / k_hertz, 2.0 / 3.0), y = (i - 1.5) * Le;
    nodes += (i ? ", " : "") + vec(h * s, y, h * c);
  }
  for (const auto& [list, m] : {std::pair{"[0, 3]", m_end}, std::pair{"[1, 2]", m_mid}}) {
    loads += "      - {nodes: " + std::string(list) + ", force: " + vec(-m * g * c * s, 0, -m * g * c * c) + "}\n";
    loads += "      - {nodes: " + std::string(list) + ", force: " + vec(m * g * s * c, 0, -m * g * s * s) +
             ", scale: {type: table, points: [[0, 0], [0.05, 1], [10, 1]]}}\n";
  }
  return R"(
bodies:
  - name: filament
    element: truss
    material: {E: )" + format_double(E) + ", density: " + format_double(rho) + R"(}
    section: {A: )" + format_double(A) + R"(}
    mesh: {generator: explicit, nodes: [)" + nodes + R"(], cells: [[0, 1], [1, 2], [2, 3]]}
    loads:
)" + loads + R"(interactions:
  - type: rigid_cavity
    shape: plane
    plane: {point: [0, 0, 0], normal: )" + vec(s, 0, c) + R"(}
    friction: {mu_s: )" + format_double(mu_s) + R"(}
    damping: {restitution: 0.3}
integrator: )" + integrator + "\n";
}

// Displacement down the slope of every node at every recorded step (with the step's time).
struct SlopeTrack {
  std::vector<double> t;
  std::vector<std::vector<double>> s;  // per step, per node
};
tendril::testing::RecordingRun::Probe track(SlopeTrack& tr, double theta) {
  return [&tr, theta](const tendril::Model& m, const tendril::StepInfo&) {
    const auto& st = m.state();
    std::vector<double> row;
    for (int n = 0; n < m.num_nodes(); ++n) {
      const double dx = st.x[3 * n] - m.reference_positions()[3 * n];
      const double dz = st.x[3 * n + 2] - m.reference_positions()[3 * n + 2];
      row.push_back(dx * std::cos(theta) - dz * std::sin(theta));
    }
    tr.t.push_back(st.t);
    tr.s.push_back(row);
  };
}

// Least-squares fit s(t) = c0 + c1 t + a t^2 / 2 over t >= t0; returns a.
double fitted_acceleration(const SlopeTrack& tr, int node, double t0) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    if (tr.t[k] < t0) continue;
    const Eigen::Vector3d phi(1, tr.t[k], 0.5 * tr.t[k] * tr.t[k]);
    M += phi * phi.transpose();
    b += phi * tr.s[k][node];
  }
  return M.ldlt().solve(b)[2];
}

const std::string newmark = "{type: newmark, dt: 2.0e-4, adaptive: false, t_end: 0.15}";

TEST(RigidWallFriction, FilamentOnAnInclineSticksWhileTanThetaIsBelowMuS) {
  const double mu_s = 0.5, theta = std::atan(0.9 * mu_s);
  Scene sc(incline(theta, mu_s, newmark));
  SlopeTrack tr;
  sc.run(dir("stick"), track(tr, theta));
  ASSERT_NEAR(tr.t.back(), 0.15, 1e-9);
  // The stick spring's static stretch under the node's weight component down the slope.
  for (int n = 0; n < 4; ++n) {
    const double m = n == 0 || n == 3 ? m_end : m_mid;
    const double delta = std::pow(m * g * std::cos(theta) / k_hertz, 2.0 / 3.0);
    const double k_t = 8 * G_star * std::sqrt(r * delta);
    const double stretch = m * g * std::sin(theta) / k_t;
    double worst = 0;
    for (std::size_t k = 0; k < tr.t.size(); ++k) worst = std::max(worst, std::fabs(tr.s[k][n]));
    EXPECT_LT(worst, 1.5 * stretch) << "node " << n;
    EXPECT_NEAR(tr.s.back()[n], stretch, 0.05 * stretch) << "node " << n;  // at rest on its spring
  }
  EXPECT_EQ(sc.quantity("slip"), 0.0);
  EXPECT_EQ(sc.quantity("stick"), 4.0);
  EXPECT_GT(sc.quantity("friction_evaluations"), 0.0);
}

TEST(RigidWallFriction, FilamentOnASteeperInclineSlidesWithTheDynamicCoefficient) {
  const double mu_s = 0.5, mu_d = 0.9 * mu_s, theta = std::atan(0.8);
  Scene sc(incline(theta, mu_s, newmark));
  SlopeTrack tr;
  sc.run(dir("slide"), track(tr, theta));
  const double expected = g * (std::sin(theta) - mu_d * std::cos(theta));
  for (int n = 0; n < 4; ++n) EXPECT_NEAR(fitted_acceleration(tr, n, 0.06), expected, 1e-3 * expected) << "node " << n;
  EXPECT_EQ(sc.quantity("slip"), 4.0);
  EXPECT_GT(sc.quantity("dissipated_friction"), 0.0);
}

TEST(RigidWallFriction, WithoutStaticFrictionTheFilamentSlidesFreelyAndNoFrictionIsEvaluated) {
  const double theta = std::atan(0.3);
  Scene sc(incline(theta, 0.0, newmark));
  SlopeTrack tr;
  sc.run(dir("frictionless"), track(tr, theta));
  const double expected = g * std::sin(theta);
  for (int n = 0; n < 4; ++n) EXPECT_NEAR(fitted_acceleration(tr, n, 0.06), expected, 1e-3 * expected) << "node " << n;
  EXPECT_EQ(sc.quantity("friction_evaluations"), 0.0);
  EXPECT_EQ(sc.quantity("dissipated_friction"), 0.0);
  EXPECT_EQ(sc.quantity("contacts"), 4.0);
}

TEST(RigidWallFriction, DraggedFilamentDissipatesMuDFnTimesTheSlip) {
  // Three nodes along x, each pressed down by F at the overlap that carries it, dragged by D
  // along x in 50 static increments (every node slips in every increment).
  const double F = 1.0, D = 0.05, mu_s = 0.5, mu_d = 0.4;
  const double delta = std::pow(F / k_hertz, 2.0 / 3.0);
  std::string nodes;
  for (int i = 0; i < 3; ++i) nodes += (i ? ", " : "") + vec(i * Le, 0, r - delta);
  Scene sc(R"(
bodies:
  - name: filament
    element: truss
    material: {E: )" + format_double(E) + R"(}
    section: {A: )" + format_double(A) + R"(}
    mesh: {generator: explicit, nodes: [)" + nodes + R"(], cells: [[0, 1], [1, 2]]}
    boundary:
      - {all: true, fix: [uy]}
      - {all: true, prescribe: {dof: ux, value: {type: linear, value0: 0, slope: )" + format_double(D) + R"(}}}
    loads:
      - {all: true, force: [0, 0, )" + format_double(-F) + R"(]}
interactions:
  - {type: rigid_cavity, shape: plane, friction: {mu_s: )" + format_double(mu_s) + ", mu_d: " + format_double(mu_d) + R"(}}
integrator: {type: static, steps: 50, adaptive: false, tolerance: 1e-12}
)");
  sc.run(dir("drag"));
  ASSERT_NEAR(sc.scene->model.state().t, 1.0, 1e-12);
  const double k_t = 8 * G_star * std::sqrt(r * delta);
  const double slip = D - mu_d * F / k_t;  // the anchors trail the nodes by the spring's stretch
  const double expected = 3 * mu_d * F * slip;
  EXPECT_NEAR(sc.quantity("dissipated_friction"), expected, 1e-6 * expected);
  EXPECT_EQ(sc.quantity("slip"), 3.0);
}

TEST(RigidWallHertz, BeamOnAnElasticPlaneFollowsTheThreeHalvesLaw) {
  // A reissner_beam (E, nu from its own material) on a plane of another material: per node
  // F = 4/3 E* sqrt(r) delta^(3/2), 1/E* = (1 - nu_b^2)/E_b + (1 - nu_w^2)/E_w.
  const double Eb = 1.0e7, nub = 0.3, Ew = 2.0e7, nuw = 0.25, Fmax = 1.0;
  const double Estar = 1.0 / ((1 - nub * nub) / Eb + (1 - nuw * nuw) / Ew);
  const double k = 4.0 / 3.0 * Estar * std::sqrt(r);
  Scene sc(R"(
bodies:
  - name: beam
    element: reissner_beam
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.01}
    mesh: {generator: explicit, nodes: [[0, 0, 0.009999], [0.02, 0, 0.009999]], cells: [[0, 1]]}
    boundary:
      - {all: true, fix: [ux, uy, rx, ry, rz]}
    loads:
      - {all: true, force: [0, 0, )" + format_double(-Fmax) + R"(], scale: {type: linear, value0: 0, slope: 1}}
interactions:
  - {type: rigid_cavity, shape: plane, wall: {E: 2.0e7, nu: 0.25}}
integrator: {type: static, steps: 8, adaptive: false, tolerance: 1e-13}
)");
  std::vector<double> force, indentation;
  sc.run(dir("hertz"), [&](const tendril::Model& m, const tendril::StepInfo&) {
    if (m.state().t <= 0) return;
    force.push_back(Fmax * m.state().t);
    indentation.push_back(r - m.state().x[2]);
  });
  ASSERT_EQ(force.size(), 8u);
  for (std::size_t i = 0; i < force.size(); ++i)
    EXPECT_NEAR(force[i], k * std::pow(indentation[i], 1.5), 1e-7 * force[i]) << "load step " << i;
  // The exponent from the first and last steps (a factor 8 in load).
  const double slope = std::log(force.back() / force.front()) / std::log(indentation.back() / indentation.front());
  EXPECT_NEAR(slope, 1.5, 1e-6);
}

TEST(RigidWallFriction, ResumedSlidingRunContinuesToTheBit) {
  const double theta = std::atan(0.8);
  const std::string run = "{type: newmark, dt: 2.0e-4, adaptive: false, t_end: 0.06";
  Scene a(incline(theta, 0.5, run + "}"));
  a.run(dir("resume_whole"));
  Scene b(incline(theta, 0.5, run + "}"));
  b.run(dir("resume_first"), nullptr, 170);
  const std::string cp = dir("resume_first") + "/checkpoint.txt";
  ASSERT_TRUE(std::filesystem::exists(cp));
  Scene c(incline(theta, 0.5, run + ", resume_from: " + cp + "}"));
  c.run(dir("resume_second"));
  const auto& sa = a.scene->model.state();
  const auto& sc = c.scene->model.state();
  EXPECT_NEAR(sa.t, 0.06, 1e-12);
  EXPECT_EQ(sa.t, sc.t);
  EXPECT_EQ(sa.x, sc.x);
  EXPECT_EQ(sa.v, sc.v);
  EXPECT_EQ(a.quantity("dissipated_friction"), c.quantity("dissipated_friction"));
  EXPECT_EQ(a.quantity("dissipated_damping"), c.quantity("dissipated_damping"));
  EXPECT_GT(a.quantity("dissipated_friction"), 0.0);
}

class NullSink final : public tendril::LocalSink {
 public:
  void add(int, const double*, const double*) override {}
  void add_energy(int, double) override {}
};

TEST(RigidWallFriction, TrialsLeaveTheCommittedAnchorsAndARejectRestoresThemExactly) {
  const double theta = std::atan(0.3);
  Scene sc(incline(theta, 0.5, newmark));
  tendril::Model& model = sc.scene->model;
  tendril::ContactModel& wall = *model.interactions()[0].model;
  wall.begin_step(model.view(), {});
  wall.accept_step(model.view());  // every node in contact, stuck where it rests
  const std::vector<double> committed = wall.save_history();
  // Dissipated totals, count, 4 x (node, anchor, sliding); friction evaluations, count, and the
  // 4 points acting in the accepted state x (node, lag, history, orientation at the step's beginning).
  ASSERT_EQ(committed.size(), 3u + 4u * 5u + 2u + 4u * (1u + 6u + 4u + 4u));
  wall.begin_step(model.view(), {});
  const tendril::State start = model.state();
  for (int n = 0; n < 4; ++n) {  // a trial 1 mm down the slope: every node slips
    model.state().x[3 * n] += 1e-3 * std::cos(theta);
    model.state().x[3 * n + 2] -= 1e-3 * std::sin(theta);
  }
  // Entry 23 counts the friction evaluations, work done rather than history: a trial adds to
  // it, a rejected step's restore keeps it, a resumed run continues it.
  constexpr std::size_t evaluations = 3 + 4 * 5;
  auto without_count = [&](std::vector<double> h) {
    h.erase(h.begin() + evaluations);
    return h;
  };
  NullSink sink;
  wall.evaluate(model.view(), sink);
  EXPECT_EQ(without_count(wall.save_history()), without_count(committed));  // a trial changes nothing committed
  EXPECT_EQ(wall.save_history()[evaluations], committed[evaluations] + 4);
  EXPECT_EQ(sc.quantity("slip"), 4.0);
  wall.accept_step(model.view());
  const std::vector<double> moved = wall.save_history();
  EXPECT_NE(moved, committed);
  EXPECT_GT(moved[0], 0.0);  // friction dissipated
  // What the kernel does on a rejected step: the state and the committed history come back.
  model.state() = start;
  wall.load_history(committed);
  EXPECT_EQ(without_count(wall.save_history()), without_count(committed));
  EXPECT_EQ(wall.save_history()[evaluations], committed[evaluations] + 4);
  wall.begin_step(model.view(), {});
  EXPECT_EQ(sc.quantity("slip"), 0.0);
  EXPECT_EQ(sc.quantity("stick"), 4.0);
}

TEST(RigidWallMaterial, ABodyWithoutAContactMaterialIsAnInputErrorUnlessTheSceneGivesOne) {
  const std::string scene = R"(
bodies:
  - name: rod
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0, 0, 0.01], [0.02, 0, 0.01]], cells: [[0, 1]]}
    section: {type: general, r: 0.01, EA: 1.0e5, EI1: 1.0, EI2: 1.0, GJ: 1.0, kGA: 1.0e5}
interactions:
  - {type: rigid_cavity, shape: plane)";
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  try {
    tendril::load_scene_text(scene + "}\nintegrator: {type: static}\n", "rod.yaml", tendril::SceneOptions{}, loader);
    FAIL() << "loaded a wall contact without a material for 'rod'";
  } catch (const tendril::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'rod'"), std::string::npos) << what;
    EXPECT_NE(what.find("material.E"), std::string::npos) << what;
    EXPECT_NE(what.find("rod.yaml"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(tendril::load_scene_text(scene + ", material: {E: [1.0e7]}}\nintegrator: {type: static}\n", "rod.yaml", tendril::SceneOptions{}, loader));
  EXPECT_NO_THROW(tendril::load_scene_text(scene + ", stiffness: 1.0e5}\nintegrator: {type: static}\n", "rod.yaml", tendril::SceneOptions{}, loader));
}

}  // namespace
