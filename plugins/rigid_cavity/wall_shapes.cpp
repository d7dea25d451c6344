#include "wall_shapes.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace tendril::cavity {

bool distance(const SphereWall& w, double R, const Vec3& x, SurfaceDistance& d) {
  const Vec3 y = x - w.center;
  const double rho = y.norm();
  if (!(rho > 0)) return false;
  d.normal = -y / rho;
  d.distance = R - rho;
  d.hessian = -(Mat3::Identity() - d.normal * d.normal.transpose()) / rho;
  return true;
}

PlaneWall make_plane(const Vec3& point, const Vec3& normal, double side_u, double side_v, const Vec3& axis) {
  PlaneWall w;
  w.point = point;
  w.normal = normal.normalized();
  Vec3 u = axis - w.normal * w.normal.dot(axis);
  if (!(u.norm() > 1e-12 * (axis.norm() + 1))) {
    // Any in-plane direction: the coordinate axis least aligned with the normal.
    Eigen::Index k;
    w.normal.cwiseAbs().minCoeff(&k);
    u = Vec3::Unit(k) - w.normal * w.normal[k];
  }
  w.u = u.normalized();
  w.v = w.normal.cross(w.u);
  w.finite = side_u > 0 && side_v > 0;
  w.half_u = 0.5 * side_u;
  w.half_v = 0.5 * side_v;
  return w;
}

bool distance(const PlaneWall& w, const Vec3& x, SurfaceDistance& d) {
  const Vec3 y = x - w.point;
  if (!w.finite) {
    d.distance = w.normal.dot(y);
    d.normal = w.normal;
    d.hessian.setZero();
    return true;
  }
  const double a = y.dot(w.u), b = y.dot(w.v);
  const double ca = std::clamp(a, -w.half_u, w.half_u), cb = std::clamp(b, -w.half_v, w.half_v);
  const Vec3 gap = y - ca * w.u - cb * w.v;
  const double dist = gap.norm();
  if (!(dist > 0)) return false;
  d.distance = dist;
  d.normal = gap / dist;
  if (ca == a && cb == b) {  // over the face: a flat field
    d.hessian.setZero();
    return true;
  }
  Mat3 free_axes = Mat3::Zero();  // C: the axes along which the closest point follows x
  if (ca == a) free_axes += w.u * w.u.transpose();
  if (cb == b) free_axes += w.v * w.v.transpose();
  d.hessian = (Mat3::Identity() - d.normal * d.normal.transpose()) * (Mat3::Identity() - free_axes) / dist;
  return true;
}

}  // namespace tendril::cavity
