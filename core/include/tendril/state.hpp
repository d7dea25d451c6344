#pragma once
// Read-only view of the whole model state handed to every Element and ContactModel.
// Plain pointers (no Eigen, no STL containers) so it crosses the plugin boundary safely.
//
// Nodes are numbered globally. Every node has a position; nodes of bodies whose element asks
// for 6 DOFs also have an orientation (unit quaternion w,x,y,z). DOF layout per node:
// [ux uy uz] or [ux uy uz rx ry rz]; rotational DOFs are spatial rotation-vector increments.
#include <cstdint>

namespace tendril {

struct StateView {
  int num_nodes = 0;
  const double* x = nullptr;   // current positions, 3 per node
  const double* X = nullptr;   // reference positions, 3 per node
  const double* q = nullptr;   // current orientations, 4 per node (identity where unused)
  const double* Q = nullptr;   // reference orientations, 4 per node
  const int* node_dofs = nullptr;        // 3 or 6 per node
  const int* node_first_dof = nullptr;   // offset of the node's first DOF in v and a
  const double* v = nullptr;   // velocities per DOF (angular velocity, spatial, for rotations); may be null in statics
  const double* a = nullptr;   // accelerations per DOF; may be null
  double t = 0.0;              // current (pseudo-)time
  double dt = 0.0;             // current step size (0 in statics)
  // d v / d x of the integrator's update (implicit dynamics: gamma/(beta dt); 0 otherwise):
  // a contribution with velocity-dependent forces f(x, v) adds this times -df/dv to its
  // tangent, which is then the derivative of its force along the step's trajectory.
  double velocity_per_displacement = 0.0;

  const double* pos(int n) const { return x + 3 * n; }
  const double* ref_pos(int n) const { return X + 3 * n; }
  const double* rot(int n) const { return q + 4 * n; }
  const double* ref_rot(int n) const { return Q + 4 * n; }
  const double* vel(int n) const { return v ? v + node_first_dof[n] : nullptr; }
  int dofs(int n) const { return node_dofs[n]; }
};

}  // namespace tendril
