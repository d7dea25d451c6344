// The order_parameters observer through `tendril run` on a small scene: the default ring in a
// rigid cavity, grown to l ~ 1.3 (past the out-of-plane buckling, before first contact).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "scene_run.hpp"

namespace fs = std::filesystem;
using namespace order_scene;

namespace {

std::string scene(const std::string& observer) {
  return R"(bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}
    growth: {type: linear, value0: 1, slope: 1}
    mesh: {generator: ring, radius: 0.0095, elements: 64, perturbation: 1.0e-5, seed: 1}
    boundary:
      - {nodes: [0], fix: [ux, uy, uz]}
      - {nodes: [32], fix: [uy]}
      - {nodes: [16], fix: [uz]}
interactions:
  - {type: rigid_cavity, radius: 0.010}
integrator:
  type: static
  method: arc_length
  load_rate: finite_difference
  t_end: 0.3
  steps: 30
  max_steps: 2000
observers:
  - {type: energy}
)" + observer + "\n";
}

class OrderParametersScene : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/tendril_op_XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const fs::path p = dir_ / "scene.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

}  // namespace

TEST_F(OrderParametersScene, RingBeforeContactAndEnergiesFromTheSystem) {
  // The summary comes first and the order parameters skip steps (every: 7), so the summary
  // holds their final values only if every observer sees the last state before any ends.
  const std::string path = write(scene("  - {type: summary}\n"
                                       "  - {type: order_parameters, every: 7, material: {E: 1.0e9, nu: 0.3333333333}}"));
  const Result r = tendril("run " + path + " --out " + (dir_ / "out").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  const Table op = read_csv(dir_ / "out" / "order_parameters.csv", "phase");
  const Table en = read_csv(dir_ / "out" / "energy.csv");
  ASSERT_GE(op.size(), 3u);
  const auto& first = op.front();
  EXPECT_NEAR(std::stod(first.at("l")), 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(std::stod(first.at("turning_disorder")), 1.0);  // a circle turns one way
  EXPECT_NEAR(std::abs(std::stod(first.at("winding_number"))), 1.0, 1e-9);
  EXPECT_LT(std::stod(first.at("chirality")), 0.02);
  EXPECT_LT(std::stod(first.at("torsional_order")), 1e-6);
  EXPECT_EQ(first.at("self_contacts"), "0");
  const double pi = std::numbers::pi, E = 1e9, r_f = 0.0005, EI = E * pi * std::pow(r_f, 4) / 4;
  const double GJ = E / (2 * (1 + 0.3333333333)) * pi * std::pow(r_f, 4) / 2;
  // R_f = L(0) / 2 pi of the 64-gon of radius 0.0095 (the 1e-5 m perturbation of the reference
  // ring changes its length by ~1e-6 relative).
  const double Rf = 0.0095 * 64 * std::sin(pi / 64) / pi;
  std::map<std::string, std::map<std::string, std::string>> energy_by_step;
  for (const auto& row : en) energy_by_step[row.at("step")] = row;
  for (const auto& row : op) {
    const auto& e = energy_by_step.at(row.at("step"));
    const double ub = std::stod(e.at("filament.bending")), ut = std::stod(e.at("filament.torsion"));
    EXPECT_NEAR(std::stod(row.at("bending")), ub * Rf / EI, 1e-5 * ub * Rf / EI + 1e-15);
    EXPECT_NEAR(std::stod(row.at("torsion")), ut * Rf / EI, 1e-5 * ut * Rf / EI + 1e-15);
    // The twist read from the triads against the beam's own torsion energy, 2 L U_t / GJ.
    const double from_energy = 2 * std::stod(row.at("length")) * ut / GJ;
    EXPECT_NEAR(std::stod(row.at("torsional_order")), from_energy, 0.02 * from_energy + 1e-6) << row.at("step");
    EXPECT_EQ(row.at("self_contacts"), "0");  // well before l* ~ 2.08
  }
  const double l_last = std::stod(op.back().at("l"));
  EXPECT_GT(l_last, 1.25);
  std::ifstream js(dir_ / "out" / "order_parameters.json");
  const std::string json((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"phase\": \"ring\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"phase_reason\": \"no self-contact"), std::string::npos) << json;

  // summary.json carries the last observation under observers.order_parameters.
  std::ifstream ss(dir_ / "out" / "summary.json");
  const std::string summary((std::istreambuf_iterator<char>(ss)), std::istreambuf_iterator<char>());
  const std::size_t at = summary.find("\"order_parameters\": {\"step\": ");
  ASSERT_NE(at, std::string::npos) << summary;
  const std::string entry = summary.substr(at, summary.find('}', at) - at);
  auto number = [&](const std::string& k) {
    const std::size_t p = entry.find("\"" + k + "\": ");
    return p == std::string::npos ? std::nan("") : std::stod(entry.substr(p + k.size() + 4));
  };
  EXPECT_EQ(number("step"), std::stod(op.back().at("step"))) << entry;
  EXPECT_EQ(number("l"), l_last) << entry;
  EXPECT_EQ(number("chirality"), std::stod(op.back().at("chirality"))) << entry;
  EXPECT_NE(entry.find("\"phase\": \"ring\""), std::string::npos) << entry;
}

TEST_F(OrderParametersScene, RefusesTheContactFractionWithoutASheetAtCheck) {
  const std::string path = write(scene("  - {type: order_parameters, material: {E: 1.0e9}, compute: {contact_fraction: true}}"));
  const Result r = tendril("check " + path);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("compute.contact_fraction"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scene.yaml:23 (observers.1.compute.contact_fraction)"), std::string::npos) << r.out;
}

TEST_F(OrderParametersScene, EnergiesNeedTheStiffness) {
  Result r = tendril("check " + write(scene("  - {type: order_parameters}")));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("material.E"), std::string::npos) << r.out;
  r = tendril("check " + write(scene("  - {type: order_parameters, compute: {energies: false}}")));
  EXPECT_EQ(r.status, 0) << r.out;
  r = tendril("check " + write(scene("  - {type: order_parameters, body: rope, EI: 1.0}")));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no body named 'rope'"), std::string::npos) << r.out;
}
