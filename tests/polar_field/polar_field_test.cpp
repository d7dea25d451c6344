// A naturally straight ring (reference: straight) in the attractive field Phi = k rho^p about
// its centre. By symmetry it stays a regular n-gon of radius rho; its bending moment is
// uniform (EI / R_f, no shear force) and pushes no node in or out, so each node's pull
// k p rho^(p-1) is carried by the two compressed neighbours, N = EA (c - L) / L with chord
// c = 2 rho sin(pi/n):
//   2 sin(pi/n) EA (1 - 2 rho sin(pi/n) / L) = k p rho^(p-1)     (docs: plugins/polar_field/README.md)
// solved here by bisection. The field is switched on by its time scale under load control.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "tendril/output.hpp"
#include "tendril/plugin_loader.hpp"
#include "tendril/scene.hpp"
#include "tendril/system.hpp"

#include <Eigen/Dense>

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int n = 24;
constexpr double E = 1e9, r = 5e-4, a0 = 0.0095;
const double EA = E * kPi * r * r, EI = E * kPi * std::pow(r, 4) / 4;
const double s = std::sin(kPi / n), Le = 2 * a0 * s;

double equilibrium_radius(double k, double p) {
  double lo = 0, hi = a0;  // at a0 the bars push nothing, at 0 they push 2 s EA
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double net = 2 * s * EA * (1 - 2 * mid * s / Le) - k * p * std::pow(mid, p - 1);  // > 0: pushed out
    (net > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string scene(double k, double p, bool centroid) {
  std::string field = "{type: polar_field, k: " + tendril::format_double(k) + ", p: " + tendril::format_double(p) +
                      ", scale: {type: linear, slope: 1}";
  if (!centroid) field += ", center: [0, 0, 0]";
  return R"(
bodies:
  - name: ring
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}
    reference: straight
    mesh: {generator: ring, radius: 0.0095, elements: 24}
    boundary:
      - {all: true, fix: [uz, rx, ry]}
      - {nodes: [0, 12], fix: [uy]}  # tangential DOFs at 0, 90 and 180 degrees hold rigid motions;
      - {nodes: [6], fix: [ux]}      # the symmetric solution needs no reaction there
interactions:
  - )" + field + R"(}
integrator: {type: static, method: load, steps: 4, tolerance: 1e-12}
)";
}

struct Case {
  double k, p;
};
// Hoop forces of about 0.5 N, a fifth of the ring's buckling load in such a field.
const Case kCases[] = {{0.1305, 1.0}, {0.893, 1.5}, {6.87, 2.0}, {482.0, 3.0}};

TEST(PolarField, RingSettlesWhereThePullBalancesTheCompressedRing) {
  for (bool centroid : {false, true})
    for (const Case& c : kCases) {
      tendril::Registry reg;
      tendril::PluginLoader loader(reg);
      auto sc = tendril::load_scene_text(scene(c.k, c.p, centroid), "polar field scene", {}, loader);
      tendril::run_scene(*sc, loader, false);
      const double rho = equilibrium_radius(c.k, c.p);
      ASSERT_LT(rho, a0 * (1 - 1e-4)) << "the field must pull the ring in measurably";
      const auto& x = sc->model.state().x;
      for (int i = 0; i < n; ++i)
        EXPECT_NEAR(std::hypot(x[3 * i], x[3 * i + 1]), rho, 1e-6 * (a0 - rho))
            << "node " << i << ", p = " << c.p << (centroid ? " about the centroid" : " about the origin");
      // The ring kept the bending of a straight rod closed into a circle, 2 pi^2 EI / L, and
      // the field stores n k rho^p.
      tendril::Timers timers;
      tendril::System system(sc->model, timers);
      system.evaluate(false);
      double bending = -1, field = -1;
      for (const auto& [name, value] : system.energy_parts()) {
        if (name == "ring.bending") bending = value;
        if (name.size() > 6 && name.substr(name.size() - 6) == ".field") field = value;
      }
      EXPECT_NEAR(bending, 2 * kPi * kPi * EI / (n * Le), 1e-9 * bending);
      EXPECT_NEAR(field, n * c.k * std::pow(rho, c.p), 1e-6 * field);
    }
}

// Buckling: a circle of radius R (reference radius R0 >= R, compressed) pulled by the field.
// For the in-plane mode w = a cos n phi, v = -(a/n) sin n phi, inextensible about the
// compressed circle (v' + w = 0 to first order, int w = -(1/2R) int (w' - v)^2 to second),
// the bending energy, curvature per reference arclength R0 dphi, grows by
// (pi a^2 / 2) EI (n^2 - 1)^2 / (R^2 R0), while the field's, with the pull q per reference
// length and the field's curvature (p - 1) q / R, falls by (pi a^2 / 2) q (R0/R) (n^2 - 1 - p):
// the pull balances the bending at
//   q_cr = EI (n^2 - 1)^2 / (R R0^2 (n^2 - 1 - p)),  the least over n >= 2 with n^2 > 1 + p
// (4.5 EI / R^3 for p = 1 and R = R0, the centrally directed load of Timoshenko & Gere, 7.4).
// The filament is a Timoshenko rod: the section rotation psi lags the tangent angle by the
// shear strain, and minimising EI psi'^2 + kGA gamma^2 over gamma at wavenumber n / R0 turns
// EI into EI / (1 + n^2 EI / (kGA R0^2)) (0.8 % for n = 2 at sigma = 19, 1.9 % for n = 3).
// Per node the pull is F = q L_e. Found here as the k where the tangent of the circular
// equilibrium first has a negative eigenvalue (in-plane: uz, rx, ry held; node 0's uy holds
// the spin).
double critical_pull(double p, double R, double R0) {
  const double nu = 1.0 / 3, G = E / (2 * (1 + nu)), kGA = 6 * (1 + nu) / (7 + 6 * nu) * G * kPi * r * r;
  double best = 1e300;
  for (int m = 2; m < 10; ++m)
    if (m * m > 1 + p) {
      const double EI_shear = EI / (1 + m * m * EI / (kGA * R0 * R0));
      best = std::min(best, EI_shear * std::pow(m * m - 1.0, 2) / (R * R0 * R0 * (m * m - 1 - p)));
    }
  return best;
}

double lowest_eigenvalue(double k, double p, int elements) {
  const std::string yaml = R"(
bodies:
  - name: ring
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}
    reference: straight
    mesh: {generator: ring, radius: 0.0095, elements: )" + std::to_string(elements) + R"(}
    boundary:
      - {all: true, fix: [uz, rx, ry]}
      - {nodes: [0], fix: [uy]}
interactions:
  - {type: polar_field, k: )" + tendril::format_double(k) + ", p: " + tendril::format_double(p) + R"(, center: [0, 0, 0], scale: {type: linear, slope: 1}}
integrator: {type: static, method: load, steps: 2, tolerance: 1e-12}
)";
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  auto sc = tendril::load_scene_text(yaml, "polar field buckling", {}, loader);
  tendril::run_scene(*sc, loader, false);
  tendril::Timers timers;
  tendril::System system(sc->model, timers);
  system.evaluate(true);
  const tendril::SparseMatrix& K = system.tangent();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(K.n, K.n);
  for (int j = 0; j < K.n; ++j)
    for (int q = K.col_ptr[j]; q < K.col_ptr[j + 1]; ++q) A(K.row[q], j) = A(j, K.row[q]) = K.value[q];
  // Rotations and translations scaled alike (EI/L and EA/L differ by 1e7): the sign is what counts.
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

TEST(PolarField, RingBucklesWhereThePullBalancesItsBending) {
  const int elements = 128;
  for (double p : {1.0, 2.0, 3.0}) {
    // k for a nodal pull F at the radius R: F = k p R^(p-1).
    auto k_of = [&](double F, double R) { return F / (p * std::pow(R, p - 1)); };
    const double Le = 2 * a0 * std::sin(kPi / elements);
    const double F_expected = critical_pull(p, a0, a0) * Le;
    double lo = 0.5 * k_of(F_expected, a0), hi = 2 * k_of(F_expected, a0);
    ASSERT_GT(lowest_eigenvalue(lo, p, elements), 0) << "p = " << p;
    ASSERT_LT(lowest_eigenvalue(hi, p, elements), 0) << "p = " << p;
    for (int i = 0; i < 20; ++i) {
      const double mid = std::sqrt(lo * hi);
      (lowest_eigenvalue(mid, p, elements) > 0 ? lo : hi) = mid;
    }
    // Compare at the radius the compressed ring has at buckling (a few 1e-3 below a0). What is
    // left is the polygon's error (+0.3 % for n = 3 at 128 elements) and the inextensibility
    // of the closed form.
    const double k_cr = std::sqrt(lo * hi);
    const double s = std::sin(kPi / elements), Le0 = 2 * a0 * s;
    double rlo = 0, rhi = a0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (rlo + rhi);
      (2 * s * EA * (1 - 2 * mid * s / Le0) - k_cr * p * std::pow(mid, p - 1) > 0 ? rlo : rhi) = mid;
    }
    const double R = 0.5 * (rlo + rhi);
    const double F_cr = k_cr * p * std::pow(R, p - 1);
    std::printf("p = %.0f: buckles at a pull of %.6g N per node, closed form %.6g N (R = %.6g m)\n", p, F_cr,
                critical_pull(p, R, a0) * Le0, R);
    EXPECT_NEAR(F_cr, critical_pull(p, R, a0) * Le0, 5e-3 * F_cr) << "p = " << p;
  }
}

}  // namespace

namespace {

// Growth by injection inserts nodes between steps (System::remesh): the field covers them from
// then on, so its energy is k sum rho^p over every node of the grown mesh.
TEST(PolarField, NodesInsertedByInjectionFeelTheField) {
  const double k = 6.87, p = 2;
  const std::string yaml = R"(
bodies:
  - name: ring
    element: reissner_beam
    material: {E: 1.0e9}
    section: {r: 0.0005}
    reference: straight
    growth: {type: linear, value0: 1, slope: 1}
    injection: {node: 0}
    mesh: {generator: ring, radius: 0.0095, elements: 24}
    boundary:
      - {nodes: [0], fix: all}
interactions:
  - {type: polar_field, k: )" + tendril::format_double(k) + R"(, p: 2, center: [0, 0, 0]}
integrator: {type: static, method: load, steps: 1}
)";
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  auto sc = tendril::load_scene_text(yaml, "polar field injection", {}, loader);
  tendril::Timers timers;
  tendril::System system(sc->model, timers);
  system.set_time(0.2);  // the two injection elements are 1 + 0.2 * 24 / 2 = 3.4 elements long
  ASSERT_TRUE(system.remesh());
  const int nodes = sc->model.num_nodes();
  ASSERT_GT(nodes, 24);
  system.evaluate(false);
  double field = -1, expected = 0;
  for (const auto& [name, value] : system.energy_parts())
    if (name.size() > 6 && name.substr(name.size() - 6) == ".field") field = value;
  const auto& x = sc->model.state().x;
  for (int i = 0; i < nodes; ++i) expected += k * std::pow(std::hypot(x[3 * i], x[3 * i + 1], x[3 * i + 2]), p);
  EXPECT_NEAR(field, expected, 1e-12 * expected);
}

}  // namespace
