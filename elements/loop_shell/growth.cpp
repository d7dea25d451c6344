#include "growth.hpp"

namespace tendril::loop_shell {

bool growth_frame(const Vec3& a1, const Vec3& a2, const Vec3& d, GrowthFrame& frame) {
  const Vec3 n = a1.cross(a2).normalized();
  const Vec3 t = d - d.dot(n) * n;
  if (!(t.norm() > 1e-9 * d.norm())) return false;
  const Vec3 e1 = t.normalized(), e2 = n.cross(e1);
  frame.M[0][0] = a1.dot(e1);
  frame.M[0][1] = a1.dot(e2);
  frame.M[1][0] = a2.dot(e1);
  frame.M[1][1] = a2.dot(e2);
  return true;
}

ReferencePoint grown_reference(const ReferencePoint& r, const GrowthFrame& f, double g1, double g2, double K,
                               double nu) {
  Eigen::Matrix2d M;
  M << f.M[0][0], f.M[0][1], f.M[1][0], f.M[1][1];
  Eigen::Matrix2d b;
  b << r.curvature(0), r.curvature(2), r.curvature(2), r.curvature(1);
  const Eigen::Matrix2d Mi = M.inverse();
  const Eigen::Matrix2d B = Mi * b * Mi.transpose();  // curvature in the frame (e1, e2)
  const Eigen::Matrix2d G = Eigen::Vector2d(g1, g2).asDiagonal();
  const Eigen::Matrix2d G2 = Eigen::Vector2d(g1 * g1, g2 * g2).asDiagonal();
  const Eigen::Matrix2d a = M * G2 * M.transpose();
  const Eigen::Matrix2d bg = M * (0.5 * (G * B + B * G)) * M.transpose();
  ReferencePoint out = r;
  out.metric = {a(0, 0), a(1, 1), a(0, 1)};
  out.curvature = {bg(0, 0), bg(1, 1), bg(0, 1)};
  out.C = voigt_elasticity(K, nu, out.metric);
  out.weight = r.weight * g1 * g2;
  return out;
}

}  // namespace tendril::loop_shell
