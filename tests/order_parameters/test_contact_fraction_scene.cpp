// The sheet self-contact fraction Omega_c/Omega through `tendril run`: hertz_coulomb reports
// self_contact_fraction.<sheet>, the order_parameters observer writes it as contact_fraction.
// The sheet is a "pillow": one closed surface made of two n x n grids over the unit square that
// share their rim. Collapsed (faces d < h apart) every triangle faces a triangle of the other
// face that shares no vertex with it within h, so Omega_c/Omega = 1 exactly. Inflated (faces
// 2a apart, a the grid spacing, a >> h) two triangles that share no vertex are at least ~0.8 a
// apart (docs/order-parameters.md), so Omega_c/Omega = 0. Every node is held, so
// the state is the meshed one. The mesh is also the reference, so the collapsed pillow's faces
// are closer than 2h there: the reference exclusion (self_exclusion.distance, which keeps a
// sheet's own neighbourhood out of contact) is switched off to measure the fraction's geometry.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scene_run.hpp"

using namespace order_scene;

namespace {

// Interior nodes at z = +-half, rim nodes at z = 0; every cell is split on the diagonal through
// the nearer corner of the square, so no triangle has three rim nodes.
std::string pillow_obj(int n, double half) {
  std::string obj;
  std::vector<std::vector<int>> top(n + 1, std::vector<int>(n + 1)), bottom = top;
  int next = 1;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool rim = i == 0 || j == 0 || i == n || j == n;
      const double x = double(i) / n, y = double(j) / n;
      obj += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(rim ? 0.0 : half) + "\n";
      top[i][j] = next++;
      if (rim) bottom[i][j] = top[i][j];
      else {
        obj += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(-half) + "\n";
        bottom[i][j] = next++;
      }
    }
  auto face = [&](int a, int b, int c, bool up) {
    obj += "f " + std::to_string(a) + " " + std::to_string(up ? b : c) + " " + std::to_string(up ? c : b) + "\n";
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (const auto* g : {&top, &bottom}) {
        const auto& v = *g;
        const bool up = g == &top;
        if ((i < n / 2) == (j < n / 2)) {  // diagonal (i, j)-(i+1, j+1)
          face(v[i][j], v[i + 1][j], v[i + 1][j + 1], up);
          face(v[i][j], v[i + 1][j + 1], v[i][j + 1], up);
        } else {  // diagonal (i+1, j)-(i, j+1)
          face(v[i][j], v[i + 1][j], v[i][j + 1], up);
          face(v[i + 1][j], v[i + 1][j + 1], v[i][j + 1], up);
        }
      }
  return obj;
}

std::string scene(const std::string& extra_interaction_keys, const std::string& observer_keys) {
  return R"(bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.01}
    mesh: {generator: ring, radius: 0.2, elements: 16, center: [0.5, 0.5, 3.0]}
    boundary: [{all: true, fix: all}]
  - name: sheet
    element: loop_shell
    mesh: {generator: obj_triangles, file: pillow.obj}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    boundary: [{all: true, fix: all}]
interactions:
  - {type: hertz_coulomb, bodies: [sheet], material: {E: [1.0e6], nu: [0.3]})" +
         extra_interaction_keys + R"(}
integrator: {type: static, t_end: 1, steps: 1}
observers:
  - {type: order_parameters, sheet: sheet, compute: {turning_disorder: false, chirality: false, torsion: false,
     winding: false, loops: false, energies: false, phase: false, contact_fraction: true})" +
         observer_keys + R"(}
  - {type: quantities}
)";
}

class ContactFractionScene : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/tendril_omega_XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text, double half) {
    std::ofstream(dir_ / "pillow.obj") << pillow_obj(8, half);
    const fs::path p = dir_ / "scene.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  double fraction_after_run(double half) {
    const Result r = tendril("run " + write(scene(", self_exclusion: {distance: 0}", ""), half) + " --out " + (dir_ / "out").string() + " --quiet");
    EXPECT_EQ(r.status, 0) << r.out;
    const Table op = read_csv(dir_ / "out" / "order_parameters.csv");
    const Table q = read_csv(dir_ / "out" / "quantities.csv");
    if (op.empty() || q.empty()) return -1;
    // The observer's column is the interaction's quantity.
    EXPECT_EQ(op.back().at("contact_fraction"), q.back().at("hertz_coulomb.self_contact_fraction.sheet"));
    return std::stod(op.back().at("contact_fraction"));
  }
  fs::path dir_;
};

TEST_F(ContactFractionScene, CollapsedPillowIsAllInContact) {
  EXPECT_DOUBLE_EQ(fraction_after_run(0.005), 1.0);  // faces 0.01 apart, h = 0.02
}

TEST_F(ContactFractionScene, InflatedPillowHasNoSelfContact) {
  EXPECT_DOUBLE_EQ(fraction_after_run(0.125), 0.0);  // faces 2a = 0.25 apart at the centre, h = 0.02
}

TEST_F(ContactFractionScene, NeedsAnInteractionThatSearchesSheetPairs) {
  Result r = tendril("check " + write(scene(", pairs: {sheet_sheet: false}", ""), 0.005));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no interaction reports the self-contact fraction of sheet 'sheet'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("compute.contact_fraction"), std::string::npos) << r.out;
}

}  // namespace
