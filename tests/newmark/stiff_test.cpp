// A stiff bar joined to a soft one (stiffness ratio 1e4), motion along the bars:
//   node 0 (fixed) --stiff k1 = EA/L1 = 1e4-- node 1 --soft k2 = EA/L2 = 1-- node 2
// (one truss body, EA = 1, rho A = 1, L1 = 1e-4, L2 = 1; lumped masses m1 = (L1 + L2)/2,
// m2 = L2/2). The eigenvalues of
// M^-1 K in closed form give omega_max ~ 100 rad/s, an explicit limit 2/omega_max ~ 0.02 s;
// CAA must integrate stably, without energy growth, at 100x that step. The energy is
// computed here from the St. Venant-Kirchhoff bar formula, not taken from the integrator.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "dynamics_harness.hpp"
#include <tendril_test/dynamics_scenes.hpp>

namespace {

using tendril::dyntest::Scene;
using tendril::dyntest::test_dir;
constexpr double L1 = 1e-4, L2 = 1.0, k1 = 1 / L1, k2 = 1 / L2, m1 = 0.5 * (L1 + L2), m2 = 0.5 * L2;

// omega^2 of [[k1 + k2, -k2], [-k2, k2]] phi = omega^2 diag(m1, m2) phi.
double omega2(int sign) {
  const double a = m1 * m2, b = -((k1 + k2) * m2 + k2 * m1), c = k1 * k2;
  return (-b + sign * std::sqrt(b * b - 4 * a * c)) / (2 * a);
}

// One truss body, two bars of very different length: k = EA/L with L1 = 1e-4 and L2 = 1.
std::string scene(const std::string& settings) { return tendril::testing::stiff_soft_chain("newmark", settings); }

double bar_energy(double L, double l) {  // EA = 1
  const double E = (l * l - L * L) / (2 * L * L);
  return 0.5 * L * E * E;
}

double total_energy(const tendril::Model& m) {
  const auto& x = m.state().x;
  const auto& v = m.state().v;
  const double T = 0.5 * m1 * v[3] * v[3] + 0.5 * m2 * v[6] * v[6];
  return T + bar_energy(L1, x[3] - x[0]) + bar_energy(L2, x[6] - x[3]);
}

}  // namespace

TEST(NewmarkStiff, AverageAccelerationIsStableFarAboveTheExplicitLimit) {
  const double w_max = std::sqrt(omega2(+1)), w_min = std::sqrt(omega2(-1));
  const double h_explicit = 2.0 / w_max;
  const double h = 100 * h_explicit;
  ASSERT_GT(w_max / w_min, 99.0);  // stiffness ratio 1e4: frequency ratio ~ 100
  Scene s(scene("dt: " + tendril::format_double(h) + ", t_end: " + tendril::format_double(1000 * h) + ", adaptive: false, rho_infinity: 1"));
  double E0 = 0, first = 0, second = 0;
  s.run(test_dir("stiff"), [&](const tendril::Model& m, const tendril::StepInfo& info) {
    const double E = total_energy(m);
    if (info.step == 0) E0 = E;
    double& slot = info.step <= 500 ? first : second;
    slot = std::max(slot, std::abs(E - E0) / E0);
  });
  std::printf("explicit limit %.4g s, CAA at %.4g s (100x), 1000 steps: max |E - E0|/E0 = %.2e (steps 1-500), "
              "%.2e (501-1000)\n", h_explicit, h, first, second);
  // CAA conserves the energy of a linear system exactly; the St. Venant-Kirchhoff bars are
  // linear up to their strain, whose amplitude in the stiff bar is about v0 / (omega_max L1).
  const double strain = 1e-7 / (w_max * L1);
  EXPECT_LT(std::max(first, second), 10 * strain);
  EXPECT_LT(second, 1.2 * first);  // no growth
}
