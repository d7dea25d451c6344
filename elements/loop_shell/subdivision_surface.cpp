#include "subdivision_surface.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "loop_basis.hpp"

namespace tendril::loop_shell {
namespace {

// A patch being subdivided: triangles over local vertices whose positions are rows of W
// (weights of the element's control vertices).
struct LocalMesh {
  std::vector<std::array<int, 3>> tri;
  Eigen::MatrixXd W;  // local vertices x control vertices
};

using EdgeMap = std::map<std::pair<int, int>, int>;  // directed edge (x, y) -> z of (x, y, z)

EdgeMap edge_map(const LocalMesh& m) {
  EdgeMap e;
  for (const auto& t : m.tri)
    for (int k = 0; k < 3; ++k) e[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  return e;
}

// The fan of vertex v: closed when the links a->b of its triangles (v, a, b) form one cycle.
Fan fan_of(const LocalMesh& m, int v, std::vector<int>* ring = nullptr) {
  std::map<int, int> next;
  for (const auto& t : m.tri)
    for (int k = 0; k < 3; ++k)
      if (t[k] == v) next[t[(k + 1) % 3]] = t[(k + 2) % 3];
  Fan f;
  f.valence = int(next.size());
  if (ring) { ring->clear(); for (auto& [a, b] : next) ring->push_back(a); }
  if (next.empty()) return f;
  int start = next.begin()->first, cur = start, steps = 0;
  while (true) {
    auto it = next.find(cur);
    if (it == next.end()) return f;
    cur = it->second;
    ++steps;
    if (cur == start) break;
    if (steps > f.valence) return f;
  }
  f.closed = steps == f.valence;
  return f;
}

// Loop's vertex weight for valence n (Loop 1987): beta = (5/8 - (3/8 + cos(2 pi/n)/4)^2)/n.
double loop_beta(int n) {
  const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
  return (5.0 / 8.0 - c * c) / n;
}

struct Subdivided {
  LocalMesh mesh;
  std::map<int, int> vertex_point;                 // old vertex -> new vertex
  std::map<std::pair<int, int>, int> edge_point;   // sorted old edge -> new vertex
};

// One Loop step, keeping only the new points whose stencils lie inside the patch.
Subdivided subdivide(const LocalMesh& m) {
  Subdivided s;
  std::vector<Eigen::VectorXd> rows;
  const int nv = int(m.W.rows());
  for (int v = 0; v < nv; ++v) {
    std::vector<int> ring;
    const Fan f = fan_of(m, v, &ring);
    if (!f.closed) continue;
    const double b = loop_beta(f.valence);
    Eigen::VectorXd r = (1.0 - f.valence * b) * m.W.row(v).transpose();
    for (int a : ring) r += b * m.W.row(a).transpose();
    s.vertex_point[v] = int(rows.size());
    rows.push_back(r);
  }
  const EdgeMap em = edge_map(m);
  for (const auto& [e, c] : em) {
    const auto [x, y] = e;
    if (x > y) continue;
    auto other = em.find({y, x});
    if (other == em.end()) continue;
    const int d = other->second;
    Eigen::VectorXd r = 0.375 * (m.W.row(x) + m.W.row(y)).transpose() +
                        0.125 * (m.W.row(c) + m.W.row(d)).transpose();
    s.edge_point[{x, y}] = int(rows.size());
    rows.push_back(r);
  }
  s.mesh.W.resize(int(rows.size()), m.W.cols());
  for (int i = 0; i < int(rows.size()); ++i) s.mesh.W.row(i) = rows[i].transpose();
  auto vp = [&](int v) { auto it = s.vertex_point.find(v); return it == s.vertex_point.end() ? -1 : it->second; };
  auto ep = [&](int a, int b) {
    auto it = s.edge_point.find({std::min(a, b), std::max(a, b)});
    return it == s.edge_point.end() ? -1 : it->second;
  };
  for (const auto& t : m.tri) {
    const int a = vp(t[0]), b = vp(t[1]), c = vp(t[2]);
    const int ab = ep(t[0], t[1]), bc = ep(t[1], t[2]), ca = ep(t[2], t[0]);
    const std::array<std::array<int, 3>, 4> kids = {{{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}}};
    for (const auto& k : kids)
      if (k[0] >= 0 && k[1] >= 0 && k[2] >= 0) s.mesh.tri.push_back(k);
  }
  return s;
}

// The triangles of m touching any vertex of `t`, renumbered; `t` becomes triangle `*index`.
LocalMesh neighbourhood(const LocalMesh& m, const std::array<int, 3>& t, int* index) {
  std::map<int, int> renum;
  LocalMesh out;
  auto id = [&](int v) {
    auto [it, added] = renum.try_emplace(v, int(renum.size()));
    return it->second;
  };
  for (const auto& s : m.tri) {
    bool touches = false;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) touches |= s[k] == t[j];
    if (!touches) continue;
    if (s == t) *index = int(out.tri.size());
    out.tri.push_back({id(s[0]), id(s[1]), id(s[2])});
  }
  out.W.resize(int(renum.size()), m.W.cols());
  for (auto& [old, nw] : renum) out.W.row(nw) = m.W.row(old);
  return out;
}

// Shape functions over the control columns of m at (v, w) of triangle m.tri[t].
void evaluate(const LocalMesh& m, int t, double v, double w, int depth, int min_depth, PointShape& out) {
  const auto tri = m.tri[t];
  bool regular = true;
  for (int k = 0; k < 3; ++k) {
    const Fan f = fan_of(m, tri[k]);
    regular &= f.closed && f.valence == 6;
  }
  if (regular && depth >= min_depth) {
    const EdgeMap em = edge_map(m);
    auto third = [&](int x, int y) {
      auto it = em.find({x, y});
      if (it == em.end()) throw std::logic_error("loop_shell: incomplete regular patch");
      return it->second;
    };
    // Lattice numbering of loop_basis.hpp; each point is the third vertex of a known
    // directed edge.
    std::array<int, 12> P{};
    P[3] = tri[0]; P[6] = tri[1]; P[7] = tri[2];
    P[2] = third(P[6], P[3]);
    P[10] = third(P[7], P[6]);
    P[4] = third(P[3], P[7]);
    P[0] = third(P[2], P[3]);
    P[1] = third(P[3], P[4]);
    P[5] = third(P[6], P[2]);
    P[9] = third(P[6], P[5]);
    P[8] = third(P[4], P[7]);
    P[11] = third(P[8], P[7]);
    const RegularBasis b = regular_basis(v, w);
    const int nc = int(m.W.cols());
    out.resize(nc);
    for (int i = 0; i < 12; ++i)
      for (int c = 0; c < nc; ++c) {
        const double wc = m.W(P[i], c);
        if (wc == 0.0) continue;
        out.N[c] += b.N[i] * wc;
        out.N_1[c] += b.N_1[i] * wc;
        out.N_2[c] += b.N_2[i] * wc;
        out.N_11[c] += b.N_11[i] * wc;
        out.N_22[c] += b.N_22[i] * wc;
        out.N_12[c] += b.N_12[i] * wc;
      }
    return;
  }
  if (depth > 40) throw std::logic_error("loop_shell: evaluation point too close to an irregular vertex");
  // Subdivide and descend into the child triangle that contains (v, w).
  const Subdivided s = subdivide(m);
  auto vp = [&](int x) { return s.vertex_point.at(x); };
  auto ep = [&](int a, int b) { return s.edge_point.at({std::min(a, b), std::max(a, b)}); };
  const double u = 1.0 - v - w;
  std::array<int, 3> child;
  Eigen::Vector2d p0, p1, p2;  // child corners in the parent's (v, w)
  if (u >= 0.5) {
    child = {vp(tri[0]), ep(tri[0], tri[1]), ep(tri[2], tri[0])};
    p0 = {0, 0}; p1 = {0.5, 0}; p2 = {0, 0.5};
  } else if (v >= 0.5) {
    child = {vp(tri[1]), ep(tri[1], tri[2]), ep(tri[0], tri[1])};
    p0 = {1, 0}; p1 = {0.5, 0.5}; p2 = {0.5, 0};
  } else if (w >= 0.5) {
    child = {vp(tri[2]), ep(tri[2], tri[0]), ep(tri[1], tri[2])};
    p0 = {0, 1}; p1 = {0, 0.5}; p2 = {0.5, 0.5};
  } else {
    child = {ep(tri[0], tri[1]), ep(tri[1], tri[2]), ep(tri[2], tri[0])};
    p0 = {0.5, 0}; p1 = {0.5, 0.5}; p2 = {0, 0.5};
  }
  Eigen::Matrix2d J;
  J.col(0) = p1 - p0;
  J.col(1) = p2 - p0;
  const Eigen::Matrix2d Ji = J.inverse();
  const Eigen::Vector2d local = Ji * (Eigen::Vector2d(v, w) - p0);
  int index = -1;
  const LocalMesh sub = neighbourhood(s.mesh, child, &index);
  if (index < 0) throw std::logic_error("loop_shell: child triangle missing after subdivision");
  evaluate(sub, index, local.x(), local.y(), depth + 1, min_depth, out);
  // Pull the derivatives back to the parent parameters: d/dp = Ji^T d/dc, H_p = Ji^T H_c Ji.
  for (std::size_t c = 0; c < out.N.size(); ++c) {
    const Eigen::Vector2d g = Ji.transpose() * Eigen::Vector2d(out.N_1[c], out.N_2[c]);
    Eigen::Matrix2d H;
    H << out.N_11[c], out.N_12[c], out.N_12[c], out.N_22[c];
    const Eigen::Matrix2d Hp = Ji.transpose() * H * Ji;
    out.N_1[c] = g.x(); out.N_2[c] = g.y();
    out.N_11[c] = Hp(0, 0); out.N_22[c] = Hp(1, 1); out.N_12[c] = Hp(0, 1);
  }
}

}  // namespace

SubdivisionSurface::SubdivisionSurface(ControlNet net, std::vector<int> elements)
    : net_(std::move(net)), elements_(std::move(elements)) {
  const int nv = net_.num_vertices();
  vertex_triangles_.assign(nv, {});
  for (int t = 0; t < int(net_.triangles.size()); ++t)
    for (int v : net_.triangles[t]) {
      if (v < 0 || v >= nv) throw std::invalid_argument("loop_shell: triangle vertex out of range");
      vertex_triangles_[v].push_back(t);
    }
  nodes_.resize(elements_.size());
  regular_.resize(elements_.size());
  lattice_.resize(elements_.size());
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    std::set<int> nodes;
    std::set<int> verts;
    for (int v : net_.triangles[elements_[e]])
      for (int t : vertex_triangles_[v])
        for (int x : net_.triangles[t]) verts.insert(x);
    for (int x : verts) {
      if (x < net_.num_real) nodes.insert(x);
      else
        for (auto& [r, wgt] : net_.ghosts[x - net_.num_real]) nodes.insert(r);
    }
    nodes_[e].assign(nodes.begin(), nodes.end());
    // Regular: the patch is the 12-point lattice configuration (three closed fans of 6).
    LocalMesh patch;
    std::map<int, int> local;
    std::vector<int> back;
    auto id = [&](int x) {
      auto [it, added] = local.try_emplace(x, int(local.size()));
      if (added) back.push_back(x);
      return it->second;
    };
    std::set<int> tris;
    for (int x : net_.triangles[elements_[e]]) tris.insert(vertex_triangles_[x].begin(), vertex_triangles_[x].end());
    std::array<int, 3> me{};
    for (int t : tris) {
      const auto& s = net_.triangles[t];
      patch.tri.push_back({id(s[0]), id(s[1]), id(s[2])});
      if (t == elements_[e]) me = patch.tri.back();
    }
    bool regular = verts.size() == 12;
    for (int k = 0; k < 3 && regular; ++k) {
      const Fan f = fan_of(patch, me[k]);
      regular = f.closed && f.valence == 6;
    }
    regular_[e] = regular;
    if (regular) {
      const EdgeMap em = edge_map(patch);
      auto third = [&](int x, int y) { return em.at({x, y}); };
      std::array<int, 12> P{};
      P[3] = me[0]; P[6] = me[1]; P[7] = me[2];
      P[2] = third(P[6], P[3]); P[10] = third(P[7], P[6]); P[4] = third(P[3], P[7]);
      P[0] = third(P[2], P[3]); P[1] = third(P[3], P[4]); P[5] = third(P[6], P[2]);
      P[9] = third(P[6], P[5]); P[8] = third(P[4], P[7]); P[11] = third(P[8], P[7]);
      for (auto& p : P) p = back[p];
      lattice_[e] = P;
    }
  }
}

PointShape SubdivisionSurface::regular_shape(int e, double v, double w) const {
  const RegularBasis b = regular_basis(v, w);
  const auto& nodes = nodes_[e];
  PointShape out;
  out.resize(int(nodes.size()));
  auto scatter = [&](int node, int i, double wgt) {
    const int k = int(std::lower_bound(nodes.begin(), nodes.end(), node) - nodes.begin());
    out.N[k] += wgt * b.N[i];
    out.N_1[k] += wgt * b.N_1[i];
    out.N_2[k] += wgt * b.N_2[i];
    out.N_11[k] += wgt * b.N_11[i];
    out.N_22[k] += wgt * b.N_22[i];
    out.N_12[k] += wgt * b.N_12[i];
  };
  for (int i = 0; i < 12; ++i) {
    const int x = lattice_[e][i];
    if (x < net_.num_real) scatter(x, i, 1.0);
    else
      for (auto& [r, wgt] : net_.ghosts[x - net_.num_real]) scatter(r, i, wgt);
  }
  return out;
}

PointShape SubdivisionSurface::shape(int e, double v, double w, int min_subdivisions) const {
  if (regular_[e] && min_subdivisions == 0) return regular_shape(e, v, w);
  // The element's patch: triangles touching its vertices, with identity weights over the
  // patch's vertices (real or ghost).
  const auto& T = net_.triangles[elements_[e]];
  std::map<int, int> local;
  LocalMesh m;
  int index = -1;
  std::vector<int> patch_vertex;
  auto id = [&](int x) {
    auto [it, added] = local.try_emplace(x, int(local.size()));
    if (added) patch_vertex.push_back(x);
    return it->second;
  };
  std::set<int> tris;
  for (int x : T) tris.insert(vertex_triangles_[x].begin(), vertex_triangles_[x].end());
  for (int t : tris) {
    const auto& s = net_.triangles[t];
    if (t == elements_[e]) index = int(m.tri.size());
    m.tri.push_back({id(s[0]), id(s[1]), id(s[2])});
  }
  m.W = Eigen::MatrixXd::Identity(int(local.size()), int(local.size()));
  PointShape onpatch;
  evaluate(m, index, v, w, 0, min_subdivisions, onpatch);
  // Patch vertices -> real nodes (ghosts are combinations of real nodes).
  const auto& nodes = nodes_[e];
  PointShape out;
  out.resize(int(nodes.size()));
  auto slot = [&](int node) { return int(std::lower_bound(nodes.begin(), nodes.end(), node) - nodes.begin()); };
  auto scatter = [&](int node, int c, double wgt) {
    const int k = slot(node);
    out.N[k] += wgt * onpatch.N[c];
    out.N_1[k] += wgt * onpatch.N_1[c];
    out.N_2[k] += wgt * onpatch.N_2[c];
    out.N_11[k] += wgt * onpatch.N_11[c];
    out.N_22[k] += wgt * onpatch.N_22[c];
    out.N_12[k] += wgt * onpatch.N_12[c];
  };
  for (int c = 0; c < int(patch_vertex.size()); ++c) {
    const int x = patch_vertex[c];
    if (x < net_.num_real) scatter(x, c, 1.0);
    else
      for (auto& [r, wgt] : net_.ghosts[x - net_.num_real]) scatter(r, c, wgt);
  }
  return out;
}

}  // namespace tendril::loop_shell
