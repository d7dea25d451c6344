// The shipped scene scenes/von_mises_truss.yaml, run end to end as the CLI runs it
// (load_scene + run_scene, observers writing files), and its probe output checked against the
// closed-form load–deflection curve P(w) = EA/L³ · w (2h - w)(h - w) (derivation in
// von_mises_truss_test.cpp).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>

namespace {

namespace fs = std::filesystem;

constexpr double h = 0.1, EA = 2.0e11 * 1.0e-4, P0 = 1.0e4;
const double L = std::sqrt(1.0 + h * h);
double P_exact(double w) { return EA / (L * L * L) * w * (2 * h - w) * (h - w); }
const double P_max = 2 * EA * h * h * h / (3 * std::sqrt(3.0) * L * L * L);
const double w_snap = h * (1 + 2 / std::sqrt(3.0));

// Columns `load_factor` and the apex's `uy` of a probe CSV file.
std::vector<std::pair<double, double>> read_probe(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
  int t_col = -1, uy_col = -1;
  for (int i = 0; i < int(names.size()); ++i) {
    if (names[i] == "load_factor") t_col = i;
    if (names[i] == "node1.uy") uy_col = i;
  }
  EXPECT_GE(t_col, 0);
  EXPECT_GE(uy_col, 0);
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) v.push_back(std::stod(line));
    if (t_col >= 0 && uy_col >= 0) rows.emplace_back(v.at(t_col), v.at(uy_col));
  }
  return rows;
}

std::string run_shipped_scene(const std::string& name, std::vector<std::string> overrides) {
  const std::string out = (fs::path(::testing::TempDir()) / ("tendril_von_mises_" + name)).string();
  fs::remove_all(out);
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  tendril::SceneOptions options;
  options.output_dir = out;
  options.overrides = std::move(overrides);
  auto scene = tendril::load_scene(TENDRIL_SOURCE_DIR "/scenes/von_mises_truss.yaml", options, loader);
  const tendril::RunStats stats = tendril::run_scene(*scene, loader, false);
  EXPECT_EQ(stats.stop_reason, "stop.displacement reached");
  return out;
}

void expect_snap_through_on_exact_curve(const std::string& out) {
  const auto rows = read_probe(out + "/probe.csv");
  ASSERT_GE(rows.size(), 10u);
  double w_max = 0;
  for (const auto& [t, uy] : rows) {
    const double w = -uy;
    EXPECT_LE(std::abs(P0 * t - P_exact(w)), 1e-6 * P_max) << "w = " << w;
    w_max = std::max(w_max, w);
  }
  EXPECT_GT(w_max, w_snap);
  EXPECT_TRUE(fs::exists(out + "/energy.csv"));
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
}

TEST(VonMisesScene, ShippedSceneTracesTheClosedFormCurve) {
  expect_snap_through_on_exact_curve(run_shipped_scene("arc_length", {}));
}

TEST(VonMisesScene, DisplacementControlByNearestNodeViaOverrides) {
  expect_snap_through_on_exact_curve(run_shipped_scene(
      "displacement", {"integrator.method=displacement", "integrator.increment=-0.005",
                       "integrator.control={near: [0, 0.09, 0], body: truss, dof: uy}"}));
}

}  // namespace
