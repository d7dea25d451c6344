// A short Reissner beam lying across an inclined rigid plane under gravity is a solid cylinder
// (radius r, mass m = rho pi r^2 L, inertia about its axis m r^2 / 2: the beam's rotary
// inertia rho J = rho pi r^4 / 2 per length) on an incline, since friction acts at its
// sections' surface points and turns them (contact_law/section_slip.hpp). Closed forms
// (rigid-body mechanics, no rolling resistance: the Hertz force passes through the axis):
//  - tan(theta) <= 3 mu_s: it rolls without slip; the friction force needed, m g sin(theta)/3,
//    stays below mu_s m g cos(theta). The centre accelerates at (2/3) g sin(theta) down the
//    slope, every section turns by s / r about n x d (n the plane normal, d down the slope),
//    and friction dissipates nothing;
//  - tan(theta) > 3 mu_s: it slides at g (sin(theta) - mu_d cos(theta)) while it spins up at
//    2 mu_d g cos(theta) / r, and friction dissipates mu_d m g cos(theta) times the contact
//    points' slip s - r phi.
// One element: its two nodes carry equal masses, rotary inertias (m_node r^2 / 2) and loads,
// so each is such a cylinder. (With more elements the stick springs of the one rigid body
// share the friction by their stiffness, Mindlin's k_t ~ F_n^(1/3), not by their loads, and
// the half-loaded end nodes need up to twice the mean |f| / F_n: they would slip first.)
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <tendril/format.hpp>
#include <tendril_test/recording_run.hpp>

namespace {

using tendril::format_double;

constexpr double g = 9.81;
constexpr double E = 1.0e7, nu = 1.0 / 3.0, rho = 1000, r = 0.01, L = 0.04;
const double A = M_PI * r * r;
const double m_node = rho * A * L / 2;  // one element: two equal nodes
const double k_hertz = 4.0 / 3.0 * E / (1 - nu * nu) * std::sqrt(r);  // rigid wall, R* = r

std::string vec(double a, double b, double c) {
  return "[" + format_double(a) + ", " + format_double(b) + ", " + format_double(c) + "]";
}

// The beam along y on the plane through the origin with normal (sin t, 0, cos t), each node at
// the Hertz overlap of its weight; the weight's part down the slope ramps up over 0.05 s.
std::string incline(double theta, double mu_s) {
  const double s = std::sin(theta), c = std::cos(theta);
  std::string nodes, loads;
  const double m = m_node, h = r - std::pow(m * g * c / k_hertz, 2.0 / 3.0);
  for (int i = 0; i < 2; ++i) nodes += (i ? ", " : "") + vec(h * s, (i - 0.5) * L, h * c);
  loads += "      - {all: true, force: " + vec(-m * g * c * s, 0, -m * g * c * c) + "}\n";
  loads += "      - {all: true, force: " + vec(m * g * s * c, 0, -m * g * s * s) +
           ", scale: {type: table, points: [[0, 0], [0.05, 1], [10, 1]]}}\n";
  return R"(
bodies:
  - name: cylinder
    element: reissner_beam
    material: {E: )" + format_double(E) + ", nu: " + format_double(nu) + ", rho: " + format_double(rho) + R"(}
    section: {r: )" + format_double(r) + R"(}
    mesh: {generator: explicit, nodes: [)" + nodes + R"(], cells: [[0, 1]]}
    loads:
)" + loads + R"(interactions:
  - type: rigid_cavity
    shape: plane
    plane: {point: [0, 0, 0], normal: )" + vec(s, 0, c) + R"(}
    friction: {mu_s: )" + format_double(mu_s) + R"(}
    damping: {restitution: 0.3}
integrator: {type: newmark, dt: 2.0e-4, adaptive: false, t_end: 0.15}
)";
}

struct Track {
  std::vector<double> t;
  std::vector<std::vector<double>> s, phi;  // per step, per node: down the slope; turned about y
};

struct InclineRun {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  std::unique_ptr<tendril::LoadedScene> scene;
  Track tr;
  InclineRun(double theta, double mu_s, const std::string& name) {
    scene = tendril::load_scene_text(incline(theta, mu_s), "incline.yaml", tendril::SceneOptions{}, loader);
    const auto dir = (std::filesystem::temp_directory_path() / ("tendril_rolling_" + name)).string();
    const std::vector<double> q0 = scene->model.state().q;
    tendril::testing::RecordingRun run(scene->model, dir, [&, q0, theta](const tendril::Model& m, const tendril::StepInfo&) {
      const auto& st = m.state();
      std::vector<double> s, phi;
      for (int n = 0; n < m.num_nodes(); ++n) {
        const double dx = st.x[3 * n] - m.reference_positions()[3 * n];
        const double dz = st.x[3 * n + 2] - m.reference_positions()[3 * n + 2];
        s.push_back(dx * std::cos(theta) - dz * std::sin(theta));
        const Eigen::Quaterniond q(st.q[4 * n], st.q[4 * n + 1], st.q[4 * n + 2], st.q[4 * n + 3]);
        const Eigen::Quaterniond p(q0[4 * n], q0[4 * n + 1], q0[4 * n + 2], q0[4 * n + 3]);
        const Eigen::AngleAxisd turn(q * p.conjugate());
        phi.push_back(turn.angle() * turn.axis().y());  // n x d = +y
      }
      tr.t.push_back(st.t);
      tr.s.push_back(s);
      tr.phi.push_back(phi);
    });
    scene->integrator->run(run);
  }
  double quantity(const std::string& name) const {
    for (const auto& [n, v] : scene->model.interactions()[0].model->quantities(scene->model.view()))
      if (n == name) return v;
    return NAN;
  }
};

// Least-squares fit y(t) = c0 + c1 t + a t^2 / 2 over t >= t0; returns a.
double fitted_acceleration(const Track& tr, const std::vector<std::vector<double>>& y, int node, double t0) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    if (tr.t[k] < t0) continue;
    const Eigen::Vector3d phi(1, tr.t[k], 0.5 * tr.t[k] * tr.t[k]);
    M += phi * phi.transpose();
    b += phi * y[k][node];
  }
  return M.ldlt().solve(b)[2];
}

TEST(RollingCylinder, BelowThreeMuSItRollsWithoutSlipAtTwoThirdsGSinTheta) {
  const double mu_s = 0.2, theta = std::atan(0.7 * 3 * mu_s);
  InclineRun run(theta, mu_s, "roll");
  ASSERT_NEAR(run.tr.t.back(), 0.15, 1e-9);
  const double expected = 2.0 / 3.0 * g * std::sin(theta);
  for (int n = 0; n < 2; ++n) {
    EXPECT_NEAR(fitted_acceleration(run.tr, run.tr.s, n, 0.06), expected, 1e-4 * expected) << "node " << n;
    // Rolling: the section turned by s / r (up to the stick spring's stretch f / k_t, 1.2e-6 m here).
    const double s = run.tr.s.back()[n], phi = run.tr.phi.back()[n];
    EXPECT_GT(s, 0.01);
    EXPECT_NEAR(phi * r, s, 2e-4 * s) << "node " << n;
  }
  // Stuck all the way (the friction needed is 0.7 mu_s F_n), so nothing is dissipated; counting
  // the centre line's motion as slip would have dissipated mu_d F_n s.
  EXPECT_EQ(run.quantity("slip"), 0.0);
  EXPECT_EQ(run.quantity("stick"), 2.0);
  EXPECT_EQ(run.quantity("dissipated_friction"), 0.0);
}

TEST(RollingCylinder, AboveThreeMuSItSlidesAndSpinsUpAtTwoMuDGCosThetaOverR) {
  const double mu_s = 0.2, mu_d = 0.9 * mu_s, theta = std::atan(1.3 * 3 * mu_s);
  InclineRun run(theta, mu_s, "slide");
  ASSERT_NEAR(run.tr.t.back(), 0.15, 1e-9);
  const double a = g * (std::sin(theta) - mu_d * std::cos(theta));
  const double alpha = 2 * mu_d * g * std::cos(theta) / r;
  for (int n = 0; n < 2; ++n) {
    EXPECT_NEAR(fitted_acceleration(run.tr, run.tr.s, n, 0.06), a, 1e-6 * a) << "node " << n;
    EXPECT_NEAR(fitted_acceleration(run.tr, run.tr.phi, n, 0.06), alpha, 1e-4 * alpha) << "node " << n;
  }
  EXPECT_EQ(run.quantity("slip"), 2.0);
  // Dissipated: mu_d N times each node's slip s - r phi, summed (N = m g cos: 3 middle masses).
  double work = 0;
  for (int n = 0; n < 2; ++n) {
    work += mu_d * m_node * g * std::cos(theta) * (run.tr.s.back()[n] - r * run.tr.phi.back()[n]);
  }
  EXPECT_NEAR(run.quantity("dissipated_friction"), work, 1e-3 * work);
}

}  // namespace
