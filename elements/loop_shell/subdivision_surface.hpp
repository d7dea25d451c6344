#pragma once
// The Loop limit surface of a triangle control net, element by element: for each element
// triangle, its control points (the vertices of all triangles touching it) and the limit
// surface's shape functions with first and second parameter derivatives at any (v, w).
//
// Regular elements (three interior vertices of valence 6) use the box-spline basis directly.
// Elements touching an irregular vertex are evaluated exactly by local subdivision: the
// element's patch is subdivided with Loop's rules until the sub-triangle that contains the
// point is regular, and the box-spline basis of that sub-patch is pulled back through the
// subdivision weights and the affine parameter maps (Stam 1998 evaluates the same surface
// through the eigenbasis of the subdivision matrix; repeated subdivision needs
// about log2(1/distance to the irregular vertex) levels, 1-4 for the quadrature rules used).
//
// Ghost vertices (boundaries): the net may contain vertices beyond the real nodes whose
// positions are fixed linear combinations of real nodes; shape functions are reported on
// real nodes only.
#include <array>
#include <utility>
#include <vector>

namespace tendril::loop_shell {

struct ControlNet {
  int num_real = 0;                          // real nodes 0..num_real-1
  std::vector<std::array<int, 3>> triangles; // counter-clockwise, over real and ghost vertices
  // Ghost vertex num_real + k = sum of weight * real node over ghosts[k].
  std::vector<std::vector<std::pair<int, double>>> ghosts;
  int num_vertices() const { return num_real + int(ghosts.size()); }
};

// Shape functions at one parameter point, aligned with an element's control nodes.
struct PointShape {
  std::vector<double> N, N_1, N_2, N_11, N_22, N_12;
  void resize(int n) {
    for (auto* a : {&N, &N_1, &N_2, &N_11, &N_22, &N_12}) a->assign(n, 0.0);
  }
};

class SubdivisionSurface {
 public:
  // `elements`: indices into net.triangles that carry energy (ghost triangles do not).
  SubdivisionSurface(ControlNet net, std::vector<int> elements);

  int num_elements() const { return int(elements_.size()); }
  // Real nodes the element's limit surface depends on (sorted).
  const std::vector<int>& control_nodes(int e) const { return nodes_[e]; }
  // True when the element's patch is one regular 12-point box-spline patch.
  bool regular(int e) const { return regular_[e]; }
  // Regular elements: the 12 patch vertices (real or ghost) in the numbering of
  // loop_basis.hpp, so that the box-spline basis applies directly.
  const std::array<int, 12>& lattice_vertices(int e) const { return lattice_[e]; }
  // Shape functions of element e at parameters (v, w) of its triangle (a, b, c):
  // point = a + v (b - a) + w (c - a) in the parameter domain.
  // `min_subdivisions` forces that many subdivision levels even on regular patches (the
  // result is the same surface; tests use it to check the subdivision path).
  PointShape shape(int e, double v, double w, int min_subdivisions = 0) const;
  const ControlNet& net() const { return net_; }
  int element_triangle(int e) const { return elements_[e]; }

 private:
  PointShape regular_shape(int e, double v, double w) const;
  ControlNet net_;
  std::vector<int> elements_;
  std::vector<std::vector<int>> vertex_triangles_;
  std::vector<std::vector<int>> nodes_;
  std::vector<bool> regular_;
  std::vector<std::array<int, 12>> lattice_;  // regular elements: patch vertices in lattice order
};

// Valence of vertex `v` in a triangle list and whether its fan of triangles is closed.
struct Fan { int valence = 0; bool closed = false; };

}  // namespace tendril::loop_shell
