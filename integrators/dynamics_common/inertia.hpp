#pragma once
// The model's inertia as the dynamic integrators use it, collected from every body's mass():
//  - translational mass over the free equations (lumped or consistent), kept as a list of
//    upper-triangle entries so it can be added into any pattern of the tangent;
//  - per node with rotations, the rotational inertia J in the node's MATERIAL frame,
//    J = R^T M_rr R, from the spatial block M_rr the element reports at the node's current
//    triad R. J is constant for a rigid cross-section, so the spatial inertia at any later
//    orientation is R J R^T and the inertia moment is R (J A + Omega x J Omega) with the
//    material angular velocity Omega and acceleration A (Simo & Vu-Quoc 1988, eq. 2.13).
// Mass matrices coupling rotations with translations, or rotations of different nodes, are
// not supported (every element in the tree lumps its rotary inertia per node).
#include <cstdint>
#include <vector>

#include <Eigen/Dense>
#include <tendril/system.hpp>

namespace tendril::dynamics {

struct RotationalNode {
  int node = -1;
  int eq[3] = {-1, -1, -1};  // free equations of the node's rotational DOFs (-1: constrained)
  int dof0 = -1;             // global DOF of rx
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // material inertia
};

class Inertia {
 public:
  // Collects mass() of every body at the model's current state.
  void assemble(System& sys);

  // y = M_t x over the free equations (zero on rotational equations).
  void multiply(const std::vector<double>& x, std::vector<double>& y) const;
  // A.value += c M_t in A's pattern (A must have the tangent's pattern, either storage).
  void add_translational(SparseMatrix& A, double c);
  // A.value += c R J R^T on the free rotational equations, with each node's current triad.
  void add_rotational(SparseMatrix& A, const Model& model, double c) const;
  // A.value += B (spatial 3x3) on the free rotational equations of node r. B may be
  // non-symmetric only if A is full; an upper-triangle A takes B's upper triangle.
  static void add_rotational_block(SparseMatrix& A, const RotationalNode& r, const Eigen::Matrix3d& B);
  // Row sums of M_t (lumping for explicit schemes), per free equation.
  std::vector<double> lumped_translational(int num_equations) const;

  const std::vector<RotationalNode>& rotational_nodes() const { return rot_; }
  bool empty() const { return entries_.empty() && rot_.empty(); }

 private:
  struct Entry { int I, J; double m; };
  std::vector<Entry> entries_;  // I <= J, free equations
  std::vector<int> slot_;       // the entry each collected triplet went into, in collection order
  std::vector<int> sum_order_;  // the triplets in (I, J) order: the order their masses are summed in
  std::vector<int> pos_;        // position of each entry in the pattern `pattern_id_`
  std::vector<int> mirror_pos_; // full patterns: position of (J, I), -1 on the diagonal
  std::uint64_t pattern_id_ = 0;
  std::vector<RotationalNode> rot_;
};

}  // namespace tendril::dynamics
