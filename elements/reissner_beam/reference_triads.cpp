#include "reference_triads.hpp"

#include <cmath>
#include <stdexcept>

namespace tendril::beam {
namespace {

Vec3 any_perpendicular(const Vec3& t) {
  const Vec3 helper = std::fabs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return t.cross(helper).normalized();
}

// Minimal rotation taking unit vector a to unit vector b, applied to v.
Vec3 transport(const Vec3& a, const Vec3& b, const Vec3& v) {
  const Vec3 axis = a.cross(b);
  const double s = axis.norm(), c = a.dot(b);
  if (s < 1e-15) return v;
  return Eigen::AngleAxisd(std::atan2(s, c), axis / s) * v;
}

}  // namespace

std::vector<Mat3> reference_triads(const std::vector<Vec3>& nodes, const std::vector<int>& cells,
                                   bool closed, const std::optional<Vec3>& normal) {
  (void)closed;
  const int n = int(nodes.size()), nc = int(cells.size()) / 2;
  std::vector<Vec3> tangent(n, Vec3::Zero());
  for (int c = 0; c < nc; ++c) {
    const int a = cells[2 * c], b = cells[2 * c + 1];
    const Vec3 chord = (nodes[b] - nodes[a]).normalized();
    tangent[a] += chord;
    tangent[b] += chord;
  }
  for (auto& t : tangent) {
    if (!(t.norm() > 1e-12)) throw std::runtime_error("beam mesh: a node has no tangent (unused node or a cusp)");
    t.normalize();
  }

  // Newell's normal of the node polygon (zero for a straight line).
  Vec3 plane = Vec3::Zero();
  double scale = 0;
  for (int i = 0; i < n; ++i) {
    plane += nodes[i].cross(nodes[(i + 1) % n]);
    scale = std::max(scale, (nodes[i] - nodes[0]).squaredNorm());
  }

  std::vector<Vec3> d2(n, Vec3::Zero());
  std::vector<bool> done(n, false);
  auto start = [&](int i) {
    Vec3 guess;
    if (normal) guess = *normal;
    else if (plane.norm() > 1e-8 * scale) guess = plane.normalized().cross(tangent[i]);
    else guess = any_perpendicular(tangent[i]);
    guess -= guess.dot(tangent[i]) * tangent[i];
    if (!(guess.norm() > 1e-8)) guess = any_perpendicular(tangent[i]);
    d2[i] = guess.normalized();
    done[i] = true;
  };
  // Parallel transport along the cells in their order (generators list chains in order).
  for (int c = 0; c < nc; ++c) {
    const int a = cells[2 * c], b = cells[2 * c + 1];
    if (!done[a] && !done[b]) start(a);
    if (done[a] && !done[b]) {
      Vec3 v = transport(tangent[a], tangent[b], d2[a]);
      v -= v.dot(tangent[b]) * tangent[b];
      d2[b] = v.normalized();
      done[b] = true;
    } else if (done[b] && !done[a]) {
      Vec3 v = transport(tangent[b], tangent[a], d2[b]);
      v -= v.dot(tangent[a]) * tangent[a];
      d2[a] = v.normalized();
      done[a] = true;
    }
  }
  std::vector<Mat3> triads(n);
  for (int i = 0; i < n; ++i) {
    if (!done[i]) start(i);
    triads[i].col(0) = tangent[i];
    triads[i].col(1) = d2[i];
    triads[i].col(2) = tangent[i].cross(d2[i]);
  }
  return triads;
}

}  // namespace tendril::beam
