// Mass, output fields and the OBJ reader of the loop_shell body.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "shell_fixture.hpp"

using shell_test::ShellModel;

namespace {

std::string sphere(int level, const std::string& extra) {
  return "bodies:\n  - name: s\n    element: loop_shell\n    mesh: {generator: icosphere, radius: 0.5, level: " +
         std::to_string(level) + "}\n    material: {E: 2.0e6, nu: 0.25, density: 800}\n    thickness: 0.01\n" + extra;
}

// Local blocks have varying sizes; this sink reads the size from the couplings.
class MassTotal : public tendril::LocalSink {
 public:
  explicit MassTotal(const tendril::CouplingList& c) : c_(c) { request_ = {false, false, true}; }
  void add(int g, const double*, const double* M) override {
    const int m = 3 * c_.group_size(g);
    for (int i = 0; i < m * m; ++i) total += M[i];
  }
  void add_energy(int, double) override {}
  double total = 0;
 private:
  const tendril::CouplingList& c_;
};

}  // namespace

TEST(ShellMass, TotalMassIsDensityTimesThicknessTimesArea) {
  // Sum over all entries of M = 3 * \int rho h (sum_a N_a)^2 dA = 3 rho h A_limit; the limit
  // surface's area approaches 4 pi R^2 (within 0.5% at level 3). Lumped and consistent agree
  // exactly (row sums).
  double totals[3];
  int k = 0;
  for (auto [level, mass] : {std::pair{3, "lumped"}, {3, "consistent"}, {4, "lumped"}}) {
    ShellModel m(sphere(level, std::string("    mass: ") + mass + "\n"));
    const auto& el = const_cast<tendril::Element&>(m.body());
    ASSERT_TRUE(el.has_mass());
    MassTotal sink(el.couplings());
    const_cast<tendril::Element&>(el).mass(m.view(), sink);
    totals[k++] = sink.total;
  }
  const double expected = 3 * 800 * 0.01 * 4 * M_PI * 0.25;
  // The limit surface lies inside the sphere through the nodes: area deficit ~1% at level 3,
  // shrinking about 4x per level.
  const double deficit3 = 1 - totals[0] / expected, deficit4 = 1 - totals[2] / expected;
  EXPECT_GT(deficit3, 0.0);
  EXPECT_LT(deficit3, 0.02);
  EXPECT_LT(deficit4, deficit3 / 3);
  EXPECT_NEAR(totals[1] / totals[0], 1.0, 1e-12);
}

TEST(ShellOutput, StrainFieldsOfAUniformScaling) {
  // x = lambda X scales the limit surface exactly: the membrane strain trace is lambda^2 - 1
  // and the membrane energy density K (1 + nu) ((lambda^2 - 1)/2)^2 at every element; the
  // bending strain trace is (1 - lambda) tr(abar^-1 bbar) ~ (lambda - 1) 2/R.
  ShellModel m(sphere(3, ""));
  const double lambda = 1.02, E = 2.0e6, nu = 0.25, h = 0.01, R = 0.5;
  auto& x = m.model.state().x;
  for (double& v : x) v *= lambda;
  const tendril::OutputGeometry out = m.body().output(m.view());
  ASSERT_EQ(out.cell_fields.size(), 5u);
  const int cells = int(out.cells.size()) / 3;
  EXPECT_EQ(cells, 1280);
  double mean_bending = 0;
  const double K = E * h / (1 - nu * nu), e = (lambda * lambda - 1) / 2;
  for (int c = 0; c < cells; ++c) {
    EXPECT_NEAR(out.cell_fields[0].values[c], lambda * lambda - 1, 1e-12);
    // Curvature is a second derivative: pointwise within 10% (worst next to the valence-5
    // vertices), 2% on average (the limit surface is not exactly spherical).
    EXPECT_NEAR(out.cell_fields[1].values[c] / ((lambda - 1) * 2 / R), 1.0, 0.1);
    mean_bending += out.cell_fields[1].values[c] / ((lambda - 1) * 2 / R) / cells;
    EXPECT_NEAR(out.cell_fields[2].values[c] / (K * (1 + nu) * e * e), 1.0, 1e-10);
  }
  EXPECT_NEAR(mean_bending, 1.0, 0.02);
  for (std::size_t i = 0; i < out.points.size(); ++i)
    EXPECT_NEAR(shell_test::norm(out.points[i]) / (lambda * R), 1.0, 1e-2);
}

TEST(ShellOutput, EnclosedVolumeSharesSumToThePressureVolume) {
  // The pressure potential is -p V; the output's per-element volume shares must sum to the
  // same V, which approaches 4/3 pi R^3 (the limit surface lies slightly inside the nodes).
  ShellModel m(sphere(3, "    pressure: 7.0\n"));
  m.system->evaluate(false);
  const double V_pressure = -m.energy_part("s.pressure") / 7.0;
  const auto out = m.body().output(m.view());
  double V = 0;
  for (double v : out.cell_fields[4].values) V += v;
  EXPECT_NEAR(V / V_pressure, 1.0, 1e-12);
  EXPECT_NEAR(V / (4.0 / 3.0 * M_PI * 0.125), 1.0, 0.02);
  EXPECT_LT(V, 4.0 / 3.0 * M_PI * 0.125);
}

TEST(ObjMesh, SameModelAsTheGenerator) {
  // An icosphere written to OBJ and read back gives the same body: same energy parts after
  // the same deformation (here: a shrunk reference and a pressure).
  const std::string extra = "    reference_scale: 0.9\n    pressure: 100.0\n";
  ShellModel a(sphere(1, extra));
  const auto dir = std::filesystem::temp_directory_path() / "loop_shell_obj_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "sphere.obj";
  {
    std::ofstream out(file);
    out.precision(17);
    out << "# icosphere level 1\n";
    const auto& X = a.model.reference_positions();
    for (std::size_t i = 0; i < X.size(); i += 3) out << "v " << X[i] << ' ' << X[i + 1] << ' ' << X[i + 2] << '\n';
    const auto geometry = a.body().output(a.view());
    for (std::size_t c = 0; c < geometry.cells.size(); c += 3)
      out << "f " << geometry.cells[c] + 1 << "/1 " << geometry.cells[c + 1] + 1 << ' ' << geometry.cells[c + 2] + 1 << '\n';
  }
  ShellModel b("bodies:\n  - name: s\n    element: loop_shell\n    mesh: {generator: obj_triangles, file: " +
               file.string() + "}\n    material: {E: 2.0e6, nu: 0.25, density: 800}\n    thickness: 0.01\n" + extra);
  a.system->evaluate(false);
  b.system->evaluate(false);
  for (const char* part : {"s.membrane", "s.bending", "s.pressure"})
    EXPECT_NEAR(a.energy_part(part), b.energy_part(part), 1e-9 * std::abs(a.energy_part(part))) << part;
  std::filesystem::remove_all(dir);
}
