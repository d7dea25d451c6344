// The Loop box-spline basis and the limit-surface evaluation (regular and irregular).
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "loop_basis.hpp"
#include "meshes.hpp"
#include "subdivision_surface.hpp"

using namespace tendril::loop_shell;

namespace {

// A regular three-direction lattice of (n+1)^2 points with random heights; triangles
// (i,j),(i+1,j),(i,j+1) and (i+1,j),(i+1,j+1),(i,j+1). Lattice directions are 60 degrees apart.
struct Lattice {
  int n;
  std::vector<Eigen::Vector3d> p;
  int id(int i, int j) const { return i * (n + 1) + j; }
  Eigen::Vector3d at(int i, int j) const { return p[id(i, j)]; }
};

Lattice random_lattice(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  Lattice L{n, {}};
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      L.p.emplace_back(i + 0.5 * j + U(rng), 0.866 * j + U(rng), U(rng) * 5);
  return L;
}

ControlNet lattice_net(const Lattice& L) {
  ControlNet net;
  net.num_real = int(L.p.size());
  for (int i = 0; i < L.n; ++i)
    for (int j = 0; j < L.n; ++j) {
      net.triangles.push_back({L.id(i, j), L.id(i + 1, j), L.id(i, j + 1)});
      net.triangles.push_back({L.id(i + 1, j), L.id(i + 1, j + 1), L.id(i, j + 1)});
    }
  return net;
}

struct Eval { Eigen::Vector3d x, x1, x2, x11, x22, x12; };

// Limit surface over the upright lattice triangle with corner (i, j), by the box spline.
Eval box_spline(const Lattice& L, int i, int j, double v, double w) {
  const RegularBasis b = regular_basis(v, w);
  Eval e{};
  e.x = e.x1 = e.x2 = e.x11 = e.x22 = e.x12 = Eigen::Vector3d::Zero();
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector3d P = L.at(i + kRegularLattice[k][0], j + kRegularLattice[k][1]);
    e.x += b.N[k] * P; e.x1 += b.N_1[k] * P; e.x2 += b.N_2[k] * P;
    e.x11 += b.N_11[k] * P; e.x22 += b.N_22[k] * P; e.x12 += b.N_12[k] * P;
  }
  return e;
}

// One step of Loop subdivision on the lattice with the regular masks (vertex 10/16 and 1/16,
// edge 3/8 and 1/8), written out directly from the lattice geometry.
Lattice subdivide(const Lattice& L) {
  const int n = L.n;
  Lattice F{2 * n, std::vector<Eigen::Vector3d>((2 * n + 1) * (2 * n + 1), Eigen::Vector3d::Zero())};
  auto in = [&](int i, int j) { return i >= 0 && j >= 0 && i <= n && j <= n; };
  const int ring[6][2] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      bool ok = true;
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for (auto& r : ring) { ok &= in(i + r[0], j + r[1]); if (ok) s += L.at(i + r[0], j + r[1]); }
      if (ok) F.p[F.id(2 * i, 2 * j)] = 10.0 / 16 * L.at(i, j) + s / 16;
      // Edges from (i,j) in directions (1,0), (0,1) and from (i+1,j) to (i,j+1).
      if (in(i + 1, j) && in(i, j + 1) && in(i + 1, j - 1))
        F.p[F.id(2 * i + 1, 2 * j)] = 0.375 * (L.at(i, j) + L.at(i + 1, j)) + 0.125 * (L.at(i, j + 1) + L.at(i + 1, j - 1));
      if (in(i, j + 1) && in(i + 1, j) && in(i - 1, j + 1))
        F.p[F.id(2 * i, 2 * j + 1)] = 0.375 * (L.at(i, j) + L.at(i, j + 1)) + 0.125 * (L.at(i + 1, j) + L.at(i - 1, j + 1));
      if (in(i + 1, j) && in(i, j + 1) && in(i + 1, j + 1))
        F.p[F.id(2 * i + 1, 2 * j + 1)] = 0.375 * (L.at(i + 1, j) + L.at(i, j + 1)) + 0.125 * (L.at(i, j) + L.at(i + 1, j + 1));
    }
  return F;
}

}  // namespace

TEST(LoopBasis, PartitionOfUnityAndLinearPrecision) {
  // A flat undistorted lattice maps parameters affinely: x(v, w) = P3 + v (P6-P3) + w (P7-P3).
  Lattice L{8, {}};
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) L.p.emplace_back(i + 0.5 * j, std::sqrt(0.75) * j, 0.0);
  for (double v : {0.0, 0.2, 0.7})
    for (double w : {0.0, 0.1, 0.3}) {
      if (v + w > 1) continue;
      const RegularBasis b = regular_basis(v, w);
      double s = 0, s1 = 0, s11 = 0;
      for (int k = 0; k < 12; ++k) { s += b.N[k]; s1 += b.N_1[k]; s11 += b.N_11[k] + b.N_12[k]; }
      EXPECT_NEAR(s, 1.0, 1e-14);
      EXPECT_NEAR(s1, 0.0, 1e-13);
      EXPECT_NEAR(s11, 0.0, 1e-12);
      const Eval e = box_spline(L, 3, 3, v, w);
      const Eigen::Vector3d expect = L.at(3, 3) + v * (L.at(4, 3) - L.at(3, 3)) + w * (L.at(3, 4) - L.at(3, 3));
      EXPECT_NEAR((e.x - expect).norm(), 0.0, 1e-13);
      EXPECT_NEAR((e.x1 - (L.at(4, 3) - L.at(3, 3))).norm(), 0.0, 1e-13);
      EXPECT_NEAR(e.x11.norm() + e.x22.norm() + e.x12.norm(), 0.0, 1e-12);
    }
}

TEST(LoopBasis, RefinementRelationOfTheBoxSpline) {
  // The box spline is the limit of regular Loop subdivision, so evaluating the coarse patch
  // and the patch of the subdivided net at the same surface point must agree, including
  // derivatives (parameters scale by 2). This pins every coefficient of the 12 polynomials.
  const Lattice L = random_lattice(10, 7);
  const Lattice F = subdivide(L);
  const double pts[][2] = {{0.1, 0.2}, {0.3, 0.15}, {0.05, 0.4}, {0.6, 0.1}, {0.1, 0.7}, {0.2, 0.25}};
  for (auto& p : pts) {
    const double v = p[0], w = p[1];
    const Eval c = box_spline(L, 4, 4, v, w);
    const double fi = 8 + 2 * v, fj = 8 + 2 * w;
    const int I = int(std::floor(fi)), J = int(std::floor(fj));
    const double fv = fi - I, fw = fj - J;
    ASSERT_LE(fv + fw, 1.0);  // the chosen points fall in upright fine triangles
    const Eval f = box_spline(F, I, J, fv, fw);
    EXPECT_NEAR((c.x - f.x).norm(), 0.0, 1e-12);
    EXPECT_NEAR((c.x1 - 2 * f.x1).norm(), 0.0, 1e-11);
    EXPECT_NEAR((c.x2 - 2 * f.x2).norm(), 0.0, 1e-11);
    EXPECT_NEAR((c.x11 - 4 * f.x11).norm(), 0.0, 1e-10);
    EXPECT_NEAR((c.x22 - 4 * f.x22).norm(), 0.0, 1e-10);
    EXPECT_NEAR((c.x12 - 4 * f.x12).norm(), 0.0, 1e-10);
  }
}

namespace {
Eval surface_eval(const SubdivisionSurface& S, const std::vector<Eigen::Vector3d>& X, int e,
                  double v, double w, int min_sub = 0) {
  const PointShape s = S.shape(e, v, w, min_sub);
  const auto& nodes = S.control_nodes(e);
  Eval r{};
  r.x = r.x1 = r.x2 = r.x11 = r.x22 = r.x12 = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Eigen::Vector3d& P = X[nodes[k]];
    r.x += s.N[k] * P; r.x1 += s.N_1[k] * P; r.x2 += s.N_2[k] * P;
    r.x11 += s.N_11[k] * P; r.x22 += s.N_22[k] * P; r.x12 += s.N_12[k] * P;
  }
  return r;
}
void expect_same(const Eval& a, const Eval& b, double tol) {
  EXPECT_NEAR((a.x - b.x).norm(), 0.0, tol);
  EXPECT_NEAR((a.x1 - b.x1).norm(), 0.0, tol);
  EXPECT_NEAR((a.x2 - b.x2).norm(), 0.0, tol);
  EXPECT_NEAR((a.x11 - b.x11).norm(), 0.0, 10 * tol);
  EXPECT_NEAR((a.x22 - b.x22).norm(), 0.0, 10 * tol);
  EXPECT_NEAR((a.x12 - b.x12).norm(), 0.0, 10 * tol);
}
}  // namespace

TEST(SubdivisionSurface, RegularPatchFoundFromTopology) {
  // The surface class finds the 12 control points from the mesh connectivity alone; it must
  // reproduce the lattice-indexed box spline, both directly and through 1-3 forced
  // subdivision levels (which exercises the irregular-vertex path on a known surface).
  const Lattice L = random_lattice(8, 3);
  ControlNet net = lattice_net(L);
  const int tri = 2 * (4 * 8 + 4);  // upright triangle with corner (4, 4)
  SubdivisionSurface S(net, {tri, tri + 1});
  EXPECT_TRUE(S.regular(0));
  EXPECT_EQ(S.control_nodes(0).size(), 12u);
  for (auto [v, w] : {std::pair{0.2, 0.3}, {0.7, 0.1}, {0.1, 0.8}, {0.3, 0.33}}) {
    const Eval ref = box_spline(L, 4, 4, v, w);
    expect_same(surface_eval(S, L.p, 0, v, w), ref, 1e-12);
    for (int levels = 1; levels <= 3; ++levels) expect_same(surface_eval(S, L.p, 0, v, w, levels), ref, 1e-10);
  }
}

namespace {
std::vector<Eigen::Vector3d> positions(const tendril::Mesh& m) {
  std::vector<Eigen::Vector3d> X;
  for (auto& p : m.nodes) X.emplace_back(p[0], p[1], p[2]);
  return X;
}
ControlNet closed_net(const tendril::Mesh& m) {
  ControlNet net;
  net.num_real = m.num_nodes();
  for (int c = 0; c < m.num_cells(); ++c) net.triangles.push_back({m.cells[3 * c], m.cells[3 * c + 1], m.cells[3 * c + 2]});
  return net;
}
std::vector<int> all_cells(const tendril::Mesh& m) {
  std::vector<int> e(m.num_cells());
  for (int c = 0; c < m.num_cells(); ++c) e[c] = c;
  return e;
}
// (v, w) of the point with barycentric weight bp on vertex P and bq on Q in triangle t.
std::pair<double, double> params(const std::array<int, 3>& t, int P, double bp, int Q, double bq) {
  double b[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) { if (t[k] == P) b[k] += bp; if (t[k] == Q) b[k] += bq; }
  return {b[1], b[2]};
}
}  // namespace

TEST(SubdivisionSurface, IcosphereCounts) {
  const tendril::Mesh m = icosphere(1.0, 5);
  EXPECT_EQ(m.num_cells(), 20480);
  EXPECT_EQ(m.num_nodes(), 10242);
}

TEST(SubdivisionSurface, ContinuousAcrossIrregularVertex) {
  // Level 1: the 12 icosahedron vertices have valence 5, each element touches at most one.
  const tendril::Mesh m = icosphere(1.0, 1);
  const auto X = positions(m);
  const ControlNet net = closed_net(m);
  SubdivisionSurface S(net, all_cells(m));
  const int iv = 0;  // an icosahedron vertex: valence 5
  std::vector<int> fan;
  for (int e = 0; e < S.num_elements(); ++e)
    for (int v : net.triangles[e]) if (v == iv) fan.push_back(e);
  ASSERT_EQ(fan.size(), 5u);
  for (int e : fan) { EXPECT_FALSE(S.regular(e)); EXPECT_EQ(S.control_nodes(e).size(), 11u); }

  // (1) Across every edge of the fan (between two irregular elements) and the fan's outer
  // edges (irregular | regular): same point, same tangent along the edge, same normal.
  for (int e : fan) {
    const auto& t = net.triangles[e];
    for (int k = 0; k < 3; ++k) {
      const int P = t[k], Q = t[(k + 1) % 3];
      int f = -1;  // neighbour across P-Q
      for (int g = 0; g < S.num_elements(); ++g) {
        const auto& s = net.triangles[g];
        for (int j = 0; j < 3; ++j) if (s[j] == Q && s[(j + 1) % 3] == P) f = g;
      }
      ASSERT_GE(f, 0);
      for (double s : {0.1, 0.37, 0.8}) {
        auto [v1, w1] = params(t, P, 1 - s, Q, s);
        auto [v2, w2] = params(net.triangles[f], P, 1 - s, Q, s);
        const Eval a = surface_eval(S, X, e, v1, w1), b = surface_eval(S, X, f, v2, w2);
        EXPECT_NEAR((a.x - b.x).norm(), 0.0, 1e-12);
        const Eigen::Vector3d na = a.x1.cross(a.x2).normalized(), nb = b.x1.cross(b.x2).normalized();
        EXPECT_NEAR((na - nb).norm(), 0.0, 1e-10);
        EXPECT_GT(na.dot(a.x), 0.0);  // outward
      }
    }
  }
  // (2) Approaching the irregular vertex from every element of its fan: the points converge
  // to Loop's limit position (1 - n chi) x0 + chi sum x_i, chi = 1/(3/(8 beta) + n), and the
  // normals to one normal (tangent-plane continuity at the extraordinary point).
  const int n = 5;
  const double c = 3.0 / 8.0 + 0.25 * std::cos(2 * M_PI / n);
  const double beta = (5.0 / 8.0 - c * c) / n, chi = 1.0 / (3.0 / (8.0 * beta) + n);
  Eigen::Vector3d limit = (1 - n * chi) * X[iv];
  std::set<int> ring;
  for (int e : fan) for (int v : net.triangles[e]) if (v != iv) ring.insert(v);
  ASSERT_EQ(ring.size(), 5u);
  for (int r : ring) limit += chi * X[r];
  for (double eps : {1e-2, 1e-4}) {
    std::vector<Eigen::Vector3d> normals;
    for (int e : fan) {
      const auto& t = net.triangles[e];
      double b[3];
      for (int k = 0; k < 3; ++k) b[k] = t[k] == iv ? 1 - eps : eps / 2;
      const Eval a = surface_eval(S, X, e, b[1], b[2]);
      EXPECT_NEAR((a.x - limit).norm(), 0.0, 2 * eps);
      normals.push_back(a.x1.cross(a.x2).normalized());
    }
    for (auto& nn : normals) EXPECT_NEAR((nn - normals[0]).norm(), 0.0, 20 * std::sqrt(eps));
  }
}

TEST(SubdivisionSurface, IcosphereLimitSurfaceIsNearlySpherical) {
  // Convergence of the limit surface to the sphere the nodes lie on: the radius deviation
  // drops roughly 4x per level (second order in the mesh size).
  double previous = 1.0;
  for (int level = 1; level <= 4; ++level) {
    const tendril::Mesh m = icosphere(1.0, level);
    const auto X = positions(m);
    SubdivisionSurface S(closed_net(m), all_cells(m));
    double dev = 0;
    for (int e = 0; e < S.num_elements(); ++e)
      for (auto [v, w] : {std::pair{1.0 / 3, 1.0 / 3}, {0.1, 0.1}, {0.8, 0.1}})
        dev = std::max(dev, std::abs(surface_eval(S, X, e, v, w).x.norm() - 1.0));
    EXPECT_LT(dev, previous / 3.0) << "level " << level;
    previous = dev;
  }
}
