// Symmetry planes, simply supported edges and exact clamps of the Loop shell through kernel
// mirror ties on meshes with an explicit ghost row (`ghost_layers: 1`, `edges: none`; the
// scenes are in tie_plates.hpp, the full convergence tables in bench/loop_shell_ties):
//  - `mirror: {i, j}` makes chosen lattice lines mirror lines of the triangulation, which a
//    symmetry tie needs to stand for a symmetric surface;
//  - a quarter of the square plate with two symmetry planes reproduces the full plate on the
//    same lattice (simply supported and clamped), and converges to the Navier value
//    0.00406235 q L^4 / D (Timoshenko & Woinowsky-Krieger, Table 8, nu = 0.3);
//  - simply supported edges as half-turn ties converge faster than second order;
//  - the clamped plate with the edge row held and the ghost row tied evenly to the first
//    interior row converges at second order to 0.001265319 q L^4 / D (Taylor & Govindjee 2004).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "meshes.hpp"
#include "tie_plates.hpp"

using namespace tie_plates;

namespace {

// Triangles as sets of lattice positions, rounded to the grid (spacing 1 in both directions).
std::set<std::array<long, 6>> triangles(const tendril::Mesh& m) {
  std::set<std::array<long, 6>> out;
  for (int c = 0; c < m.num_cells(); ++c) {
    std::array<std::array<long, 2>, 3> v;
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 2; ++d) v[k][d] = std::lround(m.nodes[m.cells[3 * c + k]][d]);
    std::sort(v.begin(), v.end());
    out.insert({v[0][0], v[0][1], v[1][0], v[1][1], v[2][0], v[2][1]});
  }
  return out;
}

// Does reflecting x -> 2c - x map every triangle onto a triangle of the mesh, where the image
// lies inside the mesh's bounding box and touches a real node (the generator drops the ghost
// triangles that touch none: they are in no element's one-ring)? Real nodes: [0, nx] x [0, ny].
bool mirror_symmetric(const tendril::Mesh& m, long c, long nx, long ny) {
  const auto tris = triangles(m);
  long lo = 0, hi = 0;
  for (const auto& p : m.nodes) lo = std::min(lo, std::lround(p[0])), hi = std::max(hi, std::lround(p[0]));
  for (const auto& t : tris) {
    std::array<std::array<long, 2>, 3> v = {{{2 * c - t[0], t[1]}, {2 * c - t[2], t[3]}, {2 * c - t[4], t[5]}}};
    bool inside = true, real = false;
    for (const auto& p : v) {
      inside = inside && p[0] >= lo && p[0] <= hi;
      real = real || (p[0] >= 0 && p[0] <= nx && p[1] >= 0 && p[1] <= ny);
    }
    if (!inside || !real) continue;
    std::sort(v.begin(), v.end());
    if (!tris.count({v[0][0], v[0][1], v[1][0], v[1][1], v[2][0], v[2][1]})) return false;
  }
  return true;
}

}  // namespace

TEST(MirroredLattice, MirrorLinesAreMirrorLinesOfTheTriangulation) {
  using tendril::loop_shell::rectangle;
  // Unit cells so that lattice positions are integers; 8 x 6 cells, one ghost row.
  const auto uniform = rectangle(8, 6, 8, 6, 1);
  EXPECT_FALSE(mirror_symmetric(uniform, 0, 8, 6));  // one diagonal direction: not symmetric
  const auto edges = rectangle(8, 6, 8, 6, 1, {0, 0, 0}, {{0, 8}, {0, 6}});
  EXPECT_TRUE(mirror_symmetric(edges, 0, 8, 6));
  EXPECT_TRUE(mirror_symmetric(edges, 8, 8, 6));
  EXPECT_FALSE(mirror_symmetric(edges, 4, 8, 6));
  const auto centre = rectangle(8, 6, 8, 6, 1, {0, 0, 0}, {{4}, {3}});
  EXPECT_TRUE(mirror_symmetric(centre, 4, 8, 6));
  EXPECT_FALSE(mirror_symmetric(centre, 0, 8, 6));
  // A line outside the lattice (ghost rows included) is an input error naming the key.
  try {
    ShellModel m(plate_body(1, 1, 4, 4, {6}, {}));
    ADD_FAILURE() << "no error for a mirror line outside the lattice";
  } catch (const tendril::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mirror line 6 is outside the lattice (-1..5)"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().key, "bodies.0.mesh.mirror.i") << e.what();
  }
}

TEST(SymmetryPlanes, QuarterPlatesReproduceTheFullPlateAndConvergeToNavier) {
  const double navier = 0.00406235;
  std::vector<double> err;
  for (int n : {8, 16, 32}) {
    int eq_full = 0, eq_quarter = 0;
    const double full = full_plate(false, n, Mirror::centre, &eq_full), quarter = quarter_plate(false, n, false, &eq_quarter);
    err.push_back(std::abs(full / navier - 1));
    std::printf("simply supported plate %dx%d, mirror lines at the centre lines: full %.9f, quarter %.9f (%d / %d "
                "equations), Navier %.8f, error %.2e\n", n, n, full, quarter, eq_full, eq_quarter, navier, full / navier - 1);
    EXPECT_NEAR(quarter / full, 1.0, 1e-9) << n;
    EXPECT_LT(eq_quarter, eq_full / 3);
  }
  // At least second order (the centre vertex, where two mirror lines cross, is irregular).
  EXPECT_LT(err[1], 0.3 * err[0]);
  EXPECT_LT(err[2], 0.3 * err[1]);
  EXPECT_LT(err[2], 5e-3);
  // Clamped too, with the quarter's clamped edges also mirror lines.
  const double full = full_plate(true, 16, Mirror::edges_and_centre), quarter = quarter_plate(true, 16, true);
  EXPECT_NEAR(quarter / full, 1.0, 1e-9);
}

TEST(SimplySupportedByTies, HalfTurnGhostTiesConvergeFasterThanSecondOrderToNavier) {
  // The uniform lattice (no mirror lines): the ghost row is the half-turn image of the first
  // interior row, which makes w and its normal curvature (nearly) vanish along the edge.
  const double navier = 0.00406235;
  std::vector<double> err;
  for (int n : {8, 16, 32}) {
    const double w = full_plate(false, n, Mirror::none);
    err.push_back(std::abs(w / navier - 1));
    std::printf("simply supported plate %dx%d, half-turn ghost ties: w_c D/(q L^4) = %.9f (Navier %.8f), error %.2e\n", n, n,
                w, navier, w / navier - 1);
  }
  EXPECT_LT(err[1], 0.25 * err[0]);
  EXPECT_LT(err[2], 0.25 * err[1]);
  EXPECT_LT(err[2], 5e-4);
}

TEST(ExactClamp, ClampedPlateWithEvenGhostTiesConvergesAtSecondOrder) {
  const double reference = 0.001265319;  // Taylor & Govindjee 2004
  std::vector<double> w, err;
  for (int n : {8, 16, 32}) {
    w.push_back(full_plate(true, n, Mirror::edges));
    err.push_back(w.back() / reference - 1);
    std::printf("clamped plate %dx%d, edge row held + even ghost ties: w_c D/(q L^4) = %.7f (reference %.9f), error %+.3e\n",
                n, n, w.back(), reference, err.back());
  }
  // The limit surface's deflection along the edge is O(h^2) (the edge row is held, not its
  // limit points), so the plate is slightly soft and the error falls by 4 per halving;
  // the second-order Richardson extrapolation of the two finest meshes lands on the value.
  for (std::size_t i = 0; i < err.size(); ++i) EXPECT_GT(err[i], 0.0) << i;
  EXPECT_GT(err[0] / err[1], 3.5);
  EXPECT_GT(err[1] / err[2], 3.5);
  EXPECT_NEAR((4 * w[2] - w[1]) / 3 / reference, 1.0, 5e-3);
}
