// Coil inclination theta of the spiral (paper, Supplementary Note 2: a dense coil over an
// equatorial band of angular half-width theta, and an S-curve at each pole); definitions and
// choices in docs/order-parameters.md, "Coil inclination".
#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "order_parameters.hpp"

namespace tendril::order {

CoilInclination coil_inclination(const std::vector<Point>& p, double radius, double max_tilt) {
  CoilInclination out;
  const int n = int(p.size());
  if (n < 3 || !(radius > 0)) return out;
  auto at = [&](int i) { return Eigen::Vector3d(p[(i % n + n) % n].data()); };
  // The wire's centroid and its tangent tensor int t t^T ds (chord by chord).
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Matrix3d tt = Eigen::Matrix3d::Zero();
  std::vector<double> seg(n);
  double L = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = at(i + 1) - at(i);
    seg[i] = d.norm();
    L += seg[i];
    c += seg[i] * 0.5 * (at(i) + at(i + 1));
    if (seg[i] > 0) tt += d * d.transpose() / seg[i];
  }
  if (!(L > 0)) return out;
  c /= L;
  // The coil's turns run round the axis, so their tangents are normal to it: the axis is the
  // direction of least tangent spread. (The halves of a closed spiral wind opposite ways, so
  // the angular momentum of the positions cancels and names no axis.) The S-curves' tangents
  // tilt that direction (they run along meridians), so it is taken again from the coil's nodes
  // alone until the coil found with it no longer changes.
  std::vector<Eigen::Vector3d> tangent(n);
  for (int i = 0; i < n; ++i) {
    tangent[i] = at(i + 1) - at(i - 1);  // the node's tangent: its central chord
    if (tangent[i].norm() > 0) tangent[i].normalize();
  }
  double mean_radius = 0;
  for (int i = 0; i < n; ++i) mean_radius += (at(i) - c).norm() / n;
  std::vector<char> coil(n, 0);
  double coil_length = 0, moment = 0;
  for (int pass = 0; pass < 8; ++pass) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tt);
    const Eigen::Vector3d axis = eig.eigenvectors().col(0);
    out.axis = {axis[0], axis[1], axis[2]};
    std::vector<char> now(n, 0);
    Eigen::Matrix3d coil_tt = Eigen::Matrix3d::Zero();
    coil_length = moment = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d x = at(i) - c;
      const double R = x.norm();
      if (!(R > 0) || !(tangent[i].norm() > 0)) continue;
      const Eigen::Vector3d e_r = x / R;
      const double s = std::clamp(e_r.dot(axis), -1.0, 1.0), latitude = std::asin(s);
      // A coil node runs within max_tilt of its latitude circle. Nodes beyond latitude pi/4
      // are the polar caps, where the S-curves cross and a latitude circle has no
      // well-defined direction.
      Eigen::Vector3d e_m = axis - s * e_r;  // towards the pole along the meridian
      if (!(e_m.norm() > 0)) continue;
      e_m.normalize();
      if (std::abs(latitude) >= std::numbers::pi / 4 || std::abs(tangent[i].dot(e_m)) >= std::sin(max_tilt)) continue;
      now[i] = 1;
      const double w = 0.5 * (seg[i] + seg[(i + n - 1) % n]);  // half of each neighbouring segment
      coil_length += w;
      moment += w * latitude * latitude;
      coil_tt += w * tangent[i] * tangent[i].transpose();
    }
    if (now == coil || !(coil_length > 0)) break;
    coil = now;
    tt = coil_tt;
  }
  out.coil_fraction = coil_length / L;
  if (!(coil_length > 0)) return out;
  // Band half-width from the second moment of the coil's latitudes: k touching rows (spacing
  // 2 rho, rho = r / R the tube's angular radius) have <lat^2> = rho^2 (k^2 - 1) / 3 and cover
  // the band of half-width k rho, so theta = sqrt(3 <lat^2> + rho^2) exactly for them.
  const double rho = radius / mean_radius;
  out.theta = std::sqrt(3 * moment / coil_length + rho * rho);
  return out;
}

}  // namespace tendril::order
