// The kernel's mesh generators (core/src/mesh_generators.cpp), called through the registry as
// the scene loader does: geometry against closed forms, reproducible perturbations, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "tendril/plugin_loader.hpp"
#include "tendril/registry.hpp"

using namespace tendril;

namespace {

class MeshGenerators : public ::testing::Test {
 protected:
  MeshGenerators() : loader_(registry_) {}  // the loader registers the built-in generators

  // The schema's defaults, then `values`, as the scene loader would hand them over.
  Mesh generate(const std::string& generator, const std::map<std::string, ParamValue>& values, const std::string& dir = "") {
    const TypeInfo* t = registry_.find(Kind::MeshGenerator, generator);
    EXPECT_NE(t, nullptr) << generator;
    Params p;
    p.set_origin({"scene.yaml", 4, "bodies.0.mesh"});
    for (const auto& s : t->schema.specs())
      if (s.default_value) p.set(s.name, *s.default_value);
    for (const auto& [k, v] : values) {
      EXPECT_NE(t->schema.find(k), nullptr) << generator << " has no parameter " << k;
      p.set(k, v, {"scene.yaml", 5, "bodies.0.mesh." + k});
    }
    return t->mesh_generator(p, dir);
  }

  Registry registry_;
  PluginLoader loader_;
};

double distance(const std::array<double, 3>& a, const std::vector<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// A temporary folder removed at the end of the test.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    char tmpl[] = "/tmp/tendril_mesh_XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

}  // namespace

TEST_F(MeshGenerators, RingIsAClosedCircle) {
  const Mesh m = generate("ring", {{"radius", 0.25}, {"elements", std::int64_t(12)}, {"center", std::vector<double>{1, 2, 3}}});
  ASSERT_EQ(m.num_nodes(), 12);
  EXPECT_EQ(m.num_cells(), 12);
  EXPECT_TRUE(m.closed);
  EXPECT_EQ(m.nodes_per_cell, 2);
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(distance(m.nodes[i], {1, 2, 3}), 0.25, 1e-15);
    EXPECT_NEAR(m.nodes[i][2], 3.0, 1e-15);  // default normal z
    EXPECT_EQ(m.cells[2 * i], i);
    EXPECT_EQ(m.cells[2 * i + 1], (i + 1) % 12);
  }
  // Equal elements: every chord is 2 R sin(pi / n).
  for (int i = 0; i < 12; ++i) {
    const auto& a = m.nodes[i];
    const auto& b = m.nodes[(i + 1) % 12];
    EXPECT_NEAR(distance(a, {b[0], b[1], b[2]}), 2 * 0.25 * std::sin(M_PI / 12), 1e-15);
  }
  // Starts on the x axis for the default normal.
  EXPECT_NEAR(m.nodes[0][0], 1.25, 1e-15);
  EXPECT_NEAR(m.nodes[0][1], 2.0, 1e-15);
}

TEST_F(MeshGenerators, RingLiesInThePlaneOfItsNormal) {
  const std::vector<double> n{1, 1, 0};
  const Mesh m = generate("ring", {{"radius", 2.0}, {"elements", std::int64_t(7)}, {"normal", n}});
  for (const auto& p : m.nodes) {
    EXPECT_NEAR((p[0] + p[1]) / std::sqrt(2.0), 0.0, 1e-14);
    EXPECT_NEAR(distance(p, {0, 0, 0}), 2.0, 1e-14);
  }
}

TEST_F(MeshGenerators, RingPerturbationIsBoundedAndReproducible) {
  const double amp = 1e-3, R = 0.1;
  auto ring = [&](std::int64_t seed) {
    return generate("ring", {{"radius", R}, {"elements", std::int64_t(64)}, {"perturbation", amp}, {"seed", seed}});
  };
  const Mesh a = ring(3), b = ring(3), c = ring(4);
  double largest = 0;
  for (int i = 0; i < a.num_nodes(); ++i) {
    const auto& p = a.nodes[i];
    // Out of plane only: the in-plane radius is unchanged.
    EXPECT_NEAR(std::hypot(p[0], p[1]), R, 1e-15);
    EXPECT_LE(std::fabs(p[2]), amp * (1 + 1e-12));
    largest = std::max(largest, std::fabs(p[2]));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p[k], b.nodes[i][k]) << "same seed, same ring";
  }
  // The amplitude is the largest deflection (the documented meaning of `perturbation`).
  EXPECT_NEAR(largest, amp, 1e-15);
  double diff = 0;
  for (int i = 0; i < a.num_nodes(); ++i) diff = std::max(diff, std::fabs(a.nodes[i][2] - c.nodes[i][2]));
  EXPECT_GT(diff, 0.1 * amp) << "different seeds give different rings";
}

TEST_F(MeshGenerators, RingWithZeroNormalIsAnInputError) {
  EXPECT_THROW(generate("ring", {{"radius", 1.0}, {"elements", std::int64_t(8)}, {"normal", std::vector<double>{0, 0, 0}}}),
               InputError);
}

TEST_F(MeshGenerators, LineHasEqualElements) {
  const Mesh m = generate("line", {{"start", std::vector<double>{0, 1, 0}}, {"end", std::vector<double>{3, 1, 4}},
                                   {"elements", std::int64_t(5)}});
  ASSERT_EQ(m.num_nodes(), 6);
  EXPECT_EQ(m.num_cells(), 5);
  EXPECT_FALSE(m.closed);
  for (int i = 0; i <= 5; ++i) {
    EXPECT_NEAR(m.nodes[i][0], 3.0 * i / 5, 1e-15);
    EXPECT_NEAR(m.nodes[i][1], 1.0, 1e-15);
    EXPECT_NEAR(m.nodes[i][2], 4.0 * i / 5, 1e-15);
  }
  EXPECT_EQ(m.cells.back(), 5);
  EXPECT_THROW(generate("line", {{"start", std::vector<double>{1, 1, 1}}, {"end", std::vector<double>{1, 1, 1}},
                                 {"elements", std::int64_t(2)}}),
               InputError);
}

TEST_F(MeshGenerators, ArcSpansItsAngle) {
  const double R = 1.5, start = 0.25, angle = M_PI / 3;
  const Mesh m = generate("arc", {{"radius", R}, {"elements", std::int64_t(6)}, {"angle", angle}, {"start_angle", start}});
  ASSERT_EQ(m.num_nodes(), 7);
  EXPECT_EQ(m.num_cells(), 6);
  EXPECT_FALSE(m.closed);
  for (int i = 0; i <= 6; ++i) {
    const double phi = start + angle * i / 6;
    EXPECT_NEAR(m.nodes[i][0], R * std::cos(phi), 1e-15);
    EXPECT_NEAR(m.nodes[i][1], R * std::sin(phi), 1e-15);
    EXPECT_EQ(m.nodes[i][2], 0.0);
  }
}

TEST_F(MeshGenerators, PolylineFromAFileRelativeToTheScene) {
  TempDir dir;
  std::ofstream(dir.path / "curve.txt") << "# a comment line\n0 0 0\n1 0 0   # trailing comment\n\n1 2 0\n1 2 3\n";
  const Mesh m = generate("polyline", {{"file", std::string("curve.txt")}}, dir.path.string());
  ASSERT_EQ(m.num_nodes(), 4);
  EXPECT_EQ(m.num_cells(), 3);
  EXPECT_FALSE(m.closed);
  EXPECT_EQ(m.nodes[2][1], 2.0);
  EXPECT_EQ(m.nodes[3][2], 3.0);
  const Mesh c = generate("polyline", {{"file", (dir.path / "curve.txt").string()}, {"closed", true}});
  EXPECT_EQ(c.num_cells(), 4);
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.cells.back(), 0);
}

TEST_F(MeshGenerators, PolylineErrorsNameTheFileAndLine) {
  TempDir dir;
  std::ofstream(dir.path / "bad.txt") << "0 0 0\n1 0 0\n2 zero 0\n";
  try {
    generate("polyline", {{"file", std::string("bad.txt")}}, dir.path.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, (dir.path / "bad.txt").string());
    EXPECT_EQ(e.where().line, 3);
  }
  try {
    generate("polyline", {{"file", std::string("absent.txt")}}, dir.path.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "bodies.0.mesh.file");
    EXPECT_NE(std::string(e.what()).find("absent.txt"), std::string::npos);
  }
}

TEST_F(MeshGenerators, ExplicitMesh) {
  const Mesh m = generate("explicit", {{"nodes", RealTable{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}, {"cells", RealTable{{0, 1, 2}}},
                                       {"orientations", RealTable{{2, 0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 1}}}});
  EXPECT_EQ(m.num_nodes(), 3);
  EXPECT_EQ(m.nodes_per_cell, 3);
  EXPECT_EQ(m.num_cells(), 1);
  ASSERT_EQ(m.orientations.size(), 3u);
  EXPECT_EQ(m.orientations[0][0], 1.0);  // normalized
}

TEST_F(MeshGenerators, ExplicitMeshWithBadCellsIsAnInputError) {
  const RealTable nodes{{0, 0, 0}, {1, 0, 0}};
  for (const RealTable& cells : {RealTable{{0, 2}}, RealTable{{0, -1}}, RealTable{{0, 0.5}}, RealTable{{0, 1}, {0}}, RealTable{}}) {
    try {
      generate("explicit", {{"nodes", nodes}, {"cells", cells}});
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().key, "bodies.0.mesh.cells") << e.what();
      EXPECT_EQ(e.where().line, 5) << e.what();
    }
  }
}
