// Without material.E the contact takes each body's own material from its element: crossed beams
// of E = 1e8, nu = 0.3 pressed together by 2F rest at the Hertz overlap of that material,
// delta = (2F / k)^(2/3), k = 4/3 E* sqrt(r), E* = E / (2 (1 - nu^2)). A body whose element
// knows no Young's modulus (a beam given by section stiffnesses) is an input error naming it.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "tendril/error.hpp"
#include "tendril/output.hpp"
#include "tendril/plugin_loader.hpp"
#include "tendril/scene.hpp"

namespace {

const double r = 0.05, E = 1.0e8, nu = 0.3, F = 2.0;

std::string scene(const std::string& upper_section) {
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
    mesh: {generator: explicit, nodes: [[0, -0.5, 0.09999], [0, 0.5, 0.09999]], cells: [[0, 1]]}
)" + upper_section + R"(
    boundary:
      - {all: true, fix: [ux, uy, rx, ry, rz]}
    loads:
      - {all: true, force: [0, 0, -)" + tendril::format_double(F) + R"(], scale: {type: linear, slope: 1}}
interactions:
  - {type: hertz_coulomb, pairs: {sheet_sheet: false}}
integrator: {type: static, method: load, steps: 5, tolerance: 1e-12}
)";
}

TEST(HertzCoulombScene, TakesTheBodiesOwnMaterialWhenTheSceneGivesNone) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  tendril::SceneOptions opt;
  opt.output_dir = (std::filesystem::temp_directory_path() / "tendril_hertz_coulomb_body_material").string();
  auto s = tendril::load_scene_text(scene("    material: {E: 1.0e8, nu: 0.3}\n    section: {r: 0.05}"), "own material", opt, loader);
  tendril::run_scene(*s, loader, false);
  const double k = 4.0 / 3.0 * E / (2 * (1 - nu * nu)) * std::sqrt(r);
  const double delta = std::pow(2 * F / k, 2.0 / 3.0);
  const auto& x = s->model.state().x;
  for (int node : {2, 3}) EXPECT_NEAR(2 * r - x[3 * node + 2], delta, 1e-6 * delta) << node;
}

TEST(HertzCoulombScene, ABodyWithoutAContactMaterialIsAnInputError) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  const std::string general =
      "    section: {type: general, r: 0.05, EA: 1.0e5, EI1: 1.0, EI2: 1.0, GJ: 1.0, kGA: 1.0e5, rhoA: 0, rhoI: 0}";
  try {
    tendril::load_scene_text(scene(general), "no material", tendril::SceneOptions{}, loader);
    FAIL() << "loaded a contact without a material for 'upper'";
  } catch (const tendril::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'upper'"), std::string::npos) << what;
    EXPECT_NE(what.find("material.E"), std::string::npos) << what;
    EXPECT_NE(what.find("no material"), std::string::npos) << what;  // the file
  }
}

}  // namespace
