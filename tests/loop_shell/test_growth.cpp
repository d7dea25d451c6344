// Anisotropic in-plane growth of the reference surface (growth.hpp): states that the growth
// makes stress-free have zero energy and zero internal force, others do not.
#include <array>
#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "shell_fixture.hpp"

namespace {

struct Evaluation {
  double energy;     // membrane + bending
  double max_force;  // max |dE/dq| over the free equations
};

// Energy and internal force of a body put in the state x = map(X).
Evaluation evaluate_at(shell_test::ShellModel& m, const std::function<std::array<double, 3>(const double*)>& map) {
  auto& x = m.model.state().x;
  const auto X = m.model.reference_positions();
  for (std::size_t i = 0; i < x.size(); i += 3) {
    const auto p = map(&X[i]);
    for (int k = 0; k < 3; ++k) x[i + k] = p[k];
  }
  m.system->set_time(1.0);
  m.system->evaluate(false);
  double f = 0;
  for (double g : m.system->internal_force()) f = std::max(f, std::abs(g));
  return {m.energy_part("sheet.membrane") + m.energy_part("sheet.bending"), f};
}

std::string sheet_scene(const std::string& mesh, const std::string& growth) {
  return "bodies:\n  - name: sheet\n    element: loop_shell\n    mesh: " + mesh +
         "\n    material: {E: 1.0e6, nu: 0.3}\n    thickness: 0.01\n    growth: " + growth + "\n";
}

}  // namespace

// A flat sheet grown by g1 along an oblique direction and g2 across it is stress-free when
// stretched by G = g1 e1 e1 + g2 e2 e2: every point maps affinely, and an affine map of the
// control net maps the limit surface (the ghosts are affine combinations too).
TEST(AnisotropicGrowth, FlatSheetStretchedByTheGrowthIsStressFree) {
  const double g1 = 1.3, g2 = 0.8;
  // direction [1, 0.5, 0.7] projects onto the sheet's plane as (1, 0.5).
  const double c = 1 / std::sqrt(1.25), e1[2] = {c, 0.5 * c}, e2[2] = {-0.5 * c, c};
  shell_test::ShellModel m(sheet_scene("{generator: rectangle, size: [1.0, 0.6], elements: [6, 4]}",
                                       "{direction: [1, 0.5, 0.7], along: 1.3, across: 0.8}"));
  auto grow = [&](double a, double b) {
    return [=](const double* X) {
      const double u = X[0] * e1[0] + X[1] * e1[1], v = X[0] * e2[0] + X[1] * e2[1];
      return std::array<double, 3>{a * u * e1[0] + b * v * e2[0], a * u * e1[1] + b * v * e2[1], X[2]};
    };
  };
  const Evaluation ungrown = evaluate_at(m, [](const double* X) { return std::array<double, 3>{X[0], X[1], X[2]}; });
  const Evaluation swapped = evaluate_at(m, grow(g2, g1));
  const Evaluation grown = evaluate_at(m, grow(g1, g2));
  EXPECT_GT(ungrown.energy, 1.0);
  EXPECT_GT(swapped.energy, 1.0);
  EXPECT_LT(grown.energy, 1e-20 * ungrown.energy);
  EXPECT_LT(grown.max_force, 1e-10 * ungrown.max_force);
}

// A cylinder grown around its axis by g2 is stress-free as the cylinder of radius g2 R, and
// grown along its axis by g1 as the cylinder g1 times longer (the natural curvature follows
// the growth, growth.hpp). The limit surface of the net is a cylinder only up to O(h^2), so
// this holds to that order: the energy left is ~1e-10 of the ungrown state's and falls with
// the mesh (keeping the natural curvature instead leaves ~1e-4 around).
TEST(AnisotropicGrowth, CylinderGrownAroundOrAlongStaysACylinder) {
  for (int axial : {0, 1}) {
    std::vector<double> ratio;
    for (int n : {8, 16}) {
      const std::string mesh = "{generator: cylinder_patch, radius: 1.0, length: 1.0, opening: 90, elements: [" +
                               std::to_string(n) + ", " + std::to_string(n) + "]}";
      shell_test::ShellModel m(sheet_scene(mesh, axial ? "{direction: [1, 0, 0], along: 1.2}"
                                                       : "{direction: [1, 0, 0], across: 1.1}"));
      const Evaluation ungrown = evaluate_at(m, [](const double* X) { return std::array<double, 3>{X[0], X[1], X[2]}; });
      const Evaluation grown = evaluate_at(m, [&](const double* X) {
        return axial ? std::array<double, 3>{1.2 * X[0], X[1], X[2]} : std::array<double, 3>{X[0], 1.1 * X[1], 1.1 * X[2]};
      });
      ratio.push_back(grown.energy / ungrown.energy);
      std::printf("cylinder grown %s, %d x %d: energy / ungrown energy = %.3e, max force ratio %.3e\n",
                  axial ? "along" : "around", n, n, ratio.back(), grown.max_force / ungrown.max_force);
    }
    EXPECT_LT(ratio[0], 1e-8);
    EXPECT_LT(ratio[1], ratio[0] / 2);  // converges with the mesh
  }
}

// Growth settings the element cannot use are refused with the key that is wrong.
TEST(AnisotropicGrowth, BadSettingsNameTheirKey) {
  auto message = [](const std::string& growth, const std::string& mesh) {
    try {
      shell_test::ShellModel m(sheet_scene(mesh, growth));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string flat = "{generator: rectangle, size: [1.0, 1.0], elements: [2, 2]}";
  std::string msg = message("{along: 1.2}", flat);
  EXPECT_NE(msg.find("growth.along"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs growth.direction"), std::string::npos) << msg;
  msg = message("{direction: [0, 0, 1], along: 1.2}", flat);  // normal to the flat sheet
  EXPECT_NE(msg.find("growth.direction"), std::string::npos) << msg;
  EXPECT_NE(msg.find("normal to the surface"), std::string::npos) << msg;
  msg = message("{direction: [1, 0, 0]}", flat);
  EXPECT_NE(msg.find("needs growth.along"), std::string::npos) << msg;
}
