#pragma once
// Small Eigen helpers over the kernel's quaternion storage [w, x, y, z].
#include <Eigen/Dense>
#include <tendril/so3.hpp>

namespace tendril::dynamics {

inline Eigen::Matrix3d rotation_matrix(const double* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

// Material rotation vector Theta of the step, R1 = R0 exp(Theta^), |Theta| <= pi.
inline Eigen::Vector3d material_step_rotation(const double* q0, const double* q1) {
  const so3::Quat a{q0[0], q0[1], q0[2], q0[3]}, b{q1[0], q1[1], q1[2], q1[3]};
  const so3::Vec3 th = so3::log(so3::multiply(so3::conjugate(a), b));
  return {th[0], th[1], th[2]};
}

}  // namespace tendril::dynamics
